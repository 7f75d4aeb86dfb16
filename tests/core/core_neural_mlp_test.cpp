// The BP network: back-propagated derivatives against finite differences, both trainers on a
// known function, determinism, early stopping, progress and cancellation, save/load.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <functional>
#include <thread>

#include "core/neural/heading_model.h"
#include "core/neural/mlp.h"
#include "core/neural/time_split.h"
#include "core/neural/trainer.h"

using namespace magcal::neural;

namespace {

// y = sin(2x) + 0.3 x on [-2, 2]: smooth and nonlinear, a 1-10-1 network fits it closely.
void sineData(int n, Eigen::MatrixXd& x, Eigen::MatrixXd& y, double phase = 0.0) {
  x.resize(1, n);
  y.resize(1, n);
  for (int i = 0; i < n; ++i) {
    x(0, i) = -2.0 + 4.0 * (i + phase) / n;
    y(0, i) = std::sin(2 * x(0, i)) + 0.3 * x(0, i);
  }
}

}  // namespace

TEST(Mlp, JacobianAndGradientMatchFiniteDifferences) {
  for (Activation act : {Activation::kTanh, Activation::kSigmoid, Activation::kLinear}) {
    Mlp net({3, 5, 4, 2}, {act, Activation::kTanh, Activation::kLinear}, 7);
    const Eigen::MatrixXd x = Eigen::MatrixXd::Random(3, 6);
    const Eigen::MatrixXd t = Eigen::MatrixXd::Random(2, 6);
    Eigen::MatrixXd y, jac;
    net.jacobian(x, y, jac);
    Eigen::VectorXd grad;
    net.gradient(x, t, grad);
    const Eigen::VectorXd p = net.parameters();
    for (int k = 0; k < net.parameterCount(); ++k) {
      Eigen::VectorXd pp = p, pm = p;
      pp[k] += 1e-6;
      pm[k] -= 1e-6;
      net.setParameters(pp);
      const Eigen::MatrixXd yp = net.forward(x);
      const double ep = 0.5 * (yp - t).squaredNorm();
      net.setParameters(pm);
      const Eigen::MatrixXd ym = net.forward(x);
      const double em = 0.5 * (ym - t).squaredNorm();
      net.setParameters(p);
      const Eigen::VectorXd numeric = ((yp - ym) / 2e-6).reshaped();
      EXPECT_LT((jac.col(k) - numeric).cwiseAbs().maxCoeff(), 1e-6) << "param " << k;
      EXPECT_NEAR(grad[k], (ep - em) / 2e-6, 1e-6) << "param " << k;
    }
  }
}

TEST(Trainer, LevenbergMarquardtAndAdamFitANonlinearFunction) {
  Eigen::MatrixXd x, y, xv, yv;
  sineData(400, x, y);
  sineData(100, xv, yv, 0.5);
  for (Trainer trainer : {Trainer::kLevenbergMarquardt, Trainer::kAdam}) {
    Mlp net({1, 10, 1}, {Activation::kTanh, Activation::kLinear}, 3);
    TrainOptions o;
    o.trainer = trainer;
    o.maxEpochs = trainer == Trainer::kAdam ? 600 : 300;
    o.learningRate = 0.01;
    o.patience = 50;
    const double before = (net.forward(xv) - yv).squaredNorm() / 100;
    const TrainReport r = train(net, x, y, xv, yv, o);
    EXPECT_LT(r.validationMse, trainer == Trainer::kAdam ? 2e-3 : 1e-4) << toString(trainer);
    EXPECT_LT(r.validationMse, 0.01 * before);
    EXPECT_FALSE(r.cancelled);
  }
}

TEST(Trainer, SameSeedSameNetworkDifferentSeedDifferentNetwork) {
  Eigen::MatrixXd x, y, xv, yv;
  sineData(200, x, y);
  sineData(50, xv, yv, 0.5);
  auto run = [&](std::uint64_t seed, Trainer trainer) {
    Mlp net({1, 6, 1}, {Activation::kTanh, Activation::kLinear}, seed);
    TrainOptions o;
    o.trainer = trainer;
    o.seed = seed;
    o.maxEpochs = 30;
    train(net, x, y, xv, yv, o);
    return net.parameters();
  };
  for (Trainer t : {Trainer::kLevenbergMarquardt, Trainer::kAdam}) {
    EXPECT_EQ(run(5, t), run(5, t));
    EXPECT_NE(run(5, t), run(6, t));
  }
}

TEST(Trainer, EarlyStoppingKeepsTheBestValidationNetwork) {
  // Validation data from another function: validation error rises while training error falls.
  Eigen::MatrixXd x, y, xv, yv;
  sineData(200, x, y);
  sineData(50, xv, yv, 0.5);
  yv.array() = -yv.array();
  Mlp net({1, 10, 1}, {Activation::kTanh, Activation::kLinear}, 1);
  TrainOptions o;
  o.patience = 5;
  int calls = 0;
  double bestSeen = 1e300;
  o.progress = [&](const TrainProgress& p) {
    ++calls;
    bestSeen = std::min(bestSeen, p.validationMse);
  };
  const TrainReport r = train(net, x, y, xv, yv, o);
  EXPECT_EQ(r.stopReason, "early stopping");
  EXPECT_EQ(calls, r.epochs);
  EXPECT_NEAR(r.validationMse, bestSeen, 1e-12);
}

TEST(Trainer, CancellationFromAnotherThreadStopsTraining) {
  Eigen::MatrixXd x, y, xv, yv;
  sineData(2000, x, y);
  Mlp net({1, 20, 20, 1}, {Activation::kTanh, Activation::kTanh, Activation::kLinear}, 1);
  std::atomic<bool> cancel{false};
  std::atomic<int> epochs{0};
  TrainOptions o;
  o.trainer = Trainer::kAdam;
  o.maxEpochs = 1000000;
  o.cancel = &cancel;
  o.progress = [&](const TrainProgress& p) { epochs = p.epoch; };
  TrainReport r;
  std::thread worker([&] { r = train(net, x, y, xv, yv, o); });
  while (epochs < 3) std::this_thread::yield();
  cancel = true;
  worker.join();
  EXPECT_TRUE(r.cancelled);
  EXPECT_EQ(r.stopReason, "cancelled");
  EXPECT_LT(r.epochs, 1000000);
}

TEST(Mlp, JsonRoundTripReproducesOutputsAndRejectsBadLayouts) {
  Mlp net({2, 4, 1}, {Activation::kSigmoid, Activation::kLinear}, 11);
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(2, 5);
  const Mlp back = Mlp::fromJson(nlohmann::json::parse(net.toJson().dump()));
  EXPECT_LT((back.forward(x) - net.forward(x)).cwiseAbs().maxCoeff(), 1e-12);
  nlohmann::json bad = net.toJson();
  bad["parameters"].erase(0);
  EXPECT_THROW((void)Mlp::fromJson(bad), std::invalid_argument);
  bad = net.toJson();
  bad["activations"][0] = "swish";
  EXPECT_THROW((void)Mlp::fromJson(bad), std::invalid_argument);
}

TEST(HeadingModel, LearnsACircularCorrectionAcrossNorthAndSavesCompactly) {
  // Correction 3 sin(h) + 1.5 cos(3h) + 0.8 * pitch: smooth across 359 -> 0 deg.
  auto truth = [](const HeadingInput& in) {
    const double h = in.magneticHeadingDeg * M_PI / 180;
    return 3 * std::sin(h) + 1.5 * std::cos(3 * h) + 0.8 * in.pitchRad * 10;
  };
  std::vector<HeadingInput> in, val;
  std::vector<double> t, tv;
  for (int i = 0; i < 3000; ++i) {
    HeadingInput s;
    s.magneticHeadingDeg = std::fmod(i * 7.31, 360.0);
    s.pitchRad = 0.1 * std::sin(i * 0.013);
    s.rollRad = 0.1 * std::cos(i * 0.007);
    (i % 5 == 0 ? val : in).push_back(s);
    (i % 5 == 0 ? tv : t).push_back(truth(s));
  }
  for (CorrectionOutput out : {CorrectionOutput::kAngle, CorrectionOutput::kSinCos}) {
    HeadingModelOptions o;
    o.output = out;
    TrainReport r;
    const HeadingModel m = HeadingModel::train(in, t, val, tv, o, &r);
    double worst = 0;
    for (std::size_t i = 0; i < val.size(); ++i)
      worst = std::max(worst, std::abs(m.correctionDeg(val[i]) - tv[i]));
    EXPECT_LT(worst, 0.1);
    HeadingInput a, b;
    a.magneticHeadingDeg = 359.9;
    b.magneticHeadingDeg = 0.1;
    EXPECT_NEAR(m.correctionDeg(a), m.correctionDeg(b), 0.05);  // neighbours across north

    const HeadingModel back = HeadingModel::fromJson(nlohmann::json::parse(m.toJson().dump()));
    EXPECT_NEAR(back.correctionDeg(val[7]), m.correctionDeg(val[7]), 1e-9);
    const DeviceArray d = m.toDeviceArray();
    EXPECT_EQ(d.values.size(), d.layout["count"].get<std::size_t>());
    EXPECT_EQ(d.layout["network"]["offset"].get<std::size_t>() +
                  d.layout["network"]["count"].get<std::size_t>(),
              d.values.size());
  }
}

TEST(TimeSplit, BlocksNeverShareTimeAndGuardsSeparateThem) {
  std::vector<double> t;
  for (int i = 0; i < 50 * 300; ++i) t.push_back(i * 0.02);
  SplitOptions o;
  const TimeSplit s = splitByTimeBlocks(t, {}, o);
  EXPECT_NEAR(double(s.test.size()) / double(t.size()), 0.2, 0.03);
  EXPECT_NEAR(double(s.validation.size()) / double(t.size()), 0.1, 0.03);
  // Every test sample is at least guardS away from every training sample.
  std::size_t j = 0;
  for (std::size_t i : s.test) {
    while (j + 1 < s.train.size() && t[s.train[j + 1]] <= t[i]) ++j;
    for (std::size_t k = j; k < std::min(j + 2, s.train.size()); ++k)
      EXPECT_GE(std::abs(t[s.train[k]] - t[i]), o.guardS - 1e-9);
  }
  EXPECT_EQ(splitByTimeBlocks(t, {}, o).test, s.test);  // deterministic
  o.seed = 2;
  EXPECT_NE(splitByTimeBlocks(t, {}, o).test, s.test);
}

// A first stage (deviation-table coefficients) plus a network that learns the residual: the model
// reproduces a correction the table alone cannot (a tilt term), keeps the stage through JSON and
// the device array, and drops a residual that only fits noise.
TEST(HeadingModel, LearnsTheResidualOfAFirstStageAndDropsAUselessOne) {
  const std::vector<double> base{0.5, 2.0, -1.0, 0.3, 0.2};  // A, B1, C1, B2, C2
  auto table = [&](double hDeg) {
    const double h = hDeg * M_PI / 180.0;
    return base[0] + base[1] * std::sin(h) + base[2] * std::cos(h) + base[3] * std::sin(2 * h) +
           base[4] * std::cos(2 * h);
  };
  std::vector<HeadingInput> in, val;
  std::vector<double> withTilt, tableOnly, valWithTilt, valTableOnly;
  for (int i = 0; i < 3000; ++i) {
    HeadingInput x;
    x.magneticHeadingDeg = std::fmod(i * 7.3, 360.0);
    x.rollRad = 0.15 * std::sin(i * 0.013);
    x.pitchRad = 0.1 * std::cos(i * 0.017);
    const double tilt = 8.0 * x.rollRad * std::cos(x.magneticHeadingDeg * M_PI / 180.0);
    const double noise = 0.05 * std::sin(i * 12.9898);  // deterministic, unlearnable
    (i % 5 == 0 ? val : in).push_back(x);
    (i % 5 == 0 ? valWithTilt : withTilt).push_back(table(x.magneticHeadingDeg) + tilt);
    (i % 5 == 0 ? valTableOnly : tableOnly).push_back(table(x.magneticHeadingDeg) + noise);
  }
  HeadingModelOptions o;
  TrainReport r;
  const HeadingModel m = HeadingModel::train(in, withTilt, val, valWithTilt, o, &r, base);
  double worst = 0;
  for (std::size_t i = 0; i < val.size(); ++i)
    worst = std::max(worst, std::abs(m.correctionDeg(val[i]) - valWithTilt[i]));
  EXPECT_LT(worst, 0.1);
  EXPECT_EQ(r.stopReason.find("residual dropped"), std::string::npos);
  const HeadingModel back = HeadingModel::fromJson(nlohmann::json::parse(m.toJson().dump()));
  EXPECT_EQ(back.baseFourier(), base);
  EXPECT_NEAR(back.correctionDeg(val[3]), m.correctionDeg(val[3]), 1e-9);
  const DeviceArray d = m.toDeviceArray();
  EXPECT_EQ(d.values.size(), d.layout["count"].get<std::size_t>());
  EXPECT_EQ(d.layout["base_fourier"]["offset"].get<std::size_t>() + base.size(), d.values.size());

  // Nothing beyond the table to learn: whatever the network keeps must not be worse than the
  // table on validation, and a dropped residual leaves exactly the table.
  TrainReport r2;
  const HeadingModel plain = HeadingModel::train(in, tableOnly, val, valTableOnly, o, &r2, base);
  double netSq = 0, tableSq = 0;
  for (std::size_t i = 0; i < val.size(); ++i) {
    netSq += std::pow(plain.correctionDeg(val[i]) - valTableOnly[i], 2);
    tableSq += std::pow(table(val[i].magneticHeadingDeg) - valTableOnly[i], 2);
  }
  EXPECT_LE(netSq, tableSq * (1 + 1e-9));
  if (r2.stopReason.find("residual dropped") != std::string::npos) {
    EXPECT_NEAR(plain.correctionDeg(val[0]), table(val[0].magneticHeadingDeg), 1e-9);
  }
  EXPECT_THROW((void)HeadingModel::train(in, withTilt, val, valWithTilt, o, nullptr, {1.0, 2.0}),
               std::invalid_argument);
}

// 2000 samples over every heading with a small tilt and the field that goes with them, every
// fifth one for validation; target(i, h) gives the wanted correction (deg) at heading h (rad).
namespace {
struct FieldSamples {
  std::vector<HeadingInput> in, val;
  std::vector<double> target, valTarget;
};
FieldSamples fieldSamples(const std::function<double(int, double)>& target) {
  FieldSamples s;
  for (int i = 0; i < 2000; ++i) {
    HeadingInput x;
    x.magneticHeadingDeg = std::fmod(i * 7.3, 360.0);
    x.rollRad = 0.05 * std::sin(i * 0.013);
    x.pitchRad = 0.04 * std::cos(i * 0.017);
    const double h = x.magneticHeadingDeg * M_PI / 180.0;
    x.field = Eigen::Vector3d(25 * std::cos(h), -25 * std::sin(h), 43);
    (i % 5 == 0 ? s.val : s.in).push_back(x);
    (i % 5 == 0 ? s.valTarget : s.target).push_back(target(i, h));
  }
  return s;
}
}  // namespace

// A field-refinement first stage is part of the model: saved, loaded and in the device array.
TEST(HeadingModel, AFieldRefinementFirstStageTravelsWithTheModel) {
  const auto [in, val, target, valTarget] =
      fieldSamples([](int, double h) { return 0.5 * std::sin(2 * h) + 0.3; });
  const magcal::heading::FieldRefinement field = magcal::heading::FieldRefinement::fromParameters(
      {0.01, 0.005, 0, 0.005, -0.01, 0, 0, 0, 0, 0.2, -0.1, 0, 0.3});
  HeadingModelOptions o;
  o.ensembleSize = 1;
  const HeadingModel m = HeadingModel::train(in, target, val, valTarget, o, nullptr, {}, field);
  const nlohmann::json j = m.toJson();
  ASSERT_TRUE(j.contains("base_field"));
  const HeadingModel back = HeadingModel::fromJson(nlohmann::json::parse(j.dump()));
  EXPECT_FALSE(back.baseField().empty());
  EXPECT_NEAR(back.correctionDeg(val[3]), m.correctionDeg(val[3]), 1e-9);
  // With the network's output zeroed the model is the refinement alone.
  nlohmann::json zeroed = j;
  for (auto& p : zeroed["network"]["parameters"]) p = 0.0;
  const HeadingModel alone = HeadingModel::fromJson(zeroed);
  EXPECT_NEAR(alone.correctionDeg(val[3]),
              field.correctionDeg(val[3].field, {val[3].rollRad, val[3].pitchRad}), 1e-9);
  const DeviceArray d = m.toDeviceArray();
  EXPECT_EQ(d.values.size(), d.layout["count"].get<std::size_t>());
  const std::size_t at = d.layout["base_field"]["offset"].get<std::size_t>();
  ASSERT_EQ(at + 13, d.values.size());
  EXPECT_FLOAT_EQ(d.values[at + 12], 0.3f);
  EXPECT_FLOAT_EQ(d.values[at + 9], 0.2f);
  zeroed["base_field"]["linear"] = {1.0, 2.0};
  EXPECT_THROW((void)HeadingModel::fromJson(zeroed), std::invalid_argument);
}

// A first stage that makes the validation blocks worse than no correction is dropped with the
// residual: the model then corrects nothing.
TEST(HeadingModel, ACorrectionNoBetterThanNoneIsDropped) {
  const auto [in, val, target, valTarget] =
      fieldSamples([](int i, double) { return 0.3 * std::sin(i * 12.9898); });  // unlearnable
  // A first stage fitted elsewhere: 2 deg off everywhere here.
  const magcal::heading::FieldRefinement off =
      magcal::heading::FieldRefinement::fromParameters({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2.0});
  HeadingModelOptions o;
  o.ensembleSize = 1;
  o.training.maxEpochs = 1;  // a residual that cannot learn to undo the offset in time
  TrainReport r;
  const HeadingModel m = HeadingModel::train(in, target, val, valTarget, o, &r, {}, off);
  EXPECT_NE(r.stopReason.find("correction dropped"), std::string::npos) << r.stopReason;
  EXPECT_TRUE(m.baseField().empty());
  for (std::size_t i = 0; i < val.size(); i += 37) EXPECT_EQ(m.correctionDeg(val[i]), 0.0);
  EXPECT_GT(r.firstStageValidationMseDeg2, r.noneValidationMseDeg2);
}

// An ensemble is the mean of its members: three networks trained from seeds 4, 5, 6 and stored
// as one network with their hidden units side by side give, sample for sample, the mean of the
// three trained alone; saved and loaded it is one 30-unit network with the same output.
TEST(HeadingModel, EnsembleIsTheMeanOfItsMembersInOneNetwork) {
  std::vector<HeadingInput> in, val;
  std::vector<double> t, tv;
  for (int i = 0; i < 1500; ++i) {
    HeadingInput s;
    s.magneticHeadingDeg = std::fmod(i * 7.31, 360.0);
    s.pitchRad = 0.1 * std::sin(i * 0.013);
    s.rollRad = 0.1 * std::cos(i * 0.007);
    const double h = s.magneticHeadingDeg * M_PI / 180;
    (i % 5 == 0 ? val : in).push_back(s);
    (i % 5 == 0 ? tv : t).push_back(2 * std::sin(h) + std::cos(3 * h) + 5 * s.rollRad);
  }
  HeadingModelOptions o;
  o.seed = 4;
  o.training.maxEpochs = 30;
  o.ensembleSize = 3;
  const HeadingModel ensemble = HeadingModel::train(in, t, val, tv, o);
  std::vector<HeadingModel> members;
  o.ensembleSize = 1;
  for (std::uint64_t s = 4; s < 7; ++s) {
    o.seed = s;
    members.push_back(HeadingModel::train(in, t, val, tv, o));
  }
  ASSERT_EQ(ensemble.network().sizes(), (std::vector<int>{4, 30, 1}));
  double spread = 0;
  for (std::size_t i = 0; i < val.size(); i += 17) {
    double mean = 0;
    for (const HeadingModel& m : members) mean += m.correctionDeg(val[i]) / 3.0;
    EXPECT_NEAR(ensemble.correctionDeg(val[i]), mean, 1e-9) << "sample " << i;
    spread = std::max(spread, std::abs(members[0].correctionDeg(val[i]) - mean));
  }
  EXPECT_GT(spread, 1e-6);  // the members differ, so the test can tell a mean from a member
  const HeadingModel back = HeadingModel::fromJson(nlohmann::json::parse(ensemble.toJson().dump()));
  EXPECT_NEAR(back.correctionDeg(val[5]), ensemble.correctionDeg(val[5]), 1e-9);
}
