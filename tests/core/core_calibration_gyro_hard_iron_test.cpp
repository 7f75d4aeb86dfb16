// Hard iron from the gyroscope (gyro_hard_iron.h) on synthetic rotations with known truth:
// centre, lag, honest sigma, refusal of single-axis rotation, bad input; and its use in the fit.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "core/calibration/fit.h"
#include "core/calibration/gyro_hard_iron.h"
#include "core/common/input_error.h"

namespace magcal {
namespace {

struct Recording {
  std::vector<Eigen::Vector3d> mag, gyro;
  std::vector<double> time;
};

// Smooth tumbling (sums of sines per axis, up to about 2 rad/s), attitude integrated at 2 kHz;
// the magnetometer sees the body-frame field `lag` seconds late (positive: late) through a
// soft iron of relative size `softIron`, plus hard iron and white noise.
Recording tumble(const Eigen::Vector3d& hardIron, double lag, unsigned seed, bool oneAxis = false,
                 double rate = 50.0, double seconds = 40.0, double softIron = 0.0) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const double dip = 60.0 * M_PI / 180.0;
  const Eigen::Vector3d field(0.0, 50.0 * std::cos(dip), -50.0 * std::sin(dip));  // ENU
  Eigen::Matrix3d softInverse;
  softInverse << 1 + softIron, 0.5 * softIron, 0, 0.5 * softIron, 1 - softIron, 0.3 * softIron, 0,
      0.3 * softIron, 1.0;
  const auto omega = [&](double t) {
    if (oneAxis) return Eigen::Vector3d(0, 0, 1.5 * std::sin(0.7 * t) + 0.5);
    return Eigen::Vector3d(1.2 * std::sin(0.9 * t) + 0.6 * std::sin(2.3 * t + 1),
                           1.0 * std::sin(1.3 * t + 2) + 0.5 * std::sin(3.1 * t),
                           1.4 * std::sin(0.5 * t + 4) + 0.4 * std::sin(2.9 * t + 3));
  };
  const double h = 1.0 / 2000.0;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // body to world
  std::vector<Eigen::Quaterniond> attitude;
  const int steps = static_cast<int>(seconds / h);
  for (int k = 0; k <= steps; ++k) {
    attitude.push_back(q);
    const Eigen::Vector3d w = omega((k + 0.5) * h);
    q = (q * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * h, w.normalized()))).normalized();
  }
  Recording r;
  for (double t = 1.0; t < seconds - 1.0; t += 1.0 / rate) {
    const auto k = static_cast<std::size_t>(std::lround((t - lag) / h));
    const Eigen::Vector3d body = attitude[k].conjugate() * field;
    r.mag.push_back(softInverse * body + hardIron +
                    0.5 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    r.gyro.push_back(omega(t) + 0.005 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    r.time.push_back(t);
  }
  return r;
}

TEST(GyroHardIron, RecoversCentreAndLagOverSeeds) {
  const Eigen::Vector3d b(12.0, -30.0, 45.0);
  int beyond = 0;
  double worst = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Recording r = tumble(b, 0.012, seed, false, 50.0, 40.0, 0.0);
    std::string why;
    const auto g = estimateGyroHardIron(r.mag, r.gyro, r.time, {}, &why);
    ASSERT_TRUE(g) << why;
    const Eigen::Vector3d error = g->hardIron - b;
    const Eigen::Vector3d sigma = g->covariance.diagonal().cwiseSqrt();
    worst = std::max(worst, error.norm());
    for (int a = 0; a < 3; ++a) beyond += std::abs(error(a)) > 3 * sigma(a);
    EXPECT_NEAR(g->lagSeconds, -0.012, 0.001) << "seed " << seed;  // gyroscope read earlier
    std::printf("seed %u: error (%.3f, %.3f, %.3f) sigma (%.3f, %.3f, %.3f) lag %.1f ms\n", seed,
                error.x(), error.y(), error.z(), sigma.x(), sigma.y(), sigma.z(),
                1000 * g->lagSeconds);
  }
  EXPECT_LT(worst, 0.6);  // 0.5 uT noise, 1 % soft iron on 50 uT
  EXPECT_LE(beyond, 2);   // of 15 components
}

TEST(GyroHardIron, SoftIronBiasesItSoTheFitRefusesItThenAndSaysWhy) {
  // The equation holds for W (m - b): in the raw frame 5 % soft iron biases b by about 1.4 uT,
  // so on such an ellipsoid the fit does not use the gyroscope, and says so.
  const Eigen::Vector3d b(12.0, -30.0, 45.0);
  const Recording r = tumble(b, 0.012, 3, false, 50.0, 40.0, 0.05);
  const auto raw = estimateGyroHardIron(r.mag, r.gyro, r.time);
  ASSERT_TRUE(raw);
  FitOptions o;
  o.gyroscope = r.gyro;
  o.time = r.time;
  const FitResult with = fitCalibration(r.mag, o);
  const FitResult without = fitCalibration(r.mag);
  std::printf("5 %% soft iron: raw-frame gyro error %.3f, fit with gyro %.3f, without %.3f uT\n",
              (raw->hardIron - b).norm(), (with.calibration.hardIron - b).norm(),
              (without.calibration.hardIron - b).norm());
  EXPECT_GT((raw->hardIron - b).norm(), 0.5);
  EXPECT_NEAR((with.calibration.hardIron - without.calibration.hardIron).norm(), 0.0, 1e-9);
  bool said = false;
  for (const auto& w : with.verdict.warnings) said = said || w.find("axis ratio") != w.npos;
  EXPECT_TRUE(said) << with.report();
}

TEST(GyroHardIron, RefusesRotationAboutOneAxis) {
  const Recording r = tumble(Eigen::Vector3d(5, 5, 5), 0.0, 1, true);
  std::string why;
  EXPECT_FALSE(estimateGyroHardIron(r.mag, r.gyro, r.time, {}, &why));
  EXPECT_NE(why.find("two axes"), std::string::npos) << why;
}

TEST(GyroHardIron, BadInputNamesWhatAndWhere) {
  Recording r = tumble(Eigen::Vector3d(5, 5, 5), 0.0, 1, false, 50.0, 6.0);
  Recording shortGyro = r;
  shortGyro.gyro.pop_back();
  EXPECT_THROW(estimateGyroHardIron(shortGyro.mag, shortGyro.gyro, shortGyro.time), InputError);
  r.time[17] = r.time[16];
  try {
    (void)estimateGyroHardIron(r.mag, r.gyro, r.time);
    FAIL() << "repeated time stamp accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "time");
    EXPECT_EQ(e.line(), 18);
  }
}

TEST(GyroHardIron, FitUsesItAsCentrePriorAndSaysSo) {
  const Eigen::Vector3d b(12.0, -30.0, 45.0);
  const Recording r = tumble(b, 0.012, 7, false, 50.0, 40.0, 0.01);
  FitOptions o;
  o.gyroscope = r.gyro;
  o.time = r.time;
  const FitResult with = fitCalibration(r.mag, o);
  const FitResult without = fitCalibration(r.mag);
  bool noted = false;
  for (const auto& w : with.verdict.warnings) noted = noted || w.find("gyroscope") != w.npos;
  EXPECT_TRUE(noted) << with.report();
  // Full coverage: both are sound; the prior must not pull a good fit away from the truth.
  EXPECT_LT((with.calibration.hardIron - b).norm(), 0.3);
  EXPECT_LT((with.calibration.hardIron - b).norm(),
            (without.calibration.hardIron - b).norm() + 0.05);
  EXPECT_LE(with.uncertainty.hardIron.maxCoeff(), without.uncertainty.hardIron.maxCoeff() + 1e-9);
}

}  // namespace
}  // namespace magcal
