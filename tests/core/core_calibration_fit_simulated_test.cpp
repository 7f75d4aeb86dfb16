// Recovery of known parameters from simulated sessions: hard iron within 3 sigma of its reported
// uncertainty, heading error due to the calibration near the Cramer-Rao bound of
// calibration-facts.md, limited tilt, gross outliers with the robust fit, any input unit.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "core/calibration/fit.h"
#include "core/common/input_error.h"
#include "core/io/magnetometer_reader.h"
#include "core/io/table.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal {
namespace {

struct SeedStats {
  double headingRms = 0;  // RMS over seeds of the per-seed heading error RMS
  double zRms = 0;        // RMS of hard-iron errors in units of their reported sigma
  int beyond3Sigma = 0;
  int checks = 0;
  double predictedRms = 0;
  int dipFits = 0;
};

// accelSign: 0 no accelerometer, +1 specific force as simulated (z up), -1 its negative.
SeedStats runSeeds(sim::ScenarioOptions so, FitOptions fo, int seeds, bool withFieldPrior = false,
                   int accelSign = 0) {
  SeedStats s;
  double hs = 0, zs = 0, ps = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    so.seed = static_cast<unsigned>(seed);
    const auto data = sim::simulate(so);
    if (withFieldPrior) fo.expectedFieldStrength = so.fieldStrength * so.unitsPerMicrotesla;
    fo.accelerometer.clear();
    for (const auto& a : data.accelerometer)
      if (accelSign != 0) fo.accelerometer.push_back(accelSign * a);
    const FitResult r = fitCalibration(data.mag, fo);
    if (accelSign != 0 && so.scenario == sim::Scenario::Tilt30) {
      EXPECT_TRUE(r.accelerometerAlignment.used) << r.report();
      ++s.dipFits;
    }
    const double h =
        sim::headingErrorRmsDeg(r.calibration, data.model, so.fieldStrength, so.dipDeg);
    hs += h * h;
    ps += r.predictedHeadingErrorDeg * r.predictedHeadingErrorDeg;
    for (int i = 0; i < 3; ++i) {
      const double z =
          (r.calibration.hardIron(i) - data.truth.hardIron(i)) / r.uncertainty.hardIron(i);
      zs += z * z;
      ++s.checks;
      if (std::abs(z) > 3) ++s.beyond3Sigma;
    }
  }
  s.headingRms = std::sqrt(hs / seeds);
  s.zRms = std::sqrt(zs / s.checks);
  s.predictedRms = std::sqrt(ps / seeds);
  return s;
}

TEST(FitSimulated, FullSphereFullFitRecoversHardIronAndHeadingNearNoiseBound) {
  sim::ScenarioOptions so;  // tumble, N = 1000, sigma = 0.5 uT, |B| = 50, dip 60
  FitOptions fo;
  fo.model = FitModel::Full;
  const SeedStats s = runSeeds(so, fo, 40);
  std::printf(
      "tumble full: heading %.4f deg RMS (bound 0.096), predicted %.4f, hard-iron z RMS %.2f, "
      "%d of %d beyond 3 sigma\n",
      s.headingRms, s.predictedRms, s.zRms, s.beyond3Sigma, s.checks);
  EXPECT_LT(s.headingRms, 1.2 * 0.096);
  EXPECT_LE(s.beyond3Sigma, 2);
  EXPECT_GT(s.zRms, 0.7);  // the reported uncertainty is honest, neither too small ...
  EXPECT_LT(s.zRms, 1.3);  // ... nor too large
  EXPECT_NEAR(s.predictedRms, s.headingRms, 0.35 * s.headingRms);
}

TEST(FitSimulated, AutoOnFullSphereIsAsGoodAsFull) {
  sim::ScenarioOptions so;
  const SeedStats s = runSeeds(so, FitOptions{}, 20);
  const SeedStats acc = runSeeds(so, FitOptions{}, 20, false, 1);
  std::printf("tumble auto: heading %.4f deg RMS (%.4f with accelerometer), hard-iron z RMS %.2f\n",
              s.headingRms, acc.headingRms, s.zRms);
  EXPECT_LT(s.headingRms, 1.2 * 0.096);
  EXPECT_LE(s.beyond3Sigma, 1);
  // Full coverage needs no dip constraint: accelerometer data must not make it worse.
  EXPECT_LE(acc.headingRms, 1.001 * s.headingRms);
}

// calibration-facts.md: full (9) at tilt <= 30 deg, N = 1000: 0.25 deg (0.31 at N = 650).
constexpr double kTilt30Bound650 = 0.25 * 1.2403;  // sqrt(1000 / 650)

TEST(FitSimulated, LimitedTiltStaysNearTheNoiseBound) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Tilt30;
  so.samples = 650;
  FitOptions noRobust;  // robust is the default on heavy tails; --no-robust
  noRobust.robust = false;
  const SeedStats plain = runSeeds(so, noRobust, 20);
  const SeedStats prior = runSeeds(so, FitOptions{}, 20, true);
  FitOptions sphere;
  sphere.model = FitModel::Sphere;
  const SeedStats hardIronOnly = runSeeds(so, sphere, 20);
  std::printf(
      "tilt30 auto N=650: heading %.4f deg RMS (no WMM), %.4f deg with WMM field strength "
      "(9-parameter bound %.3f; sphere-only %.3f); hard-iron z RMS %.2f / %.2f, "
      "%d / %d of %d beyond 3 sigma\n",
      plain.headingRms, prior.headingRms, kTilt30Bound650, hardIronOnly.headingRms, plain.zRms,
      prior.zRms, plain.beyond3Sigma, prior.beyond3Sigma, plain.checks);
  EXPECT_LT(plain.headingRms, 1.2 * kTilt30Bound650);
  EXPECT_LT(prior.headingRms, 1.2 * kTilt30Bound650);
  EXPECT_LT(plain.headingRms, 0.5 * hardIronOnly.headingRms);  // the soft iron is needed
  // Known weakness: on a cap the shape is held at the (biased) algebraic solution and the
  // covariance does not carry that bias, so hard-iron errors are about 2.9 times the reported
  // sigma. Guard that it does not get worse.
  EXPECT_LT(plain.zRms, 3.0);
}

// With the accelerometer the joint dip fit (dip_fit.h) replaces the anchored narrow-tilt fit.
// The goal is 0.16 deg; this fit reaches about 0.18 (20 seeds) and its own covariance,
// which the z test below shows to be honest, predicts about 0.21: the 0.16 would need still
// more information than the dip gives (it leaves the azimuth of each sample free).
TEST(FitSimulated, LimitedTiltWithAccelerometerDipBeatsMagnetometerOnly) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Tilt30;
  so.samples = 650;
  FitOptions noRobust;  // robust is the default on heavy tails; --no-robust
  noRobust.robust = false;
  const SeedStats plain = runSeeds(so, noRobust, 20);
  const SeedStats dip = runSeeds(so, FitOptions{}, 20, false, 1);
  const SeedStats flipped = runSeeds(so, FitOptions{}, 20, false, -1);  // z-down convention
  std::printf(
      "tilt30 N=650: with accelerometer dip %.4f deg RMS (goal 0.16, predicted %.4f), without "
      "%.4f; hard-iron z RMS %.2f, %d of %d beyond 3 sigma; flipped accelerometer %.4f\n",
      dip.headingRms, dip.predictedRms, plain.headingRms, dip.zRms, dip.beyond3Sigma, dip.checks,
      flipped.headingRms);
  EXPECT_EQ(dip.dipFits, 20);
  EXPECT_LT(dip.headingRms, 0.20);
  EXPECT_LT(dip.headingRms, 0.75 * plain.headingRms);
  // The hard-iron uncertainty is honest now: errors within 3 sigma, z RMS near 1.
  EXPECT_LE(dip.beyond3Sigma, 2);
  EXPECT_GT(dip.zRms, 0.7);
  EXPECT_LT(dip.zRms, 1.3);
  EXPECT_NEAR(dip.predictedRms, dip.headingRms, 0.35 * dip.headingRms);
  // d is free, so the accelerometer's sign convention does not matter.
  EXPECT_NEAR(flipped.headingRms, dip.headingRms, 1e-6);
}

TEST(FitSimulated, LimitedTiltDipFitIsExactOnNoiseFreeData) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Tilt30;
  so.samples = 650;
  so.noise = 0.0;
  so.accelNoise = 0.0;
  so.seed = 4;
  const auto data = sim::simulate(so);
  FitOptions fo;
  fo.accelerometer = data.accelerometer;
  const FitResult r = fitCalibration(data.mag, fo);
  ASSERT_TRUE(r.accelerometerAlignment.used) << r.report();
  EXPECT_LT((r.calibration.hardIron - data.truth.hardIron).norm(), 1e-5) << r.report();
  // Same ellipsoid: W up to the overall scale, which R carries.
  const Eigen::Matrix3d w =
      r.calibration.softIron / std::cbrt(r.calibration.softIron.determinant());
  const Eigen::Matrix3d t = data.truth.softIron / std::cbrt(data.truth.softIron.determinant());
  EXPECT_LT((w - t).norm(), 1e-6);
  const Eigen::AngleAxisd q(data.model.distortion().inverse() * data.truth.softIron.inverse());
  const Eigen::Vector3d rTrue = q.angle() * q.axis() * 180.0 / 3.14159265358979;
  EXPECT_LT((r.accelerometerAlignment.rotationDeg - rTrue).norm(), 1e-4);
  EXPECT_NEAR(r.accelerometerAlignment.dipDeg, 60.0, 1e-6);
  EXPECT_LT(sim::headingErrorRmsDeg(r.calibration, data.model, 50, 60), 1e-5);
}

TEST(FitSimulated, LimitedTiltDipFitRefusesAnAccelerometerThatDoesNotSeeGravity) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Tilt30;
  so.samples = 650;
  const auto data = sim::simulate(so);
  FitOptions fo;
  fo.accelerometer.assign(data.accelerometer.rbegin(), data.accelerometer.rend());  // misaligned
  const FitResult r = fitCalibration(data.mag, fo);
  const FitResult plain = fitCalibration(data.mag);
  EXPECT_FALSE(r.accelerometerAlignment.used);
  bool warned = false;
  for (const auto& w : r.verdict.warnings)
    warned |= w.find("accelerometer not used") != std::string::npos;
  EXPECT_TRUE(warned) << r.report();
  EXPECT_LT((r.calibration.hardIron - plain.calibration.hardIron).norm(), 1e-12);
}

TEST(FitSimulated, LimitedTiltDipFitReportsAlignmentAndSurvivesDynamicAcceleration) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Tilt30;
  so.samples = 650;
  double clean = 0, shaken = 0;
  int downweighted = 0;
  for (int seed = 1; seed <= 10; ++seed) {
    so.seed = static_cast<unsigned>(seed);
    const auto data = sim::simulate(so);
    FitOptions fo;
    fo.accelerometer = data.accelerometer;
    const FitResult a = fitCalibration(data.mag, fo);
    ASSERT_TRUE(a.accelerometerAlignment.used);
    EXPECT_NEAR(a.accelerometerAlignment.dipDeg, so.dipDeg,
                4 * a.accelerometerAlignment.dipSigmaDeg);
    // Q against the truth's rotation part C^-1 S^-1 (S the symmetric correction).
    const Eigen::AngleAxisd q(data.model.distortion().inverse() * data.truth.softIron.inverse());
    const Eigen::Vector3d rTrue = q.angle() * q.axis() * 180.0 / 3.14159265358979;
    const Eigen::Vector3d dr = a.accelerometerAlignment.rotationDeg - rTrue;
    for (int k = 0; k < 2; ++k)  // about the horizontal axes; the vertical one is weak on a cap
      EXPECT_LT(std::abs(dr(k)), 4 * a.accelerometerAlignment.rotationSigmaDeg(k) + 0.05) << k;
    EXPECT_NE(a.report().find("joint dip fit"), std::string::npos);
    // 10 % of the samples taken while the unit is jerked (2 m/s^2 in a random direction).
    std::mt19937 rng(static_cast<unsigned>(seed));
    std::normal_distribution<double> g(0.0, 1.0);
    for (std::size_t i = 0; i < fo.accelerometer.size(); i += 10)
      fo.accelerometer[i] += 2.0 * Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const FitResult b = fitCalibration(data.mag, fo);
    downweighted += static_cast<int>(b.accelerometerAlignment.downweighted);
    const double ha = sim::headingErrorRmsDeg(a.calibration, data.model, 50, 60);
    const double hb = sim::headingErrorRmsDeg(b.calibration, data.model, 50, 60);
    clean += ha * ha;
    shaken += hb * hb;
  }
  clean = std::sqrt(clean / 10);
  shaken = std::sqrt(shaken / 10);
  std::printf(
      "tilt30 dip fit: clean %.4f deg, 10 %% jerked accelerometer samples %.4f deg (%d "
      "down-weighted)\n",
      clean, shaken, downweighted);
  EXPECT_LT(shaken, 1.15 * clean);
  EXPECT_GT(downweighted, 10 * 52);  // of the 10 x 65 jerked samples
}

// x-io Fusion (never turned over, accelerometer recorded): how constant is the dip angle under
// the magnetometer-only result and under the joint dip fit?
TEST(FitSimulated, DISABLED_XioFusionDipConsistency) {
  const std::string path = std::string(MAGCAL_TEST_DATA_DIR) + "/xio-fusion/sensor_data.csv";
  const auto data = io::parseMagnetometer(io::readTextFile(path), path);
  FitOptions fo;
  const FitResult plain = fitCalibration(data.mag, fo);
  fo.accelerometer = data.acc;
  const FitResult dip = fitCalibration(data.mag, fo);
  auto spread = [&](const Calibration& c, const Eigen::Matrix3d& q) {
    std::vector<double> d;
    for (std::size_t i = 0; i < data.mag.size(); ++i)
      d.push_back(
          std::asin(std::clamp(
              (q * c.apply(data.mag[i])).normalized().dot(-data.acc[i].normalized()), -1.0, 1.0)) *
          57.29578);
    std::vector<double> a = d;
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    const double med = a[a.size() / 2];
    for (auto& x : a) x = std::abs(x - med);
    std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
    return std::pair<double, double>(med, 1.4826 * a[a.size() / 2]);
  };
  const auto p = spread(plain.calibration, Eigen::Matrix3d::Identity());
  const auto d = spread(dip.calibration, dip.accelerometerAlignment.rotation);
  const auto d0 = spread(dip.calibration, Eigen::Matrix3d::Identity());
  std::printf(
      "x-io: %s dip median %.2f, MAD-sigma %.2f deg; joint dip fit %.2f, %.2f (without Q "
      "%.2f, %.2f)\n",
      toString(plain.model).c_str(), p.first, p.second, d.first, d.second, d0.first, d0.second);
}

TEST(FitSimulated, DISABLED_LimitedTiltDipPerSeed) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Tilt30;
  so.samples = 1000;
  for (int seed = 1; seed <= 8; ++seed) {
    so.seed = static_cast<unsigned>(seed);
    const auto data = sim::simulate(so);
    FitOptions fo;
    fo.accelerometer = data.accelerometer;
    const FitResult r = fitCalibration(data.mag, fo);
    const Eigen::Matrix3d cinv = data.model.distortion().inverse();
    const Eigen::Matrix3d qTrue = cinv * data.truth.softIron.inverse();
    const Eigen::AngleAxisd aa(qTrue);
    const Eigen::Vector3d rTrue = aa.angle() * aa.axis() * 57.29578;
    const Eigen::Vector3d e = r.calibration.hardIron - data.truth.hardIron;
    const Eigen::Vector3d z = e.cwiseQuotient(r.uncertainty.hardIron);
    std::printf(
        "seed %d: heading %.3f pred %.3f, b err (%.2f %.2f %.2f) z (%.1f %.1f %.1f), R %.3f, "
        "Q (%.2f %.2f %.2f) true (%.2f %.2f %.2f), dip %.2f, it %d %s\n",
        seed, sim::headingErrorRmsDeg(r.calibration, data.model, 50, 60),
        r.predictedHeadingErrorDeg, e.x(), e.y(), e.z(), z.x(), z.y(), z.z(),
        r.calibration.fieldStrength, r.accelerometerAlignment.rotationDeg.x(),
        r.accelerometerAlignment.rotationDeg.y(), r.accelerometerAlignment.rotationDeg.z(),
        rTrue.x(), rTrue.y(), rTrue.z(), r.accelerometerAlignment.dipDeg, r.iterations,
        r.terminationReason.c_str());
  }
}

TEST(FitSimulated, DISABLED_LimitedTiltDipDiagnostics) {
  const char* env = std::getenv("MAGCAL_SEEDS");
  const int seeds = env ? std::atoi(env) : 20;
  for (std::size_t n : {650u, 1000u}) {
    sim::ScenarioOptions so;
    so.scenario = sim::Scenario::Tilt30;
    so.samples = n;
    const SeedStats plain = runSeeds(so, FitOptions{}, seeds);
    const SeedStats dip = runSeeds(so, FitOptions{}, seeds, false, 1);
    const SeedStats flipped = runSeeds(so, FitOptions{}, seeds, false, -1);
    const SeedStats wmm = runSeeds(so, FitOptions{}, seeds, true, 1);
    std::printf(
        "tilt30 N=%zu: without accel %.4f (z %.2f), dip %.4f (z %.2f, %d beyond 3 sigma, "
        "predicted %.4f), flipped accel %.4f, dip + WMM %.4f (z %.2f)\n",
        n, plain.headingRms, plain.zRms, dip.headingRms, dip.zRms, dip.beyond3Sigma,
        dip.predictedRms, flipped.headingRms, wmm.headingRms, wmm.zRms);
  }
}

TEST(FitSimulated, LimitedTiltWarnsAndDoesNotRunAway) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Tilt30;
  so.samples = 650;
  FitOptions fo;
  fo.model = FitModel::Full;
  const auto data = sim::simulate(so);
  const FitResult r = fitCalibration(data.mag, fo);
  // An unconstrained geometric fit sends the centre tens of uT away here (a flat ellipsoid).
  EXPECT_LT((r.calibration.hardIron - data.truth.hardIron).norm(), 15.0) << r.report();
  EXPECT_NEAR(r.calibration.fieldStrength, 50.0, 5.0);
  bool warned = false;
  for (const auto& w : r.verdict.warnings) warned |= w.find("narrow tilt") != std::string::npos;
  EXPECT_TRUE(warned) << r.report();
}

TEST(FitSimulated, RobustFitWithFivePercentOutliersNearCleanFigure) {
  sim::ScenarioOptions so;
  const SeedStats clean = runSeeds(so, FitOptions{}, 20);
  so.outlierFraction = 0.05;
  FitOptions robust;
  robust.robust = true;
  const SeedStats r = runSeeds(so, robust, 20);
  FitOptions noRobust;  // robust is the default on heavy tails; --no-robust
  noRobust.robust = false;
  const SeedStats plain = runSeeds(so, noRobust, 20);
  std::printf("outliers 5 %%: robust %.4f deg, plain %.4f deg, clean %.4f deg\n", r.headingRms,
              plain.headingRms, clean.headingRms);
  EXPECT_LT(r.headingRms, 1.3 * clean.headingRms);
  EXPECT_GT(plain.headingRms, r.headingRms);  // the outliers do hurt a plain fit
}

TEST(FitSimulated, AnyInputUnitGivesTheSameCalibration) {
  sim::ScenarioOptions so;
  so.seed = 5;
  const auto ut = sim::simulate(so);
  const FitResult a = fitCalibration(ut.mag);
  for (const double units : {10.0, 6.6667, 0.01}) {  // mG, raw counts, gauss
    sim::ScenarioOptions s2 = so;
    s2.unitsPerMicrotesla = units;
    s2.unit = "other";
    const auto d = sim::simulate(s2);
    FitOptions fo;
    fo.unit = "other";
    const FitResult b = fitCalibration(d.mag, fo);
    EXPECT_EQ(a.model, b.model);
    EXPECT_LT((b.calibration.hardIron / units - a.calibration.hardIron).norm(), 1e-6);
    EXPECT_NEAR(b.calibration.fieldStrength / units, a.calibration.fieldStrength, 1e-6);
    EXPECT_LT((b.calibration.softIron - a.calibration.softIron).norm(), 1e-8);
    EXPECT_NEAR(sim::headingErrorRmsDeg(b.calibration, d.model, 50, 60),
                sim::headingErrorRmsDeg(a.calibration, ut.model, 50, 60), 1e-6);
  }
}

TEST(FitSimulated, PlanarDataIsRefusedWithAReason) {
  sim::ScenarioOptions so;
  so.scenario = sim::Scenario::Planar;
  const auto data = sim::simulate(so);
  FitOptions fo;
  fo.model = FitModel::Full;
  const FitResult r = fitCalibration(data.mag, fo);
  EXPECT_FALSE(r.verdict.pass) << r.report();
  bool planar = false;
  for (const auto& w : r.verdict.warnings) planar |= w.find("planar") != std::string::npos;
  EXPECT_TRUE(planar) << r.report();
  EXPECT_TRUE(r.calibration.hardIron.allFinite());
}

TEST(FitSimulated, MatlabDocumentedExampleIsReproduced) {
  // MATLAB magcal docs: centre [-50 20 100], semi-axes [30 20 50] gives expmfs 31.07.
  std::vector<Eigen::Vector3d> d;
  for (int i = 0; i < 500; ++i) {
    const double z = -1.0 + 2.0 * (i + 0.5) / 500, phi = i * 2.399963229728653;
    const Eigen::Vector3d u(std::sqrt(1 - z * z) * std::cos(phi),
                            std::sqrt(1 - z * z) * std::sin(phi), z);
    d.push_back(Eigen::Vector3d(-50, 20, 100) + Eigen::Vector3d(30, 20, 50).cwiseProduct(u));
  }
  for (FitModel m : {FitModel::Diagonal, FitModel::Full, FitModel::Auto}) {
    FitOptions fo;
    fo.model = m;
    const FitResult r = fitCalibration(d, fo);
    EXPECT_LT((r.calibration.hardIron - Eigen::Vector3d(-50, 20, 100)).norm(), 1e-6) << toString(m);
    EXPECT_NEAR(r.calibration.fieldStrength, 31.07, 0.005) << toString(m);
    const Eigen::Vector3d expect = Eigen::Vector3d(30, 20, 50).cwiseInverse() * std::cbrt(30000.0);
    EXPECT_LT((r.calibration.softIron.diagonal() - expect).norm(), 1e-6) << toString(m);
    EXPECT_LT(r.residualRms, 1e-6);
  }
}

TEST(FitSimulated, BadInputIsRejectedWithAMessage) {
  std::vector<Eigen::Vector3d> few(5, Eigen::Vector3d(1, 2, 3));
  EXPECT_THROW(fitCalibration(few), InputError);
  std::vector<Eigen::Vector3d> same(100, Eigen::Vector3d(1, 2, 3));
  try {
    fitCalibration(same);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("identical"), std::string::npos);
  }
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 100; ++i) line.emplace_back(i, 2.0 * i, 3.0 * i);
  try {
    fitCalibration(line);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("collinear"), std::string::npos);
  }
  auto good = sim::simulate({}).mag;
  good[17] = Eigen::Vector3d(1, NAN, 0);
  try {
    fitCalibration(good);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 18);
  }
  FitOptions fo;
  fo.accelerometer.resize(3);
  EXPECT_THROW(fitCalibration(sim::simulate({}).mag, fo), InputError);
  EXPECT_THROW(fitModelFromString("ellipse"), std::invalid_argument);
  EXPECT_EQ(fitModelFromString("diag"), FitModel::Diagonal);
}

TEST(FitSimulated, CancellationStopsTheFit) {
  FitOptions fo;
  fo.cancelled = [] { return true; };
  EXPECT_THROW(fitCalibration(sim::simulate({}).mag, fo), std::runtime_error);
}

TEST(FitSimulated, ReportNamesModelVerdictAndUncertainty) {
  const auto data = sim::simulate({});
  const FitResult r = fitCalibration(data.mag);
  const std::string text = r.report();
  EXPECT_NE(text.find("Model: "), std::string::npos);
  EXPECT_NE(text.find("Verdict: PASS"), std::string::npos) << text;
  EXPECT_NE(text.find("+-"), std::string::npos);
  EXPECT_EQ(r.candidates.size(), 4u);  // keep, sphere, diag, full
  EXPECT_EQ(r.candidates[0].model, FitModel::Keep);
  std::printf("%s", text.c_str());
}

}  // namespace
}  // namespace magcal
