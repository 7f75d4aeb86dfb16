// Heading consistency with the gyroscope (gyro_heading.h) on simulated hand-held calibration
// motions with known truth, each seed drawing its own motion, sensor error model and gyroscope
// errors (bias, scale, cross-axis, noise): the check ranks a calibration with a heading error
// below the true one and ignores what does not change heading; and its use in fitCalibration's
// choice (model_choice.h: confirmWithGyroscope).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>

#include "core/calibration/fit.h"
#include "core/calibration/gyro_heading.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal {
namespace {

constexpr double kFieldUt = 50.0, kDipDeg = 60.0, kGravity = 9.81;

struct Session {
  std::vector<Eigen::Vector3d> mag, gyro, acc;
  std::vector<double> time;
  ErrorModel model;
  Calibration truth;
};

// Slow turning about the vertical with pitch and roll swings (a technician's calibration
// motion, BROAD-like): yaw rate, swing amplitudes (35-65 deg) and frequencies drawn per seed.
// The gyroscope reads (I + E) omega + bias + noise; the accelerometer gravity plus 0.2 m/s^2 of
// hand acceleration; the magnetometer the seed's error model plus 0.3 uT.
Session handMotion(unsigned seed, double seconds = 120.0, double rateHz = 50.0,
                   double gyroBias = 0.01, double gyroMisalignmentDeg = 0.0,
                   double gyroResponseScale = 1.0, bool hardIronOnly = false) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> n(0.0, 1.0);
  const double yawRate = (0.3 + 0.4 * u(rng)) * (u(rng) < 0.5 ? -1 : 1);  // rad/s, mean
  const double yawSwing = 0.3 + 0.5 * u(rng), yawFreq = 0.2 + 0.3 * u(rng);
  const double pitchAmp = (35 + 30 * u(rng)) * M_PI / 180, pitchFreq = 0.15 + 0.2 * u(rng);
  const double rollAmp = (35 + 30 * u(rng)) * M_PI / 180, rollFreq = 0.1 + 0.2 * u(rng);
  const double phase = 6.28 * u(rng);
  const auto attitude = [&](double t) {  // body (FRD) to NED
    const double yaw = yawRate * t + yawSwing / yawFreq * std::sin(yawFreq * t + phase);
    return Eigen::Quaterniond(
        Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
        Eigen::AngleAxisd(pitchAmp * std::sin(pitchFreq * t + 2 * phase),
                          Eigen::Vector3d::UnitY()) *
        Eigen::AngleAxisd(rollAmp * std::sin(rollFreq * t + 1.0), Eigen::Vector3d::UnitX()));
  };
  Eigen::Matrix3d gyroResponse = Eigen::Matrix3d::Identity();
  for (int a = 0; a < 3; ++a) gyroResponse(a, a) += gyroResponseScale * 0.01 * (2 * u(rng) - 1);
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b)
      gyroResponse(a, b) = gyroResponse(b, a) = gyroResponseScale * 0.005 * (2 * u(rng) - 1);
  // The gyroscope's axes turned from the magnetometer's (BROAD: 0.6-1.2 deg).
  const Eigen::Vector3d axis = Eigen::Vector3d(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
  gyroResponse =
      gyroResponse *
      Eigen::AngleAxisd(gyroMisalignmentDeg * M_PI / 180, axis.normalized()).toRotationMatrix();
  const Eigen::Vector3d bias =
      gyroBias * Eigen::Vector3d(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1);
  Session s;
  s.model = sim::randomModel(seed);
  if (hardIronOnly) {  // magnetometer axes exactly the gyroscope's
    ErrorModel m;
    m.hardIronField = s.model.hardIronField;
    s.model = m;
  }
  s.truth = s.model.calibration(kFieldUt);
  const double dip = kDipDeg * M_PI / 180;
  const Eigen::Vector3d field(kFieldUt * std::cos(dip), 0.0, kFieldUt * std::sin(dip));  // NED
  constexpr double h = 1e-4;
  for (double t = 0; t < seconds; t += 1.0 / rateHz) {
    const Eigen::Quaterniond q = attitude(t);
    const Eigen::Quaterniond step = q.conjugate() * attitude(t + h);
    const Eigen::Vector3d omega = 2.0 * step.vec() / h * (step.w() < 0 ? -1 : 1);
    s.time.push_back(t);
    s.gyro.push_back(gyroResponse * omega + bias + 0.003 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
    s.acc.push_back(q.conjugate() * Eigen::Vector3d(0, 0, -kGravity) +
                    0.2 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
    s.mag.push_back(s.model.forward(q.conjugate() * field) +
                    0.3 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
  }
  return s;
}

// The truth with a symmetric, trace-free shape error of relative size `size` in the x-y plane:
// a two-cycle heading error of about `size` rad.
Calibration withShapeError(Calibration c, double size) {
  Eigen::Matrix3d e = Eigen::Matrix3d::Identity();
  e(0, 0) += size;
  e(1, 1) -= size;
  e(0, 1) = e(1, 0) = 0.5 * size;
  c.softIron = e * c.softIron;
  return c;
}

GyroHeadingCheck checkOf(const Session& s, const Calibration* bootstrap = nullptr) {
  auto check = GyroHeadingCheck::build(s.mag, s.gyro, s.acc, s.time, nullptr, bootstrap);
  if (!check) throw std::runtime_error("no gyroscope heading check");
  return *check;
}

TEST(GyroHeading, RanksAHeadingErrorBelowTheTruthOnEverySeed) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const Session s = handMotion(seed);
    const GyroHeadingCheck check = checkOf(s);
    const Calibration wrong = withShapeError(s.truth, 0.02);
    const GyroHeadingScore truth = check.score(s.truth), bad = check.score(wrong);
    const double t = gyroHeadingT(truth, bad);
    std::printf(
        "seed %u: %zu pairs in %zu blocks; truth %.3f deg, shape error (%.2f deg of "
        "heading) %.3f deg, t %.1f\n",
        seed, check.pairs(), check.blocks(), truth.rmsDeg,
        sim::headingErrorRmsDeg(wrong, s.model, kFieldUt, kDipDeg), bad.rmsDeg, t);
    EXPECT_GT(t, kGyroHeadingSignificance) << "seed " << seed;
    EXPECT_LT(truth.rmsDeg, bad.rmsDeg) << "seed " << seed;
  }
}

TEST(GyroHeading, TwoEqualCalibrationsAreNotToldApart) {
  // A calibration and the same one scaled (field strength, overall gain) give every direction
  // alike: the score must not move, so the t against it is 0.
  const Session s = handMotion(3);
  const GyroHeadingCheck check = checkOf(s);
  Calibration scaled = s.truth;
  scaled.softIron *= 1.07;
  scaled.fieldStrength *= 1.07;
  const GyroHeadingScore a = check.score(s.truth), b = check.score(scaled);
  EXPECT_NEAR(a.rmsDeg, b.rmsDeg, 1e-9);
  EXPECT_NEAR(gyroHeadingT(a, b), 0.0, 1e-6);
}

TEST(GyroHeading, TheGyroscopeBiasIsRemoved) {
  // 0.05 rad/s (3 deg/s, a poor MEMS part uncompensated) turns a 4 s pair by 11 deg; after the
  // regression the score is within 10 % of the one with a tenth of that bias.
  const Session small = handMotion(5, 120.0, 50.0, 0.005);
  const Session large = handMotion(5, 120.0, 50.0, 0.05);
  const double a = checkOf(small).score(small.truth).rmsDeg;
  const auto bootstrapped =
      GyroHeadingCheck::build(large.mag, large.gyro, large.acc, large.time, nullptr, &large.truth);
  ASSERT_TRUE(bootstrapped);
  const double b = bootstrapped->score(large.truth).rmsDeg;
  const double linearOnly = checkOf(large).score(large.truth).rmsDeg;
  std::printf("bias 0.005 rad/s: %.3f deg; 0.05 rad/s: %.3f deg (%.3f without the bootstrap)\n", a,
              b, linearOnly);
  EXPECT_LT(b, 1.1 * a);
}

TEST(GyroHeading, AResponseErrorThatShowsIsRegressed) {
  // The simulated gyroscopes read 1 % scale and 0.5 % cross-axis errors: over 60-120 deg turns
  // per 4 s pair that is a degree, which the held-out blocks see on every seed.
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Session s = handMotion(seed);
    const GyroHeadingCheck check = checkOf(s, &s.truth);
    EXPECT_TRUE(check.regressesResponse()) << "seed " << seed;
  }
  // An ideal gyroscope on a magnetometer with only hard iron: nothing turns one frame against
  // the other, the 9 parameters only fit noise, and the held-out blocks say so on most seeds.
  // (With the seed's full error model they are regressed even for an ideal gyroscope: the
  // symmetric calibration leaves the non-orthogonality's rotation, which E takes up.)
  int regressed = 0;
  for (unsigned seed = 1; seed <= 4; ++seed) {
    const Session s = handMotion(seed, 120.0, 50.0, 0.01, 0.0, 0.0, true);
    regressed += checkOf(s, &s.truth).regressesResponse();
  }
  EXPECT_LE(regressed, 1);
}

TEST(GyroHeading, APauseInTheRecordingBreaksThePairs) {
  // 20 s cut out of the middle: the unit has turned meanwhile, so a pair across the gap would
  // carry a wrong rotation and a large residual.
  Session s = handMotion(2);
  Session cut;
  for (std::size_t i = 0; i < s.time.size(); ++i) {
    if (s.time[i] > 50 && s.time[i] < 70) continue;
    cut.mag.push_back(s.mag[i]);
    cut.gyro.push_back(s.gyro[i]);
    cut.acc.push_back(s.acc[i]);
    cut.time.push_back(s.time[i]);
  }
  const GyroHeadingCheck whole = checkOf(s), gapped = checkOf(cut);
  EXPECT_LT(gapped.pairs(), whole.pairs());
  EXPECT_LT(gapped.score(s.truth).rmsDeg, 1.2 * whole.score(s.truth).rmsDeg);
}

TEST(GyroHeading, NeedsGyroscopeAccelerometerAndTimeStamps) {
  const Session s = handMotion(1, 60.0);
  EXPECT_TRUE(GyroHeadingCheck::build(s.mag, s.gyro, s.acc, s.time));
  EXPECT_FALSE(GyroHeadingCheck::build(s.mag, {}, s.acc, s.time));
  EXPECT_FALSE(GyroHeadingCheck::build(s.mag, s.gyro, {}, s.time));
  EXPECT_FALSE(GyroHeadingCheck::build(s.mag, s.gyro, s.acc, {}));
  const Session brief = handMotion(1, 3.0);  // fewer blocks than kGyroHeadingMinBlocks
  EXPECT_FALSE(GyroHeadingCheck::build(brief.mag, brief.gyro, brief.acc, brief.time));
  std::vector<double> frozen(s.time.size(), 1.0);  // no time passes
  EXPECT_FALSE(GyroHeadingCheck::build(s.mag, s.gyro, s.acc, frozen));
}

FitOptions withImu(const Session& s) {
  FitOptions o;
  o.gyroscope = s.gyro;
  o.accelerometer = s.acc;
  o.time = s.time;
  o.expectedDipDeg = kDipDeg;
  return o;
}

TEST(GyroHeadingChoice, KeepsAGoodCurrentCalibrationAndReplacesABadOne) {
  for (unsigned seed : {11u, 12u, 13u}) {
    const Session s = handMotion(seed);
    FitOptions o = withImu(s);
    o.current = s.truth;
    const FitResult good = fitCalibration(s.mag, o);
    EXPECT_EQ(good.model, FitModel::Keep) << "seed " << seed << "\n" << good.report();
    EXPECT_NE(good.verdict.summary.find("no recalibration needed"), std::string::npos);
    o.current = withShapeError(s.truth, 0.03);
    const FitResult bad = fitCalibration(s.mag, o);
    const double before = sim::headingErrorRmsDeg(*o.current, s.model, kFieldUt, kDipDeg);
    const double after = sim::headingErrorRmsDeg(bad.calibration, s.model, kFieldUt, kDipDeg);
    std::printf("seed %u: current with a shape error %.2f deg -> %s %.2f deg\n", seed, before,
                toString(bad.model).c_str(), after);
    EXPECT_NE(bad.model, FitModel::Keep) << bad.report();
    EXPECT_LT(after, 0.5 * before);
  }
}

TEST(GyroHeadingChoice, TheStreamBehindSpacedSamplesIsChecked) {
  // The wizard fits spaced samples (no time base) and passes the stream they came from.
  const Session s = handMotion(21);
  std::vector<Eigen::Vector3d> spaced;
  for (std::size_t i = 0; i < s.mag.size(); i += 10) spaced.push_back(s.mag[i]);
  FitOptions o;
  o.expectedDipDeg = kDipDeg;
  const FitResult alone = fitCalibration(spaced, o);
  for (const auto& c : alone.candidates) EXPECT_FALSE(c.gyroHeadingRmsDeg);
  o.motionStream = FitOptions::MotionStream{s.mag, s.gyro, s.acc, s.time};
  const FitResult checked = fitCalibration(spaced, o);
  ASSERT_EQ(checked.candidates.size(), alone.candidates.size());
  for (const auto& c : checked.candidates) EXPECT_TRUE(c.gyroHeadingRmsDeg) << c.note;
  // The stream sees the raw readings' hard iron as a heading error far beyond the fit's.
  EXPECT_GT(*checked.candidates.front().gyroHeadingRmsDeg,
            2 * *checked.candidates.back().gyroHeadingRmsDeg);
  EXPECT_LT(sim::headingErrorRmsDeg(checked.calibration, s.model, kFieldUt, kDipDeg), 0.3);
  // A stream whose columns do not match is not used (no check, no crash).
  o.motionStream->time.pop_back();
  for (const auto& c : fitCalibration(spaced, o).candidates) EXPECT_FALSE(c.gyroHeadingRmsDeg);
}

TEST(GyroHeadingChoice, HeldOutSeedsAreNoWorseWithTheGyroscope) {
  // Seeds 101-120, not used above: the whole pipeline with the gyroscope (its centre prior and
  // its word on the choice) against the same samples with the accelerometer only.
  double sumWith = 0, sumWithout = 0, worst = -1e9;
  int overruled = 0;
  for (unsigned seed = 101; seed <= 120; ++seed) {
    const Session s = handMotion(seed, 90.0);
    FitOptions o = withImu(s);
    const FitResult with = fitCalibration(s.mag, o);
    o.gyroscope.clear();
    const FitResult without = fitCalibration(s.mag, o);
    const double a = sim::headingErrorRmsDeg(with.calibration, s.model, kFieldUt, kDipDeg);
    const double b = sim::headingErrorRmsDeg(without.calibration, s.model, kFieldUt, kDipDeg);
    for (const auto& c : with.candidates)
      overruled += c.chosen && c.note.find("gyroscope") != std::string::npos &&
                   c.note.find("the gyroscope's choice") != std::string::npos;
    std::printf("seed %u: with gyroscope %s %.3f deg, without %s %.3f deg\n", seed,
                toString(with.model).c_str(), a, toString(without.model).c_str(), b);
    EXPECT_NE(with.model, FitModel::Keep) << "raw readings kept, seed " << seed;
    sumWith += a;
    sumWithout += b;
    worst = std::max(worst, a - b);
  }
  std::printf(
      "mean heading error %.3f deg with the gyroscope, %.3f without; worst difference "
      "%+.3f deg; the gyroscope overruled the residual rule on %d of 20\n",
      sumWith / 20, sumWithout / 20, worst, overruled);
  EXPECT_LE(sumWith, 1.1 * sumWithout);
  EXPECT_LT(worst, 0.2);
}

// Survey behind the choice of the gyroscope error model (docs/calibration-method.md): a current
// calibration with a random shape error (0-1.4 deg of heading), the gyroscope turned 1 deg from
// the magnetometer; how close auto's heading error comes to the better of keep and refit.
TEST(GyroHeadingChoice, DISABLED_KeepOrRefitFamily) {
  double sumAuto = 0, sumOracle = 0, sumRefit = 0;
  int wrongKeep = 0, wrongRefit = 0;
  for (unsigned seed = 201; seed <= 240; ++seed) {
    const Session s = handMotion(seed, 120.0, 50.0, 0.01, 1.0);
    FitOptions o = withImu(s);
    const double size = 0.03 * double((seed * 7919u) % 100) / 100.0;
    o.current = withShapeError(s.truth, size);
    const FitResult r = fitCalibration(s.mag, o);
    FitOptions forced = o;
    forced.model = FitModel::Full;
    const FitResult full = fitCalibration(s.mag, forced);
    const double keep = sim::headingErrorRmsDeg(*o.current, s.model, kFieldUt, kDipDeg);
    const double refit = sim::headingErrorRmsDeg(full.calibration, s.model, kFieldUt, kDipDeg);
    const double chosen = sim::headingErrorRmsDeg(r.calibration, s.model, kFieldUt, kDipDeg);
    const bool kept = r.model == FitModel::Keep;
    wrongKeep += kept && refit < keep - 0.1;
    wrongRefit += !kept && keep < chosen - 0.1;
    sumAuto += chosen;
    sumOracle += std::min(keep, refit);
    sumRefit += refit;
    std::printf("seed %u: current %.3f deg, full %.3f, auto %s %.3f\n", seed, keep, refit,
                toString(r.model).c_str(), chosen);
  }
  std::printf(
      "mean: auto %.3f, oracle %.3f, always refit %.3f deg; kept though 0.1 deg worse %d, "
      "refitted though 0.1 deg worse %d (of 40)\n",
      sumAuto / 40, sumOracle / 40, sumRefit / 40, wrongKeep, wrongRefit);
}

}  // namespace
}  // namespace magcal
