// mahrs protocol: every frame type round-trips, CRCs and limits hold, the calibration image
// survives.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "device/codecs/crc.h"
#include "device/codecs/mahrs.h"
#include "tests/device/codec_test_util.h"

namespace magcal::codec::mahrs {
namespace {

using test::feedAll;

Message decodeOne(const std::vector<std::uint8_t>& frame) {
  MahrsDecoder d;
  d.setEmitSensorMessages(true);
  test::feedBytewise(d, frame);
  auto messages = d.takeMessages();
  EXPECT_EQ(messages.size(), 1u);
  EXPECT_EQ(d.stats().checksumErrors, 0u);
  return std::get<Message>(messages.at(0));
}

CalibrationImage sampleImage(std::size_t blob) {
  CalibrationImage image;
  image.misalignment = Eigen::Vector3d(0.01, -0.02, 0.003);
  image.nonOrthogonality = Eigen::Vector3d(0.004, -0.005, 0.006);
  image.scale = Eigen::Vector3d(1.02, 0.97, 1.001);
  image.softIron << 1.1, 0.02, -0.03, 0.02, 0.95, 0.01, -0.03, 0.01, 1.04;
  image.hardIron = Eigen::Vector3d(12.5, -7.25, 30.125);
  image.fieldStrengthUt = 49.87;
  for (std::size_t i = 0; i < blob; ++i)
    image.neuralModel.push_back(static_cast<std::uint8_t>(i * 7));
  return image;
}

TEST(MahrsCodec, CrcCheckValues) {
  const std::string s = "123456789";
  const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
  EXPECT_EQ(crc32(p, s.size()), 0xCBF43926u);
  EXPECT_EQ(crc32Update(crc32(p, 4), p + 4, 5), 0xCBF43926u);
  EXPECT_EQ(crc8(p, s.size()), 0xF4);
}

TEST(MahrsCodec, SensorFrameLayoutAndSample) {
  SensorFrame f;
  f.counter = 0x01020304;
  f.deviceTimeUs = 1234567890123ull;
  f.mag = Eigen::Vector3f(20.5f, -3.25f, 41.0f);
  f.acc = Eigen::Vector3f(0.1f, 0.2f, -9.81f);
  f.gyr = Eigen::Vector3f(0.01f, -0.02f, 0.03f);
  f.temperatureC = 23.5f;
  f.status = 0x13;
  const auto frame = encode(f, 200);
  ASSERT_EQ(frame.size(), kHeaderSize + 56 + kTrailerSize);
  EXPECT_EQ(frame[0], 0xA5);
  EXPECT_EQ(frame[1], 0x5A);
  EXPECT_EQ(frame[2], 56);
  EXPECT_EQ(frame[3], 0);
  EXPECT_EQ(frame[4], 0x01);
  EXPECT_EQ(frame[5], 200);
  EXPECT_EQ(frame[6], crc8(frame.data() + 2, 4));
  EXPECT_EQ(frame[6], 0x7A);  // docs/protocol.md section 7
  EXPECT_EQ(frame[7], 0x04);  // counter, little-endian
  MahrsDecoder d;
  feedAll(d, frame, 5.0);
  const auto samples = d.takeSamples();
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].hostTime, 5.0);
  EXPECT_DOUBLE_EQ(samples[0].deviceTime, 1234567.890123);
  EXPECT_EQ(*samples[0].counter, 0x01020304u);
  EXPECT_EQ(*samples[0].mag, f.mag.cast<double>());
  EXPECT_EQ(*samples[0].acc, f.acc.cast<double>());
  EXPECT_EQ(*samples[0].gyr, f.gyr.cast<double>());
  EXPECT_EQ(*samples[0].temperature, 23.5);
  EXPECT_EQ(*samples[0].status, 0x13u);
  EXPECT_TRUE(d.takeMessages().empty());  // sensor Messages only on request
}

TEST(MahrsCodec, CounterGapsAndRestartsAreTold) {
  MahrsDecoder d;
  for (std::uint32_t c : {10u, 11u, 12u, 15u, 16u, 16u, 0u, 1u}) {
    SensorFrame f;
    f.counter = c;
    feedAll(d, encode(f, 0));
  }
  // 12 -> 15 loses two frames; the repeat of 16 and the restart at 0 lose none.
  EXPECT_EQ(d.stats().counterGaps, 1u);
  EXPECT_EQ(d.stats().lostFrames, 2u);
  EXPECT_EQ(d.stats().samples, 8u);
}

TEST(MahrsCodec, EveryBodyRoundTrips) {
  DeviceInfo info;
  info.model = "MAHRS-9";
  info.serial = "SN000123";
  info.firmware = "1.4.2";
  CalWrite write{77, 512, std::vector<std::uint8_t>(300, 0xAB)};
  CalData data{77, Slot::Active, 64, {1, 2, 3}};
  const std::vector<Body> bodies{SensorFrame{},
                                 InfoRequest{},
                                 info,
                                 CalBegin{77, 4000, 0xDEADBEEF},
                                 write,
                                 CalRead{77, Slot::Staging, 512, 300},
                                 data,
                                 CalStatusRequest{},
                                 CalStatus{3, 192, 0x11223344, 77, 4000, 812, 0x55667788},
                                 CalCommit{77, 0xDEADBEEF},
                                 CalAbort{77},
                                 Ack{Type::CalWrite, 9},
                                 Nack{Type::CalCommit, 10, ErrorCode::CrcMismatch, "staging CRC"}};
  std::uint8_t seq = 0;
  for (const Body& b : bodies) {
    const Message m = decodeOne(encode(b, seq));
    EXPECT_EQ(m.sequence, seq);
    EXPECT_EQ(m.body.index(), b.index());
    EXPECT_EQ(typeOf(m.body), typeOf(b));
    ++seq;
  }
  const auto i = std::get<DeviceInfo>(decodeOne(encode(info, 0)).body);
  EXPECT_EQ(i.model, "MAHRS-9");
  EXPECT_EQ(i.serial, "SN000123");
  EXPECT_EQ(i.firmware, "1.4.2");
  EXPECT_EQ(i.protocolVersion, kProtocolVersion);
  EXPECT_EQ(std::get<CalWrite>(decodeOne(encode(write, 0)).body).data, write.data);
  const auto d = std::get<CalData>(decodeOne(encode(data, 0)).body);
  EXPECT_EQ(d.slot, Slot::Active);
  EXPECT_EQ(d.offset, 64u);
  EXPECT_EQ(d.data, data.data);
  const auto s = std::get<CalStatus>(decodeOne(encode(bodies[8], 0)).body);
  EXPECT_EQ(s.stagingWritten, 812u);
  EXPECT_EQ(s.stagingCrc, 0x55667788u);
  const auto n = std::get<Nack>(decodeOne(encode(bodies[12], 0)).body);
  EXPECT_EQ(n.type, Type::CalCommit);
  EXPECT_EQ(n.code, ErrorCode::CrcMismatch);
  EXPECT_EQ(n.reason, "staging CRC");
  EXPECT_STREQ(errorText(ErrorCode::CrcMismatch), "staging CRC-32 differs from the announced one");
}

TEST(MahrsCodec, EncoderNumbersFrames) {
  Encoder enc;
  MahrsDecoder d;
  for (int i = 0; i < 300; ++i) feedAll(d, enc(InfoRequest{}));
  const auto m = d.takeMessages();
  ASSERT_EQ(m.size(), 300u);
  EXPECT_EQ(std::get<Message>(m[299]).sequence, 299 % 256);
}

TEST(MahrsCodec, DamagedFramesAreRejected) {
  const auto good = encode(CalBegin{1, 2, 3}, 0);
  for (std::size_t i = 2; i < good.size(); ++i) {
    auto bad = good;
    bad[i] ^= 0x20;
    MahrsDecoder d;
    feedAll(d, bad);
    d.finish();
    EXPECT_TRUE(d.takeMessages().empty()) << "byte " << i;
  }
}

TEST(MahrsCodec, MalformedPayloadWithGoodCrcIsCountedNotEmitted) {
  // A CalBegin with 11 bytes: framing intact, content impossible.
  std::vector<std::uint8_t> frame{0xA5, 0x5A, 11, 0, 0x10, 0, 0};
  frame[6] = crc8(frame.data() + 2, 4);
  frame.resize(frame.size() + 11, 0);
  const std::uint32_t c = crc32(frame.data() + 2, frame.size() - 2);
  for (int k = 0; k < 4; ++k) frame.push_back(static_cast<std::uint8_t>(c >> (8 * k)));
  MahrsDecoder d;
  feedAll(d, frame);
  EXPECT_TRUE(d.takeMessages().empty());
  EXPECT_EQ(d.stats().malformed, 1u);
  EXPECT_EQ(d.stats().checksumErrors, 0u);
}

TEST(MahrsCodec, LimitsAreEnforced) {
  EXPECT_THROW((void)encode(CalWrite{1, 0, std::vector<std::uint8_t>(513)}, 0), InputError);
  EXPECT_THROW((void)encode(CalWrite{1, 0, {}}, 0), InputError);
  DeviceInfo info;
  info.model = std::string(65, 'x');
  EXPECT_THROW((void)encode(info, 0), InputError);
}

TEST(MahrsCodec, CalibrationImageRoundTripsAndChunks) {
  const CalibrationImage image = sampleImage(3000);
  const auto bytes = encodeImage(image);
  EXPECT_EQ(bytes.size(), 192u + 3000u);
  EXPECT_TRUE(decodeImage(bytes.data(), bytes.size()) == image);
  const auto writes = chunkImage(5, bytes);
  ASSERT_EQ(writes.size(), 7u);  // 3192 bytes in 512-byte chunks
  std::vector<std::uint8_t> joined;
  for (const auto& w : writes) {
    EXPECT_EQ(w.offset, joined.size());
    EXPECT_EQ(w.transaction, 5u);
    joined.insert(joined.end(), w.data.begin(), w.data.end());
    (void)encode(w, 0);  // every chunk fits a frame
  }
  EXPECT_EQ(joined, bytes);
  EXPECT_TRUE(decodeImage(joined.data(), joined.size()) == image);
  const auto empty = encodeImage(sampleImage(0));
  EXPECT_TRUE(decodeImage(empty.data(), empty.size()) == sampleImage(0));
}

TEST(MahrsCodec, DamagedImageIsRefusedWithTheReason) {
  const auto bytes = encodeImage(sampleImage(10));
  auto expectError = [](std::vector<std::uint8_t> b, const std::string& what) {
    try {
      (void)decodeImage(b.data(), b.size());
      ADD_FAILURE() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  auto flipped = bytes;
  flipped[50] ^= 1;
  expectError(flipped, "CRC-32");
  expectError(std::vector<std::uint8_t>(bytes.begin(), bytes.end() - 1), "neural model length");
  auto magic = bytes;
  magic[0] = 'X';
  expectError(magic, "MCAL");
  expectError({1, 2, 3}, "at least");
}

TEST(MahrsCodec, SyncInsideGarbageDoesNotStallTheStream) {
  // A sync pair followed by a header whose CRC-8 fails must not make the decoder wait for a
  // payload.
  std::vector<std::uint8_t> stream{0xA5, 0x5A, 0x00, 0x04, 0x01, 0x00, 0x00};
  const auto frame = encode(SensorFrame{}, 1);
  stream.insert(stream.end(), frame.begin(), frame.end());
  MahrsDecoder d;
  feedAll(d, stream);
  EXPECT_EQ(d.takeSamples().size(), 1u);  // without finish()
}

// The fuzz seeds were written by an independent Python encoder (struct + zlib.crc32) from
// docs/protocol.md; decoding them here cross-checks the byte layout and both CRCs.
TEST(MahrsCodec, IndependentlyEncodedFramesDecode) {
  const std::string dir = std::string(MAGCAL_TEST_DATA_DIR) + "/../../device/fuzz/seeds/mahrs/";
  auto read = [&](const std::string& name) {
    std::ifstream in(dir + name, std::ios::binary);
    EXPECT_TRUE(in) << dir + name;
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), {});
  };
  MahrsDecoder d;
  feedAll(d, read("sensor"));
  const auto samples = d.takeSamples();
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(*samples[0].counter, 7u);
  EXPECT_FLOAT_EQ(static_cast<float>(samples[0].mag->y()), -3.25f);
  EXPECT_EQ(*samples[0].status, 0x13u);
  feedAll(d, read("transaction"));
  const auto messages = d.takeMessages();
  ASSERT_EQ(messages.size(), 12u);
  EXPECT_EQ(d.stats().checksumErrors + d.stats().malformed + d.stats().skippedBytes, 0u);
  const auto& nack = std::get<Nack>(std::get<Message>(messages[11]).body);
  EXPECT_EQ(nack.code, ErrorCode::CrcMismatch);
  EXPECT_EQ(nack.reason, "crc");
  EXPECT_EQ(std::get<DeviceInfo>(std::get<Message>(messages[1]).body).model, "MAHRS-9");
}

}  // namespace
}  // namespace magcal::codec::mahrs
