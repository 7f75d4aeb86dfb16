#pragma once
// BROAD trials as the heading tests read them (tests/data/broad), and BROAD's heading metric.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/heading/angles.h"
#include "core/heading/frames.h"
#include "core/heading/robust_attitude_filter.h"
#include "core/io/table.h"

namespace magcal::test {

/// The trials the heading tests read: every undisturbed and vibration/tapping trial, and 28 (a
/// stationary magnet: the field is disturbed, the motion is not).
inline const char* const kBroadHeadingTrials[] = {
    "01_undisturbed_slow_rotation_A_28p57Hz.csv",
    "02_undisturbed_slow_rotation_B_28p57Hz.csv",
    "03_undisturbed_slow_rotation_C_28p57Hz.csv",
    "04_undisturbed_slow_rotation_with_breaks_A_28p57Hz.csv",
    "06_undisturbed_fast_rotation_A_28p57Hz.csv",
    "10_undisturbed_slow_translation_A_28p57Hz.csv",
    "15_undisturbed_fast_translation_A_28p57Hz.csv",
    "24_disturbed_tapping_A_28p57Hz.csv",
    "26_disturbed_phone_vibration_A_28p57Hz.csv",
    "28_disturbed_stationary_magnet_A_28p57Hz.csv"};

struct BroadTrial {
  std::vector<heading::ImuSample> samples;  // FRD (BROAD's z-up sensor frame with y, z negated)
  std::vector<Eigen::Quaterniond> ref;      // sensor (z up) to ENU, NaN where tracking was lost
  std::vector<bool> evaluate;               // the movement phase
};

inline BroadTrial readBroadTrial(const std::string& name) {
  const std::string path = std::string(MAGCAL_TEST_DATA_DIR) + "/broad/" + name;
  const io::Table table = io::parseTable(io::readTextFile(path), path, true);
  const int t = table.column("t_s"), mx = table.column("mag_x"), ax = table.column("acc_x"),
            gx = table.column("gyr_x"), qw = table.column("opt_qw"), mv = table.column("movement");
  auto num = [](const std::string& s) { return s == "nan" ? NAN : std::stod(s); };
  const Eigen::Vector3d flip(1, -1, -1);
  BroadTrial b;
  for (const auto& row : table.rows) {
    auto v3 = [&](int c) -> Eigen::Vector3d {
      return Eigen::Vector3d(num(row.cells[c]), num(row.cells[c + 1]), num(row.cells[c + 2]))
          .cwiseProduct(flip);
    };
    heading::ImuSample s;
    s.t = num(row.cells[t]);
    s.mag = v3(mx);
    s.acc = v3(ax);
    s.gyr = v3(gx);
    b.samples.push_back(s);
    b.ref.emplace_back(num(row.cells[qw]), num(row.cells[qw + 1]), num(row.cells[qw + 2]),
                       num(row.cells[qw + 3]));
    b.evaluate.push_back(num(row.cells[mv]) == 1.0);
  }
  return b;
}

/// Angle (deg) between the optical reference's down at sample i and the down of `tilt` (FRD).
inline double inclinationErrorDeg(const BroadTrial& b, std::size_t i, const heading::Tilt& tilt) {
  // Reference down in the sensor's z-up frame, then in FRD.
  const Eigen::Vector3d d = (b.ref[i].normalized().conjugate() * Eigen::Vector3d(0, 0, -1))
                                .cwiseProduct(Eigen::Vector3d(1, -1, -1));
  return std::acos(std::clamp(d.dot(heading::downInBody(tilt)), -1.0, 1.0)) * heading::kDegPerRad;
}

struct HeadingError {
  double rmseDeg = 0, maxDeg = 0;
  std::size_t samples = 0;
};

/// BROAD's metric: the rotation about the vertical of estimate * reference^-1 per sample of the
/// movement phase, one constant offset (optical vs magnetic frame) removed.
inline HeadingError broadHeadingError(const BroadTrial& b,
                                      const std::vector<Eigen::Quaterniond>& frdToNed) {
  using namespace heading;
  std::vector<double> e;
  for (std::size_t i = 0; i < b.ref.size(); ++i) {
    if (!b.evaluate[i] || !b.ref[i].coeffs().allFinite()) continue;
    const Eigen::Quaterniond est(worldToNed(WorldFrame::kEnu).transpose() *
                                 frdToNed[i].toRotationMatrix() * bodyToFrd(BodyFrame::kFlu));
    const Eigen::Quaterniond d = est * b.ref[i].normalized().conjugate();
    e.push_back(wrap180(2 * std::atan2(d.z(), d.w()) * kDegPerRad));
  }
  const double offset = wrap180(circularMeanDeg(e));
  HeadingError r;
  double sq = 0;
  for (double x : e) {
    const double y = wrap180(x - offset);
    sq += y * y;
    r.maxDeg = std::max(r.maxDeg, std::abs(y));
  }
  r.samples = e.size();
  r.rmseDeg = e.empty() ? NAN : std::sqrt(sq / double(e.size()));
  return r;
}

inline std::vector<Eigen::Quaterniond> attitudesOf(
    const std::vector<heading::AttitudeEstimate>& estimates) {
  std::vector<Eigen::Quaterniond> q;
  q.reserve(estimates.size());
  for (const auto& e : estimates) q.push_back(e.bodyToNed);
  return q;
}

}  // namespace magcal::test
