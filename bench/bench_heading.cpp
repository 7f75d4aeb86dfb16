// Heading engine speed: training the BP network (goal: 1-10-1 and the default heading model on
// 10k samples converge in under 2 s on one core), the field-refinement first stage, the attitude
// filter per sample, time alignment, the recordings' tilt.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/evaluation/heading_data.h"
#include "core/heading/attitude_ekf.h"
#include "core/heading/field_refinement.h"
#include "core/heading/robust_attitude_tilt.h"
#include "core/heading/time_alignment.h"
#include "core/neural/heading_model.h"
#include "core/neural/time_split.h"
#include "core/neural/trainer.h"
#include "core/simulation/motion_family.h"
#include "core/simulation/walk_scenario.h"

using namespace magcal;

namespace {

// 10k samples of y = sin(2x) + 0.3x, validation interleaved, as a 1-10-1 network learns it.
void sineData(int n, double phase, Eigen::MatrixXd& x, Eigen::MatrixXd& y) {
  x.resize(1, n);
  y.resize(1, n);
  for (int i = 0; i < n; ++i) {
    x(0, i) = -2.0 + 4.0 * (i + phase) / n;
    y(0, i) = std::sin(2 * x(0, i)) + 0.3 * x(0, i);
  }
}

const evaluation::HeadingData& walkData() {
  static const evaluation::HeadingData d = [] {
    sim::WalkOptions w;
    w.durationS = 300;
    const sim::HeadingScenario s = sim::simulateWalk(w);
    evaluation::HeadingRecording r;
    r.t = s.t, r.mag = s.mag, r.acc = s.acc, r.gyr = s.gyr, r.tRef = s.t;
    r.refHeadingDeg = s.refHeadingDeg;
    return evaluation::prepareHeadingData(r, s.calibration);
  }();
  return d;
}

void BM_Train_1_10_1_10k(benchmark::State& state) {
  Eigen::MatrixXd x, y, xv, yv;
  sineData(10000, 0.0, x, y);
  sineData(2000, 0.5, xv, yv);
  neural::TrainOptions o;
  o.trainer = state.range(0) == 0 ? neural::Trainer::kLevenbergMarquardt : neural::Trainer::kAdam;
  o.maxEpochs = o.trainer == neural::Trainer::kAdam ? 100 : 200;
  o.learningRate = 0.01;
  neural::TrainReport r;
  for (auto _ : state) {
    neural::Mlp net({1, 10, 1}, {neural::Activation::kTanh, neural::Activation::kLinear}, 1);
    r = neural::train(net, x, y, xv, yv, o);
    benchmark::DoNotOptimize(net.parameters().data());
  }
  state.SetLabel(neural::toString(o.trainer) + ", " + r.stopReason);
  state.counters["epochs"] = r.epochs;
  state.counters["val_rmse"] = std::sqrt(r.validationMse);
}
BENCHMARK(BM_Train_1_10_1_10k)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// The default heading model (sin, cos, roll, pitch -> 10 tanh -> correction) on 10k walk samples.
void BM_TrainDefaultHeadingModel_10k(benchmark::State& state) {
  const evaluation::HeadingData& d = walkData();
  const neural::TimeSplit split = neural::splitByTimeBlocks(d.t, d.usable);
  std::vector<neural::HeadingInput> in, val;
  std::vector<double> t, tv;
  for (std::size_t i : split.train) {
    if (in.size() == 10000) break;
    in.push_back(d.inputs[i]);
    t.push_back(std::remainder(d.referenceDeg[i] - d.magneticHeadingDeg[i], 360.0));
  }
  for (std::size_t i : split.validation) {
    val.push_back(d.inputs[i]);
    tv.push_back(std::remainder(d.referenceDeg[i] - d.magneticHeadingDeg[i], 360.0));
  }
  neural::HeadingModelOptions o;
  o.training.trainer =
      state.range(0) == 0 ? neural::Trainer::kLevenbergMarquardt : neural::Trainer::kAdam;
  neural::TrainReport r;
  for (auto _ : state) {
    const neural::HeadingModel m = neural::HeadingModel::train(in, t, val, tv, o, &r);
    benchmark::DoNotOptimize(m.network().parameters().data());
  }
  state.SetLabel(neural::toString(o.training.trainer) + ", " + std::to_string(in.size()) +
                 " samples, " + r.stopReason);
  state.counters["epochs"] = r.epochs;
}
BENCHMARK(BM_TrainDefaultHeadingModel_10k)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3);

// The network's default first stage: the field refinement fitted on the walk's training blocks.
void BM_FieldRefinementFit(benchmark::State& state) {
  const evaluation::HeadingData& d = walkData();
  const neural::TimeSplit split = neural::splitByTimeBlocks(d.t, d.usable);
  std::vector<Eigen::Vector3d> field;
  std::vector<heading::Tilt> tilt;
  std::vector<double> wanted;
  for (std::size_t i : split.train) {
    field.push_back(d.inputs[i].field);
    tilt.push_back({d.inputs[i].rollRad, d.inputs[i].pitchRad});
    wanted.push_back(std::remainder(d.referenceDeg[i] - d.magneticHeadingDeg[i], 360.0));
  }
  for (auto _ : state) {
    const heading::FieldRefinement f = heading::FieldRefinement::fit(field, tilt, wanted, 50.0);
    benchmark::DoNotOptimize(f.headingOffsetDeg());
  }
  state.SetLabel(std::to_string(field.size()) + " samples");
}
BENCHMARK(BM_FieldRefinementFit)->Unit(benchmark::kMillisecond);

void BM_EkfUpdate(benchmark::State& state) {
  const sim::HeadingScenario s = [] {
    sim::WalkOptions w;
    w.durationS = 60;
    return sim::simulateWalk(w);
  }();
  heading::AttitudeEkf ekf(heading::EkfOptions::walking());
  ekf.initialize(s.acc[0], s.mag[0]);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % s.t.size();
    benchmark::DoNotOptimize(ekf.update(0.02, s.gyr[k], s.acc[k], s.calibration.apply(s.mag[k])));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EkfUpdate);

void BM_TimeAlignment_15k(benchmark::State& state) {
  std::vector<double> t, a, r;
  for (int i = 0; i < 15000; ++i) {
    const double ti = i * 0.02;
    t.push_back(ti);
    a.push_back(std::sin(ti) * std::sin(0.37 * ti));
    r.push_back(std::sin(ti - 0.3) * std::sin(0.37 * (ti - 0.3)));
  }
  for (auto _ : state) benchmark::DoNotOptimize(heading::estimateOffset(t, a, t, r).offsetS);
}
BENCHMARK(BM_TimeAlignment_15k)->Unit(benchmark::kMillisecond);

// The recordings' default tilt (complementary + robust, then the velocity-aided smoother with its
// four candidate angle random walks) on 600 s of a brisk walk at 50 Hz (30k samples); Arg(1)
// with the velocity-aided stage, Arg(0) without, to show its share.
void BM_RecordingTilt_30k(benchmark::State& state) {
  static const sim::HeadingScenario s =
      sim::simulateFamilyMember(sim::familyMember("brisk"), 7, 600.0).scenario;
  heading::CombinedTiltOptions o;
  if (state.range(0) == 0) o.velocity.weight = 0;
  for (auto _ : state) benchmark::DoNotOptimize(heading::combinedTilt(s.t, s.gyr, s.acc, o));
  state.SetItemsProcessed(state.iterations() * std::int64_t(s.t.size()));
}
BENCHMARK(BM_RecordingTilt_30k)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
