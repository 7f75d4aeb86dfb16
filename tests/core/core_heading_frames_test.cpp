// Heading convention: FRD body, NED world, heading clockwise from north; conversions from ENU/NWU
// reference quaternions and the tilt-compensated magnetic heading.
#include <gtest/gtest.h>

#include <cmath>

#include "core/heading/angles.h"
#include "core/heading/frames.h"

using namespace magcal::heading;

namespace {
const Eigen::Vector3d kFieldNed = 50.0 * Eigen::Vector3d(std::cos(1.05), 0, std::sin(1.05));
}

TEST(HeadingAngles, WrapAndCircularMeanTreat359And1AsNeighbours) {
  EXPECT_DOUBLE_EQ(wrap360(-1.0), 359.0);
  EXPECT_DOUBLE_EQ(wrap360(721.0), 1.0);
  EXPECT_DOUBLE_EQ(wrap180(359.0 - 1.0), -2.0);
  EXPECT_NEAR(circularMeanDeg({359.0, 1.0}), 0.0, 1e-9);
  const auto u = unwrapDeg({350, 355, 2, 10});
  EXPECT_NEAR(u[2], 362.0, 1e-9);
  EXPECT_NEAR(u[3], 370.0, 1e-9);
}

TEST(HeadingFrames, AccelerometerTiltAndMagneticHeadingRecoverTheAttitude) {
  for (double yaw : {0.0, 37.0, 145.0, 260.0, 359.0})
    for (double pitch : {-25.0, 0.0, 12.0})
      for (double roll : {-30.0, 0.0, 8.0}) {
        const auto q = fromEuler(yaw * kRadPerDeg, pitch * kRadPerDeg, roll * kRadPerDeg);
        const Eigen::Matrix3d rt = q.toRotationMatrix().transpose();
        const Eigen::Vector3d acc = rt * Eigen::Vector3d(0, 0, -9.81);  // specific force at rest
        const Tilt t = tiltFromAccelerometer(acc);
        EXPECT_NEAR(t.rollRad * kDegPerRad, roll, 1e-9);
        EXPECT_NEAR(t.pitchRad * kDegPerRad, pitch, 1e-9);
        EXPECT_NEAR(wrap180(magneticHeadingDeg(rt * kFieldNed, t) - yaw), 0.0, 1e-9);
        EXPECT_NEAR(wrap180(headingDeg(q) - yaw), 0.0, 1e-9);
        const Tilt fromQ = tiltOf(q);
        EXPECT_NEAR(fromQ.rollRad * kDegPerRad, roll, 1e-9);
      }
}

TEST(HeadingFrames, DownInBodyIsTheRotatedNedDown) {
  for (double pitch : {-80.0, -25.0, 0.0, 12.0})
    for (double roll : {-150.0, -30.0, 0.0, 8.0, 95.0}) {
      const Tilt t{roll * kRadPerDeg, pitch * kRadPerDeg};
      const auto q = fromEuler(1.0, t.pitchRad, t.rollRad);  // heading does not matter
      const Eigen::Vector3d expected = q.conjugate() * Eigen::Vector3d::UnitZ();
      EXPECT_LT((downInBody(t) - expected).norm(), 1e-12) << roll << " " << pitch;
      const Tilt back = tiltFromAccelerometer(-downInBody(t));
      EXPECT_NEAR(back.rollRad * kDegPerRad, roll, 1e-9);
      EXPECT_NEAR(back.pitchRad * kDegPerRad, pitch, 1e-9);
    }
}

TEST(HeadingFrames, LevelUnitReadsMinusGOnZ) {
  const Tilt t = tiltFromAccelerometer(Eigen::Vector3d(0, 0, -9.81));
  EXPECT_NEAR(t.rollRad, 0.0, 1e-12);
  EXPECT_NEAR(t.pitchRad, 0.0, 1e-12);
}

TEST(HeadingFrames, EnuAndNwuReferenceQuaternionsGiveTheSameHeading) {
  for (double yaw : {0.0, 30.0, 90.0, 200.0, 330.0}) {
    const auto frdNed = fromEuler(yaw * kRadPerDeg, 5 * kRadPerDeg, -7 * kRadPerDeg);
    // Body FRD -> ENU: R_enu = T^T R_ned (T swaps x/y and negates z, its own inverse).
    const Eigen::Quaterniond frdEnu(worldToNed(WorldFrame::kEnu).transpose() *
                                    frdNed.toRotationMatrix());
    EXPECT_NEAR(wrap180(headingFromEnuDeg(frdEnu) - yaw), 0.0, 1e-9);
    EXPECT_TRUE(toFrdNed(frdEnu, WorldFrame::kEnu).isApprox(frdNed, 1e-12) ||
                toFrdNed(frdEnu, WorldFrame::kEnu).coeffs().isApprox(-frdNed.coeffs(), 1e-12));
    // A z-up body (FLU, as BROAD's sensor) to ENU: same heading of the x axis.
    const Eigen::Quaterniond fluEnu(frdEnu.toRotationMatrix() * bodyToFrd(BodyFrame::kFlu));
    EXPECT_NEAR(wrap180(headingFromEnuDeg(fluEnu) - yaw), 0.0, 1e-9);
    EXPECT_NEAR(wrap180(headingDeg(toFrdNed(fluEnu, WorldFrame::kEnu, BodyFrame::kFlu)) - yaw), 0,
                1e-9);
    const Eigen::Quaterniond frdNwu(worldToNed(WorldFrame::kNwu).transpose() *
                                    frdNed.toRotationMatrix());
    EXPECT_NEAR(wrap180(headingDeg(toFrdNed(frdNwu, WorldFrame::kNwu)) - yaw), 0.0, 1e-9);
  }
  // East is 90 deg: the body x axis along ENU x.
  EXPECT_NEAR(headingFromEnuDeg(Eigen::Quaterniond::Identity()), 90.0, 1e-12);
  EXPECT_THROW((void)parseWorldFrame("xyz"), std::invalid_argument);
  EXPECT_EQ(parseWorldFrame("enu"), WorldFrame::kEnu);
}
