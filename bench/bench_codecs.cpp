// Decoding throughput of every codec on a realistic stream (goal: >= 50 MB/s on one core each),
// fed in 4 KiB and 64-byte chunks as a reader thread would, plus resynchronisation speed on pure
// noise.
#include <benchmark/benchmark.h>

#include <functional>
#include <random>

#include "device/codecs/mahrs.h"
#include "device/codecs/motioncal.h"
#include "device/codecs/nmea.h"
#include "device/codecs/xsens.h"

namespace {

using namespace magcal::codec;
constexpr std::size_t kStreamBytes = 4 << 20;

std::vector<std::uint8_t> repeatUntilFull(
    const std::function<std::vector<std::uint8_t>(int)>& make) {
  std::vector<std::uint8_t> out;
  for (int i = 0; out.size() < kStreamBytes; ++i) {
    const auto f = make(i);
    out.insert(out.end(), f.begin(), f.end());
  }
  return out;
}

std::vector<std::uint8_t> text(const std::string& s) { return {s.begin(), s.end()}; }

void run(benchmark::State& state, Decoder& d, const std::vector<std::uint8_t>& stream) {
  std::size_t samples = 0, messages = 0;
  d.setSampleHandler([&](const magcal::Sample&) { ++samples; });
  d.setMessageHandler([&](const Message&) { ++messages; });
  // Chunk size is the benchmark argument: 4096 (a busy reader) or 64 (one small serial read).
  const auto kChunk = static_cast<std::size_t>(state.range(0));
  for (auto _ : state) {
    for (std::size_t pos = 0; pos < stream.size(); pos += kChunk)
      d.feed(stream.data() + pos, std::min(kChunk, stream.size() - pos), 0.0);
    benchmark::DoNotOptimize(samples);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(samples + messages), benchmark::Counter::kIsRate);
  state.counters["errors"] = static_cast<double>(d.stats().checksumErrors + d.stats().malformed);
}

void BM_XsensDecode(benchmark::State& state) {
  const auto stream = repeatUntilFull([](int i) {
    xsens::DataPacket p;
    p.packetCounter = static_cast<std::uint16_t>(i);
    p.sampleTimeFine = static_cast<std::uint32_t>(i * 25);
    p.quaternion = Eigen::Quaterniond(0.9, 0.1, -0.2, 0.3).normalized();
    p.acc = Eigen::Vector3d(0.1, 0.2, 9.81);
    p.gyr = Eigen::Vector3d(0.01, -0.02, 0.03);
    p.mag = Eigen::Vector3d(0.4, -0.1, 0.9);
    p.statusWord = 3;
    return xsens::encodeMtData2(p);
  });
  xsens::XsensDecoder d;
  run(state, d, stream);
}
BENCHMARK(BM_XsensDecode)->Arg(4096)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_MotionCalDecode(benchmark::State& state) {
  const auto stream = repeatUntilFull([](int i) {
    const Eigen::Vector3d acc(0.12, -0.34, -9.81), gyr(0.0123, -0.002, 0.5),
        mag(22.5 + i % 7, -5.25, 40);
    return text(motioncal::encodeRaw(motioncal::rawCounts(acc, gyr, mag)) +
                motioncal::encodeUni(acc, gyr, mag));
  });
  motioncal::MotionCalDecoder d;
  run(state, d, stream);
}
BENCHMARK(BM_MotionCalDecode)->Arg(4096)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_NmeaDecode(benchmark::State& state) {
  nmea::Message a;
  a.utcTime = "123456.789";
  a.trueHeadingDeg = 123.45;
  a.rollDeg = -1.23;
  a.pitchDeg = 2.34;
  a.rollSigmaDeg = a.pitchSigmaDeg = 0.05;
  a.headingSigmaDeg = 0.1;
  a.gnssQuality = 1;
  a.imuAlignment = 3;
  const std::string pashr = nmea::encodePashr(a);
  const auto stream = repeatUntilFull([&](int i) {
    return text(nmea::encodeHdt((i % 3600) / 10.0) + nmea::encodeHdg(120.2, 0.0, -3.1) + pashr);
  });
  nmea::NmeaDecoder d;
  run(state, d, stream);
}
BENCHMARK(BM_NmeaDecode)->Arg(4096)->Arg(64)->Unit(benchmark::kMillisecond);

void BM_MahrsDecode(benchmark::State& state) {
  mahrs::Encoder enc;
  const auto stream = repeatUntilFull([&](int i) {
    mahrs::SensorFrame f;
    f.counter = static_cast<std::uint32_t>(i);
    f.deviceTimeUs = static_cast<std::uint64_t>(i) * 1000;
    f.mag = Eigen::Vector3f(20, -3, 41);
    f.acc = Eigen::Vector3f(0.1f, 0.2f, -9.81f);
    return enc(f);
  });
  mahrs::MahrsDecoder d;
  run(state, d, stream);
}
BENCHMARK(BM_MahrsDecode)->Arg(4096)->Arg(64)->Unit(benchmark::kMillisecond);

// Worst case for a scanner: nothing but noise, so every candidate start must be rejected quickly.
void BM_ResyncOnNoise(benchmark::State& state) {
  static const std::vector<std::string> names{"xsens", "motioncal", "nmea", "mahrs"};
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<std::uint8_t> noise(kStreamBytes);
  for (auto& b : noise) b = static_cast<std::uint8_t>(byte(rng));
  auto d = makeDecoder(names.at(static_cast<std::size_t>(state.range(1))));
  state.SetLabel(names.at(static_cast<std::size_t>(state.range(1))));
  run(state, *d, noise);
}
BENCHMARK(BM_ResyncOnNoise)->ArgsProduct({{4096}, {0, 1, 2, 3}})->Unit(benchmark::kMillisecond);

}  // namespace

namespace {
// Soak: Xsens frames with garbage and frequent false starts (FA FF + random) between them; the
// 8-bit checksum lets 1 in 256 false starts pass, so this counts the intact frames still lost.
void BM_XsensFalseStartSoak(benchmark::State& state) {
  double sent = 0, lost = 0;
  unsigned seed = 0;
  for (auto _ : state) {
    std::mt19937 rng(++seed);
    std::uniform_int_distribution<int> byte(0, 255), gap(0, 40), coin(0, 9);
    std::vector<std::uint8_t> s;
    constexpr int kFrames = 1500;
    for (int i = 0; i < kFrames; ++i) {
      for (int k = gap(rng); k > 0; --k) s.push_back(static_cast<std::uint8_t>(byte(rng)));
      if (coin(rng) == 0) {
        s.push_back(0xFA);
        s.push_back(0xFF);
        for (int k = 0; k < 6; ++k) s.push_back(static_cast<std::uint8_t>(byte(rng)));
      }
      xsens::DataPacket p;
      p.packetCounter = static_cast<std::uint16_t>(i);
      p.mag = Eigen::Vector3d(1, 2, 3);
      const auto f = xsens::encodeMtData2(p);
      s.insert(s.end(), f.begin(), f.end());
    }
    xsens::XsensDecoder d;
    int ok = 0;
    d.setSampleHandler([&](const magcal::Sample& x) { ok += x.mag.has_value(); });
    d.feed(s.data(), s.size(), 0.0);
    d.finish();
    sent += kFrames;
    lost += kFrames - ok;
  }
  state.counters["sent"] = sent;
  state.counters["lost"] = lost;
}
BENCHMARK(BM_XsensFalseStartSoak)->Iterations(200)->Unit(benchmark::kMillisecond);
}  // namespace
