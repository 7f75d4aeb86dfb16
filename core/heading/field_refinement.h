#pragma once
// A correction of the calibrated field fitted to a reference heading: the paper's error model
// (a body-fixed linear map and offset: soft iron, scale, misalignment, hard iron) plus a constant
// heading offset (the reference's mounting), chosen so that the tilt-compensated heading of the
// refined field matches the reference.
//
// Why it exists beside the deviation table: the table is a function of heading alone, fitted at
// the tilts one recording happened to have. A body-fixed field error causes a heading error that
// also depends on tilt (the vertical field leaks into the body's horizontal axes), so a table
// learned on one drive carries over to another drive with a different mounting tilt only as far
// as the tilts agree. Correcting the field in the body frame moves that dependence into the
// physics: the same map holds at every tilt.
#include <Eigen/Core>
#include <vector>

#include "core/heading/frames.h"

namespace magcal::heading {

struct FieldRefinementOptions {
  /// Prior standard deviation of each element of the linear map (dimensionless). A calibration
  /// that went through an ellipsoid fit leaves soft-iron and misalignment errors of a few per
  /// cent (calibration-facts.md: MotionCal and the paper's fits); 0.1 only keeps the directions
  /// the data cannot see (a common scale, which never changes heading, and the body-z row on a
  /// level drive) at zero without pulling on the ones it can.
  double linearPriorSigma = 0.1;
  /// Prior standard deviation of the offset, as a fraction of the median field magnitude.
  double offsetPriorFraction = 0.1;
  /// Seconds over which the heading errors of neighbouring samples are alike (the tilt filter's
  /// error and the reference's lag drift over about a second; the metric's own blocks are 1 s):
  /// the prior is weighed against one independent sample per this span, not per sample.
  double correlationS = 1.0;
  int iterations = 6;  ///< Gauss-Newton steps; 2-3 reach the solution for errors of a few deg
};

class FieldRefinement {
 public:
  FieldRefinement() = default;

  /// Fits on samples of the calibrated field (body FRD), the tilt and the heading correction
  /// wanted (reference minus the magnetic heading of `field`, deg). `sampleRateHz` sets how many
  /// samples make one independent one (options.correlationS). Throws std::invalid_argument on
  /// empty or mismatched input.
  static FieldRefinement fit(const std::vector<Eigen::Vector3d>& field,
                             const std::vector<Tilt>& tilt, const std::vector<double>& wantedDeg,
                             double sampleRateHz, const FieldRefinementOptions& options = {});

  [[nodiscard]] bool empty() const { return empty_; }
  /// The field after the refinement: (I + linear) field + offset.
  [[nodiscard]] Eigen::Vector3d refined(const Eigen::Vector3d& field) const;
  /// Heading correction (deg) this refinement makes at a sample: heading of the refined field
  /// minus heading of the field, plus the heading offset. 0 for an empty refinement.
  [[nodiscard]] double correctionDeg(const Eigen::Vector3d& field, const Tilt& tilt) const;

  [[nodiscard]] const Eigen::Matrix3d& linear() const { return linear_; }
  [[nodiscard]] const Eigen::Vector3d& offset() const { return offset_; }
  [[nodiscard]] double headingOffsetDeg() const { return headingOffsetDeg_; }

  /// 13 numbers: linear (row-major), offset (uT), heading offset (deg).
  [[nodiscard]] std::vector<double> parameters() const;
  /// Throws std::invalid_argument when there are not 13 or one is not finite.
  [[nodiscard]] static FieldRefinement fromParameters(const std::vector<double>& p);

 private:
  bool empty_ = true;
  Eigen::Matrix3d linear_ = Eigen::Matrix3d::Zero();
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
  double headingOffsetDeg_ = 0;
};

}  // namespace magcal::heading
