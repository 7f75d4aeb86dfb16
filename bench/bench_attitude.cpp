// Robust attitude filter speed: time per sample of the real-time filter and of the offline mode
// (forward and backward runs plus the zero-phase passes), on BROAD trial 01 (5694 samples,
// 28.6 Hz). Items processed = samples, so the report's items_per_second is samples per second.
#include <benchmark/benchmark.h>

#include <string>

#include "core/heading/robust_attitude_filter.h"
#include "core/io/imu_csv.h"

using namespace magcal;

namespace {

const std::vector<heading::ImuSample>& broadSamples() {
  static const std::vector<heading::ImuSample> samples = [] {
    const io::ImuRecording rec = io::readImuCsv(
        std::string(MAGCAL_TEST_DATA_DIR) + "/broad/01_undisturbed_slow_rotation_A_28p57Hz.csv");
    const Eigen::Vector3d flip(1, -1, -1);  // z-up sensor to FRD
    std::vector<heading::ImuSample> out(rec.t.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      out[i].t = rec.t[i];
      out[i].gyr = rec.gyr[i].cwiseProduct(flip);
      out[i].acc = rec.acc[i].cwiseProduct(flip);
      if (rec.mag[i]) out[i].mag = rec.mag[i]->cwiseProduct(flip);
    }
    return out;
  }();
  return samples;
}

void BM_RobustAttitudeRealTimePerSample(benchmark::State& state) {
  const auto& samples = broadSamples();
  for (auto _ : state) {
    heading::RobustAttitudeFilter filter(1.0 / 28.5714);
    for (const auto& s : samples) benchmark::DoNotOptimize(filter.update(s));
  }
  state.SetItemsProcessed(state.iterations() * long(samples.size()));
}
BENCHMARK(BM_RobustAttitudeRealTimePerSample)->Unit(benchmark::kMillisecond);

void BM_RobustAttitudeOfflinePerSample(benchmark::State& state) {
  const auto& samples = broadSamples();
  for (auto _ : state) benchmark::DoNotOptimize(heading::estimateAttitudeOffline(samples));
  state.SetItemsProcessed(state.iterations() * long(samples.size()));
}
BENCHMARK(BM_RobustAttitudeOfflinePerSample)->Unit(benchmark::kMillisecond);

}  // namespace
