// MotionCal / Adafruit codec: the worked 68-byte packet (CRC 0xEDCC), text lines, echo read-back.
#include <gtest/gtest.h>

#include <cmath>

#include "device/codecs/crc.h"
#include "device/codecs/motioncal.h"
#include "tests/device/codec_test_util.h"

namespace magcal::codec::motioncal {
namespace {

using test::bytesOf;
using test::feedAll;
using test::hex;

const char* kWorkedPacket =
    "75 54 00 00 00 00 00 00 00 00 00 00 00 00 00 00 "
    "00 00 00 00 00 00 00 00 00 00 00 00 48 41 00 00 "
    "50 C0 00 00 20 42 00 00 42 42 5C 8F 82 3F 48 E1 "
    "7A 3F D7 A3 80 3F 0A D7 23 3C 0A D7 A3 BC 8F C2 "
    "F5 3C CC ED";

Calibration workedCalibration() {
  Calibration c;
  c.hardIron = Eigen::Vector3d(12.5, -3.25, 40.0);
  c.fieldUt = 48.5;
  c.softIron << 1.02, 0.01, -0.02, 0.01, 0.98, 0.03, -0.02, 0.03, 1.005;
  return c;
}

TEST(MotionCalCodec, Crc16ModbusCheckValue) {
  const std::string s = "123456789";
  EXPECT_EQ(crc16Modbus(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()), 0x4B37);
}

TEST(MotionCalCodec, WorkedPacketIsReproducedByteForByte) {
  const auto packet = encodeCalPacket(workedCalibration());
  EXPECT_EQ(std::vector<std::uint8_t>(packet.begin(), packet.end()), hex(kWorkedPacket));
  EXPECT_EQ(crc16Modbus(packet.data(), 66), 0xEDCC);
}

TEST(MotionCalCodec, WorkedPacketDecodes) {
  const auto bytes = hex(kWorkedPacket);
  const Calibration c = decodeCalPacket(bytes.data(), bytes.size());
  EXPECT_TRUE(c.hardIron.isApprox(Eigen::Vector3d(12.5, -3.25, 40.0)));
  EXPECT_FLOAT_EQ(c.fieldUt, 48.5);
  EXPECT_TRUE(c.softIron.isApprox(workedCalibration().softIron, 1e-7));
  EXPECT_TRUE(c.softIron.isApprox(c.softIron.transpose()));
  auto damaged = bytes;
  damaged[30] ^= 0x10;
  try {
    (void)decodeCalPacket(damaged.data(), damaged.size());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CRC-16 mismatch"), std::string::npos) << e.what();
  }
}

TEST(MotionCalCodec, PacketInsideTextStreamIsFound) {
  MotionCalDecoder d;
  auto stream = bytesOf("Raw:1,2,3,4,5,6,7,8,9\r\n");
  const auto packet = hex(kWorkedPacket);
  stream.insert(stream.end(), packet.begin(), packet.end());
  const auto more = bytesOf("Raw:9,8,7,6,5,4,3,2,1\r\n");
  stream.insert(stream.end(), more.begin(), more.end());
  test::feedBytewise(d, stream);
  EXPECT_EQ(d.takeSamples().size(), 2u);
  const auto messages = d.takeMessages();
  ASSERT_EQ(messages.size(), 1u);
  const auto& m = std::get<Message>(messages[0]);
  EXPECT_TRUE(std::get<CalPacket>(m.body).calibration.hardIron.isApprox(
      Eigen::Vector3d(12.5, -3.25, 40.0)));
}

TEST(MotionCalCodec, RawLineInEveryLineEnding) {
  for (const char* ending : {"\r\n", "\r", "\n"}) {
    MotionCalDecoder d;
    feedAll(d, bytesOf(std::string("Raw:8192,-8192,0,16,-32,0,500,-250,1000") + ending +
                       "Raw:0,0,0,0,0,0,0,0,1" + ending));
    const auto s = d.takeSamples();
    ASSERT_EQ(s.size(), 2u) << "ending " << static_cast<int>(ending[0]);
    EXPECT_TRUE(s[0].acc->isApprox(Eigen::Vector3d(9.8, -9.8, 0)));
    EXPECT_TRUE(s[0].gyr->isApprox(Eigen::Vector3d(1, -2, 0) * M_PI / 180.0));
    EXPECT_TRUE(s[0].mag->isApprox(Eigen::Vector3d(50, -25, 100)));
  }
}

TEST(MotionCalCodec, PrefixBeforeTagIsSkippedAndBrokenLinesRejected) {
  MotionCalDecoder d;
  feedAll(d, bytesOf("12345 Raw:1,2,3,4,5,6,7,8,9\r\nRaw:1,2,3,4,5,6,7,8\r\nRaw:1,2,3,4,5,6,7,8,9."
                     "5\r\nRaw: 1,2,3,4,5,6,7,8,9\r\n"));
  EXPECT_EQ(d.takeSamples().size(), 1u);
  EXPECT_EQ(d.stats().malformed, 3u);
}

TEST(MotionCalCodec, UniLineIsSi) {
  MotionCalDecoder d;
  feedAll(d, bytesOf(encodeUni(Eigen::Vector3d(0.12, -0.34, -9.81), Eigen::Vector3d(0.0123, 0, -1),
                               Eigen::Vector3d(22.5, -5.25, 40))));
  const auto s = d.takeSamples();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].acc->isApprox(Eigen::Vector3d(0.12, -0.34, -9.81)));
  EXPECT_TRUE(s[0].gyr->isApprox(Eigen::Vector3d(0.0123, 0, -1)));
  EXPECT_TRUE(s[0].mag->isApprox(Eigen::Vector3d(22.5, -5.25, 40)));
}

TEST(MotionCalCodec, RawCountsTruncateLikeTheSketch) {
  const auto c = rawCounts(Eigen::Vector3d(9.8, -0.0005, 4.9), Eigen::Vector3d(M_PI / 180.0, 0, 0),
                           Eigen::Vector3d(12.34, -12.36, 0.09));
  EXPECT_EQ(c, (std::array<int, 9>{8192, 0, 4096, 16, 0, 0, 123, -123, 0}));
  EXPECT_EQ(encodeRaw(c), "Raw:8192,0,4096,16,0,0,123,-123,0\r\n");
}

TEST(MotionCalCodec, EchoesMatchSketchFormatAndConfirmReadBack) {
  const Calibration c = workedCalibration();
  EXPECT_EQ(encodeCal1(c),
            "Cal1:0.000,0.000,0.000,0.000,0.000,0.000,12.500,-3.250,40.000,48.500\r\n");
  EXPECT_EQ(encodeCal2(c),
            "Cal2:1.0200,0.0100,-0.0200,0.0100,0.9800,0.0300,-0.0200,0.0300,1.0050\r\n");
  MotionCalDecoder d;
  feedAll(d, bytesOf("Wrote calibration\r\n" + encodeCal1(c) + encodeCal2(c)));
  const auto messages = d.takeMessages();
  ASSERT_EQ(messages.size(), 3u);
  EXPECT_EQ(std::get<TextLine>(std::get<Message>(messages[0]).body).text, "Wrote calibration");
  const auto cal1 = std::get<Cal1Echo>(std::get<Message>(messages[1]).body);
  const auto cal2 = std::get<Cal2Echo>(std::get<Message>(messages[2]).body);
  const EchoCheck ok = compareEcho(c, cal1, cal2);
  EXPECT_TRUE(ok.matches);
  EXPECT_TRUE(ok.motionCalStrict);

  Calibration other = c;
  other.hardIron.y() = -3.5;
  const EchoCheck bad = compareEcho(other, cal1, cal2);
  EXPECT_FALSE(bad.matches);
  ASSERT_EQ(bad.problems.size(), 1u);
  EXPECT_EQ(bad.problems[0], "Cal1 value 8: board echoes -3.250, sent -3.500000");
}

TEST(MotionCalCodec, EchoWithinPrintResolutionButNotMotionCalStrict) {
  Calibration c = workedCalibration();
  c.hardIron.x() = 0.3456;  // printed 0.346: 4e-4 off, beyond MotionCal's 1e-4 + 3e-5 * 0.35
  const std::string line1 = encodeCal1(c), line2 = encodeCal2(c);
  MotionCalDecoder d;
  feedAll(d, bytesOf(line1 + line2));
  const auto m = d.takeMessages();
  ASSERT_EQ(m.size(), 2u);
  const EchoCheck check = compareEcho(c, std::get<Cal1Echo>(std::get<Message>(m[0]).body),
                                      std::get<Cal2Echo>(std::get<Message>(m[1]).body));
  EXPECT_TRUE(check.matches);
  EXPECT_FALSE(check.motionCalStrict);
}

TEST(MotionCalCodec, RoundTripOfEveryEncoder) {
  Calibration c = workedCalibration();
  c.accelZeroG = Eigen::Vector3d(0.125, -0.25, 0.5);
  c.gyroZeroRate = Eigen::Vector3d(0.001, -0.002, 0.003);
  const auto packet = encodeCalPacket(c);
  const Calibration back = decodeCalPacket(packet.data(), packet.size());
  EXPECT_TRUE(back.accelZeroG.isApprox(c.accelZeroG, 1e-7));
  EXPECT_TRUE(back.gyroZeroRate.isApprox(c.gyroZeroRate, 1e-6));
  EXPECT_TRUE(back.softIron.isApprox(c.softIron, 1e-7));

  MotionCalDecoder d;
  const std::array<int, 9> counts{-32768, 32767, 1, -1, 0, 77, 600, -600, 3};
  feedAll(d, bytesOf(encodeRaw(counts)));
  const auto s = d.takeSamples();
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].acc->x() * 8192 / 9.8, -32768, 1e-9);
  EXPECT_NEAR(s[0].mag->z(), 0.3, 1e-12);
}

}  // namespace
}  // namespace magcal::codec::motioncal
