// Hard iron from the gyroscope (core/calibration/gyro_hard_iron.h): cost of the estimate with
// its lag search, and of a full auto fit that uses it; the gyroscope heading check
// (gyro_heading.h: pairs built once, then one score per candidate) and the auto fit with
// gyroscope and accelerometer, which runs it. On BROAD trial 32's 40-89 s segment (1400
// samples) repeated to N samples (time stamps continued).
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/calibration/fit.h"
#include "core/calibration/gyro_hard_iron.h"
#include "core/calibration/gyro_heading.h"

namespace {

struct Segment {
  std::vector<Eigen::Vector3d> mag, gyro, acc;
  std::vector<double> time;
};

Segment segment(std::size_t n) {
  static Segment base = [] {
    Segment s;
    std::ifstream in(std::string(MAGCAL_TEST_DATA_DIR) +
                     "/broad/32_disturbed_attached_magnet_1cm_28p57Hz.csv");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#' || line[0] == 't') continue;
      std::vector<double> v;
      std::stringstream ss(line);
      for (std::string c; std::getline(ss, c, ',');) v.push_back(std::strtod(c.c_str(), nullptr));
      if (v[0] < 40 || v[0] > 89) continue;
      s.time.push_back(v[0]);
      s.mag.emplace_back(v[1], v[2], v[3]);
      s.acc.emplace_back(v[4], v[5], v[6]);
      s.gyro.emplace_back(v[7], v[8], v[9]);
    }
    return s;
  }();
  Segment s;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = i % base.mag.size(), lap = i / base.mag.size();
    s.mag.push_back(base.mag[k]);
    s.gyro.push_back(base.gyro[k]);
    s.acc.push_back(base.acc[k]);
    s.time.push_back(base.time[k] + 60.0 * static_cast<double>(lap));
  }
  return s;
}

void BM_GyroHardIron(benchmark::State& state) {
  const Segment s = segment(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state)
    benchmark::DoNotOptimize(magcal::estimateGyroHardIron(s.mag, s.gyro, s.time));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_GyroHardIron)->Arg(1400)->Arg(10000)->Unit(benchmark::kMillisecond)->Complexity();

void BM_AutoFitWithGyroscope(benchmark::State& state) {
  const Segment s = segment(static_cast<std::size_t>(state.range(0)));
  magcal::FitOptions o;
  o.gyroscope = s.gyro;
  o.time = s.time;
  for (auto _ : state) benchmark::DoNotOptimize(magcal::fitCalibration(s.mag, o));
}
BENCHMARK(BM_AutoFitWithGyroscope)->Arg(1400)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_AutoFitWithoutGyroscope(benchmark::State& state) {
  const Segment s = segment(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(magcal::fitCalibration(s.mag));
}
BENCHMARK(BM_AutoFitWithoutGyroscope)->Arg(1400)->Arg(10000)->Unit(benchmark::kMillisecond);

// Seven candidates (keep; sphere, diag, full with and without the gyroscope centre) as the fit
// scores them.
void BM_GyroHeadingCheck(benchmark::State& state) {
  const Segment s = segment(static_cast<std::size_t>(state.range(0)));
  const magcal::Calibration identity;
  for (auto _ : state) {
    auto check = magcal::GyroHeadingCheck::build(s.mag, s.gyro, s.acc, s.time, nullptr, &identity);
    for (int c = 0; c < 7; ++c) benchmark::DoNotOptimize(check->score(identity));
  }
}
BENCHMARK(BM_GyroHeadingCheck)->Arg(1400)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_AutoFitWithImu(benchmark::State& state) {
  const Segment s = segment(static_cast<std::size_t>(state.range(0)));
  magcal::FitOptions o;
  o.gyroscope = s.gyro;
  o.accelerometer = s.acc;
  o.time = s.time;
  for (auto _ : state) benchmark::DoNotOptimize(magcal::fitCalibration(s.mag, o));
}
BENCHMARK(BM_AutoFitWithImu)->Arg(1400)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
