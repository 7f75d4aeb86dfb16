// Speed of the calibration fit: full `auto` fit (three models, cross-validation, covariance) at
// 10k and 1M samples (goals: < 5 ms and < 1 s on one core, linear in N), and the algebraic
// stage per sample (goal: at least MotionCal's 0.2 us per sample on its 650-sample buffer), and
// the coverage region of a direction.
#include <benchmark/benchmark.h>

#include <map>

#include "core/calibration/algebraic_fit.h"
#include "core/calibration/coverage.h"
#include "core/calibration/fit.h"
#include "core/simulation/calibration_scenario.h"

namespace {

const std::vector<Eigen::Vector3d>& tumble(std::size_t n) {
  static std::map<std::size_t, std::vector<Eigen::Vector3d>> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    magcal::sim::ScenarioOptions o;
    o.samples = n;
    it = cache.emplace(n, magcal::sim::simulate(o).mag).first;
  }
  return it->second;
}

void BM_AutoFit(benchmark::State& state) {
  const auto& samples = tumble(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto r = magcal::fitCalibration(samples);
    benchmark::DoNotOptimize(r.calibration.hardIron);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetComplexityN(state.range(0));
}
BENCHMARK(BM_AutoFit)
    ->RangeMultiplier(10)
    ->Range(1000, 1000000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

void BM_FullFit(benchmark::State& state) {
  const auto& samples = tumble(static_cast<std::size_t>(state.range(0)));
  magcal::FitOptions o;
  o.model = magcal::FitModel::Full;
  for (auto _ : state) {
    auto r = magcal::fitCalibration(samples, o);
    benchmark::DoNotOptimize(r.calibration.hardIron);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_FullFit)->Arg(10000)->Unit(benchmark::kMillisecond);

void BM_AlgebraicStage(benchmark::State& state) {
  const auto& samples = tumble(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    const auto n = magcal::normalisationOf(samples);
    const auto s = magcal::scatterOf(samples, n);
    auto e = magcal::ellipsoidFromScatter(s, n);
    benchmark::DoNotOptimize(e);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AlgebraicStage)->Arg(650)->Arg(10000)->Unit(benchmark::kMicrosecond);

// Our re-implementation of MotionCal's 10-element eigen solver (also the narrow-tilt anchor).
void BM_MotionCal10Eig(benchmark::State& state) {
  const auto& samples = tumble(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    auto e = magcal::motionCal10Eig(samples);
    benchmark::DoNotOptimize(e);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_MotionCal10Eig)->Arg(650)->Unit(benchmark::kMicrosecond);

// The auto fit on a 30 deg cap (narrow tilt: anchored full model).
void BM_AutoFitTilt30(benchmark::State& state) {
  magcal::sim::ScenarioOptions o;
  o.scenario = magcal::sim::Scenario::Tilt30;
  o.samples = static_cast<std::size_t>(state.range(0));
  const auto samples = magcal::sim::simulate(o).mag;
  for (auto _ : state) {
    auto r = magcal::fitCalibration(samples);
    benchmark::DoNotOptimize(r.calibration.hardIron);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_AutoFitTilt30)->Arg(10000)->Unit(benchmark::kMillisecond);

// MotionCal's coverage region of one direction (twice per fit: start regions, result coverage).
void BM_CoverageRegion(benchmark::State& state) {
  const auto& samples = tumble(static_cast<std::size_t>(state.range(0)));
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const auto& m : samples) centre += m / static_cast<double>(samples.size());
  for (auto _ : state) {
    int sum = 0;
    for (const auto& m : samples) sum += magcal::coverageRegion(m - centre);
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_CoverageRegion)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace
