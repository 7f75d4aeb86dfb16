// Speed of the input side: reading a 12,000-row recording, the WMM look-up, coverage figures and
// live sample acceptance (all on the CLI's and the wizard's interactive path).
#include <benchmark/benchmark.h>

#include <random>

#include "core/calibration/coverage.h"
#include "core/calibration/sample_acceptance.h"
#include "core/geomag/wmm.h"
#include "core/io/magnetometer_reader.h"
#include "core/io/table.h"

namespace {

std::vector<Eigen::Vector3d> sphere(std::size_t n, double radius) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> out(n);
  for (auto& p : out) p = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized() * radius;
  return out;
}

void BM_ReadCkExplorerCsv(benchmark::State& state) {
  const std::string path = std::string(MAGCAL_TEST_DATA_DIR) + "/ck-explorer/acc_mag_log.csv";
  const std::string text = magcal::io::readTextFile(path);
  for (auto _ : state) benchmark::DoNotOptimize(magcal::io::parseMagnetometer(text, path));
  state.SetItemsProcessed(state.iterations() * 12000);
}
BENCHMARK(BM_ReadCkExplorerCsv)->Unit(benchmark::kMillisecond);

void BM_WmmField(benchmark::State& state) {
  const auto& model = magcal::geomag::WorldMagneticModel::embedded();
  double lat = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.field(lat, 13.4, 34.0, 2026.9));
    lat = lat > 80 ? -80 : lat + 0.37;
  }
}
BENCHMARK(BM_WmmField)->Unit(benchmark::kMicrosecond);

void BM_Coverage(benchmark::State& state) {
  const auto points = sphere(static_cast<std::size_t>(state.range(0)), 50.0);
  for (auto _ : state) benchmark::DoNotOptimize(magcal::computeCoverage(points, 50.0));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Coverage)->Arg(1000)->Arg(100000)->Unit(benchmark::kMicrosecond);

void BM_SampleAcceptance(benchmark::State& state) {
  const auto points = sphere(20000, 50.0);
  for (auto _ : state) {
    magcal::SampleAcceptance acceptance(300, 50.0);
    for (const auto& p : points) acceptance.offer(p);
    benchmark::DoNotOptimize(acceptance.accepted().size());
  }
  state.SetItemsProcessed(state.iterations() * 20000);
}
BENCHMARK(BM_SampleAcceptance)->Unit(benchmark::kMillisecond);

}  // namespace
