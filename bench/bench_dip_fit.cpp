// The auto fit on a 30 deg cap with accelerometer data: the narrow-tilt path with the joint dip
// fit (dip_fit.h) on top of the magnetometer-only trials. Compare BM_AutoFitTilt30 in bench_fit.
#include <benchmark/benchmark.h>

#include "core/calibration/fit.h"
#include "core/simulation/calibration_scenario.h"

namespace {

void BM_AutoFitTilt30WithDip(benchmark::State& state) {
  magcal::sim::ScenarioOptions o;
  o.scenario = magcal::sim::Scenario::Tilt30;
  o.samples = static_cast<std::size_t>(state.range(0));
  const auto data = magcal::sim::simulate(o);
  magcal::FitOptions fo;
  fo.accelerometer = data.accelerometer;
  for (auto _ : state) {
    auto r = magcal::fitCalibration(data.mag, fo);
    benchmark::DoNotOptimize(r);
  }
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_AutoFitTilt30WithDip)->Arg(650)->Arg(10000)->Unit(benchmark::kMillisecond);

}  // namespace
