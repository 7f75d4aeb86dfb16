// Property tests for every decoder: valid frames interleaved with random garbage (including false
// frame starts) and with damaged copies, fed in random chunk sizes, come out complete and in order;
// damaged frames never come out; pure noise never crashes.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "device/codecs/mahrs.h"
#include "device/codecs/motioncal.h"
#include "device/codecs/nmea.h"
#include "device/codecs/xsens.h"
#include "tests/device/codec_test_util.h"

namespace magcal::codec {
namespace {

struct Stream {
  std::vector<std::uint8_t> bytes;
  std::vector<long> ids;  ///< ids of the intact frames, in order
};

using FrameMaker = std::function<std::vector<std::uint8_t>(long id)>;
using IdOf = std::function<long(const Sample&)>;

/// `damage` flips one bit of a frame in a place its checksum covers (or returns false if the
/// protocol has no checksum to catch it).
Stream buildStream(std::mt19937& rng, int frames, const FrameMaker& make,
                   const std::vector<std::uint8_t>& falseStart, bool withDamage,
                   std::size_t protectedHead) {
  Stream s;
  std::uniform_int_distribution<int> byte(0, 255), gap(0, 40), coin(0, 9);
  for (int i = 0; i < frames; ++i) {
    const int g = gap(rng);
    for (int k = 0; k < g; ++k) s.bytes.push_back(static_cast<std::uint8_t>(byte(rng)));
    if (coin(rng) == 0) {
      s.bytes.insert(s.bytes.end(), falseStart.begin(), falseStart.end());
      for (int k = 0; k < 6; ++k) s.bytes.push_back(static_cast<std::uint8_t>(byte(rng)));
    }
    if (withDamage && coin(rng) == 1) {
      auto bad = make(1000000 + i);
      std::uniform_int_distribution<std::size_t> where(protectedHead, bad.size() - 2);
      bad[where(rng)] ^= static_cast<std::uint8_t>(1u << (byte(rng) % 8));
      s.bytes.insert(s.bytes.end(), bad.begin(), bad.end());
    }
    const auto frame = make(i);
    s.bytes.insert(s.bytes.end(), frame.begin(), frame.end());
    s.ids.push_back(i);
  }
  return s;
}

std::vector<long> decodeChunked(Decoder& d, const Stream& s, std::mt19937& rng, const IdOf& idOf) {
  std::vector<long> got;
  d.setSampleHandler([&](const Sample& sample) { got.push_back(idOf(sample)); });
  std::uniform_int_distribution<std::size_t> chunk(1, 512);
  std::size_t pos = 0;
  double t = 0;
  while (pos < s.bytes.size()) {
    const std::size_t n = std::min(chunk(rng), s.bytes.size() - pos);
    d.feed(s.bytes.data() + pos, n, t += 0.001);
    pos += n;
  }
  d.finish();
  return got;
}

void expectAllFrames(Decoder& d, const FrameMaker& make, const IdOf& idOf,
                     const std::vector<std::uint8_t>& falseStart, bool withDamage,
                     std::size_t protectedHead) {
  for (unsigned seed : {1u, 2u, 3u}) {
    std::mt19937 rng(seed);
    const Stream s = buildStream(rng, 1500, make, falseStart, withDamage, protectedHead);
    const auto got = decodeChunked(d, s, rng, idOf);
    EXPECT_EQ(got, s.ids) << d.protocol() << " seed " << seed;
    EXPECT_GT(d.stats().resyncs, 0u);
    if (withDamage) {
      EXPECT_GT(d.stats().checksumErrors, 0u);
    }
    d.reset();
  }
}

TEST(CodecProperties, XsensLosesNoIntactFrame) {
  xsens::XsensDecoder d;
  const FrameMaker make = [](long id) {
    xsens::DataPacket p;
    p.packetCounter = static_cast<std::uint16_t>(id % 65536);
    p.sampleTimeFine = static_cast<std::uint32_t>(id);
    p.mag = Eigen::Vector3d(0.5, -0.25, 0.75);
    p.eulerDeg = Eigen::Vector3d(1, 2, 3);
    return xsens::encodeMtData2(p);
  };
  const IdOf idOf = [](const Sample& s) { return std::lround(s.deviceTime * 10000.0); };
  // Damage only the payload: a flipped length byte could make an 8-bit sum pass by chance.
  expectAllFrames(d, make, idOf, {0xFA, 0xFF}, true, 4);
}

TEST(CodecProperties, MahrsLosesNoIntactFrame) {
  mahrs::MahrsDecoder d;
  const FrameMaker make = [](long id) {
    mahrs::SensorFrame f;
    f.counter = static_cast<std::uint32_t>(id);
    f.mag = Eigen::Vector3f(1, 2, 3);
    return mahrs::encode(f, static_cast<std::uint8_t>(id));
  };
  const IdOf idOf = [](const Sample& s) { return static_cast<long>(*s.counter); };
  expectAllFrames(d, make, idOf, {0xA5, 0x5A}, true, 2);
}

TEST(CodecProperties, NmeaLosesNoIntactSentence) {
  nmea::NmeaDecoder d;
  const FrameMaker make = [](long id) {
    return test::bytesOf(nmea::encodeHdt(static_cast<double>(id % 36000) / 100.0));
  };
  const IdOf idOf = [](const Sample& s) { return std::lround(*s.headingDeg * 100.0); };
  // Damage between '$' and '*': the XOR checksum catches any single flipped bit there.
  expectAllFrames(d, make, idOf, test::bytesOf("$HEHDT,"), true, 1);
}

TEST(CodecProperties, MotionCalLosesNoIntactLineOrPacket) {
  motioncal::MotionCalDecoder d;
  // Odd ids are calibration packets (found by their magic inside the text), even ids Raw: lines.
  const FrameMaker make = [](long id) {
    if (id % 2 == 1) {
      motioncal::Calibration c;
      c.hardIron.x() = static_cast<double>(id);
      const auto p = motioncal::encodeCalPacket(c);
      return std::vector<std::uint8_t>(p.begin(), p.end());
    }
    return test::bytesOf(motioncal::encodeRaw({static_cast<int>(id), 0, 0, 0, 0, 0, 1, 2, 3}));
  };
  std::vector<long> got;
  d.setMessageHandler([&](const Message& m) {
    const auto& mc = std::get<motioncal::Message>(m);
    if (const auto* p = std::get_if<motioncal::CalPacket>(&mc.body))
      got.push_back(std::lround(p->calibration.hardIron.x()));
  });
  const IdOf idOf = [&](const Sample& s) {
    const long id = std::lround(s.acc->x() * 8192.0 / 9.8);
    got.push_back(id);
    return id;
  };
  for (unsigned seed : {1u, 2u, 3u}) {
    got.clear();
    std::mt19937 rng(seed);
    // No damaged copies: text lines carry no checksum, so a flipped digit is a different value.
    const Stream s = buildStream(rng, 1500, make, {0x75, 0x54}, false, 0);
    (void)decodeChunked(d, s, rng, idOf);
    EXPECT_EQ(got, s.ids) << "seed " << seed;
    d.reset();
  }
}

TEST(CodecProperties, NoiseNeverCrashesAnyDecoder) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> noise(1 << 20);
  for (auto& b : noise) b = static_cast<std::uint8_t>(byte(rng));
  for (const auto& name : decoderProtocols()) {
    auto d = makeDecoder(name);
    std::size_t pos = 0;
    std::uniform_int_distribution<std::size_t> chunk(1, 4096);
    while (pos < noise.size()) {
      const std::size_t n = std::min(chunk(rng), noise.size() - pos);
      d->feed(noise.data() + pos, n, 0.0);
      pos += n;
    }
    d->finish();
    EXPECT_EQ(d->stats().bytes, noise.size()) << name;
    EXPECT_GT(d->stats().skippedBytes, noise.size() / 2) << name;
  }
}

}  // namespace
}  // namespace magcal::codec
