// heading::FieldRefinement: a body-fixed field error fitted to a reference heading at one mounting
// tilt must correct the heading at another, which a table in the heading alone cannot.
#include "core/heading/field_refinement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

#include "core/evaluation/fourier_correction.h"
#include "core/heading/angles.h"
#include "core/heading/frames.h"

namespace magcal::heading {
namespace {

struct Samples {
  std::vector<Eigen::Vector3d> field;  ///< what the sensor reports, after its calibration
  std::vector<Tilt> tilt;
  std::vector<double> wantedDeg;  ///< true heading minus the magnetic heading of `field`
  std::vector<double> magneticDeg;
};

// The error the calibration left: a residual soft iron on the horizontal axes, a small
// misalignment into z, and a residual hard iron (uT).
const Eigen::Matrix3d kResidualLinear =
    (Eigen::Matrix3d() << 0.04, 0.02, 0.01, 0.02, -0.03, -0.015, 0.0, 0.01, 0.0).finished();
const Eigen::Vector3d kResidualOffset(0.6, -0.4, 0.3);

// A drive: every heading, tilt within +-2 deg of a mounting tilt, 50 uT at 60 deg dip, the
// reference heading with `noiseDeg` of white noise.
Samples drive(double mountRollDeg, double mountPitchDeg, double noiseDeg, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const Eigen::Vector3d world(50.0 * std::cos(60.0 * kRadPerDeg), 0.0,
                              50.0 * std::sin(60.0 * kRadPerDeg));
  Samples s;
  for (int i = 0; i < 6000; ++i) {
    const double yaw = 2 * kPi * (0.5 + 0.5 * unit(rng));
    const Tilt tilt{(mountRollDeg + 2.0 * unit(rng)) * kRadPerDeg,
                    (mountPitchDeg + 2.0 * unit(rng)) * kRadPerDeg};
    const Eigen::Quaterniond q = fromEuler(yaw, tilt.pitchRad, tilt.rollRad);
    const Eigen::Vector3d trueBody = q.conjugate() * world;
    const Eigen::Vector3d reported = trueBody + kResidualLinear * trueBody + kResidualOffset;
    const double magnetic = magneticHeadingDeg(reported, tilt);
    s.field.push_back(reported);
    s.tilt.push_back(tilt);
    s.magneticDeg.push_back(magnetic);
    s.wantedDeg.push_back(wrap180(yaw * kDegPerRad + noiseDeg * gauss(rng) - magnetic));
  }
  return s;
}

double rmsAfter(const Samples& s, const std::function<double(std::size_t)>& correction) {
  double sq = 0;
  for (std::size_t i = 0; i < s.field.size(); ++i)
    sq += std::pow(wrap180(s.wantedDeg[i] - correction(i)), 2);
  return std::sqrt(sq / double(s.field.size()));
}

TEST(FieldRefinement, ABodyFixedErrorLearnedAtOneMountingTiltHoldsAtAnother) {
  const Samples train = drive(-3.0, 3.5, 0.0, 1);
  const Samples other = drive(4.0, -4.0, 0.0, 2);
  const FieldRefinement f = FieldRefinement::fit(train.field, train.tilt, train.wantedDeg, 50.0);
  const auto table =
      evaluation::FourierCorrection::deviationTable(train.magneticDeg, train.wantedDeg);

  const double uncorrected = rmsAfter(other, [](std::size_t) { return 0.0; });
  const double refined = rmsAfter(
      other, [&](std::size_t i) { return f.correctionDeg(other.field[i], other.tilt[i]); });
  const double tabled =
      rmsAfter(other, [&](std::size_t i) { return table.correctionDeg(other.magneticDeg[i]); });
  std::printf("heading RMS at the other mounting: none %.3f, table %.3f, refinement %.4f deg\n",
              uncorrected, tabled, refined);
  EXPECT_GT(uncorrected, 1.0);
  EXPECT_LT(refined, 0.02);  // noise-free: only the prior's pull and linearisation remain
  EXPECT_GT(tabled, 10 * refined);
  // The horizontal soft iron is recovered (up to the common scale, which heading cannot see).
  const Eigen::Matrix3d recovered =
      (Eigen::Matrix3d::Identity() + f.linear()) * (Eigen::Matrix3d::Identity() + kResidualLinear);
  const double scale = 0.5 * (recovered(0, 0) + recovered(1, 1));
  EXPECT_NEAR(recovered(0, 1) / scale, 0.0, 2e-3);
  EXPECT_NEAR(recovered(1, 0) / scale, 0.0, 2e-3);
  EXPECT_NEAR(recovered(0, 0) / recovered(1, 1), 1.0, 2e-3);
}

TEST(FieldRefinement, NoisyReferenceStillGivesTheCorrectionAtAnotherTilt) {
  const Samples train = drive(2.0, -1.0, 0.3, 3);
  const Samples other = drive(-4.0, 4.0, 0.0, 4);
  const FieldRefinement f = FieldRefinement::fit(train.field, train.tilt, train.wantedDeg, 50.0);
  const double refined = rmsAfter(
      other, [&](std::size_t i) { return f.correctionDeg(other.field[i], other.tilt[i]); });
  EXPECT_LT(refined, 0.05);
}

TEST(FieldRefinement, ParametersRoundTripAndBadOnesAreRefused) {
  const Samples train = drive(0.0, 0.0, 0.1, 5);
  const FieldRefinement f = FieldRefinement::fit(train.field, train.tilt, train.wantedDeg, 50.0);
  const FieldRefinement back = FieldRefinement::fromParameters(f.parameters());
  EXPECT_DOUBLE_EQ(back.correctionDeg(train.field[7], train.tilt[7]),
                   f.correctionDeg(train.field[7], train.tilt[7]));
  EXPECT_EQ(FieldRefinement().correctionDeg(train.field[7], train.tilt[7]), 0.0);
  EXPECT_TRUE(FieldRefinement().empty());
  EXPECT_THROW((void)FieldRefinement::fromParameters({1.0, 2.0}), std::invalid_argument);
  std::vector<double> bad(13, 0.0);
  bad[4] = std::nan("");
  EXPECT_THROW((void)FieldRefinement::fromParameters(bad), std::invalid_argument);
  EXPECT_THROW((void)FieldRefinement::fit({}, {}, {}, 50.0), std::invalid_argument);
  EXPECT_THROW((void)FieldRefinement::fit(train.field, train.tilt, train.wantedDeg, 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace magcal::heading
