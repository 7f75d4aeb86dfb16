#pragma once
// Live collection: keep only samples that are far enough from every sample already kept, so a user
// who lingers in one orientation does not outweigh the rest of the sphere in the fit (ArduPilot
// keeps 300 spaced samples, PX4 240). Works on raw readings: the hard iron is not known yet, so
// spacing is a chord length in raw units, scaled by the field radius (given, or estimated from
// the extent of what has been kept).
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

namespace magcal {

class SampleAcceptance {
 public:
  /// target: how many samples a full sphere should end with. expectedRadius: |B| in raw units
  /// (e.g. from the world magnetic model); without it the radius is estimated as samples arrive.
  explicit SampleAcceptance(std::size_t target = 300,
                            std::optional<double> expectedRadius = std::nullopt);

  /// Keeps the sample if it is finite and at least minimumSpacing() from every kept sample, and
  /// there is room (capacity is 2 x target, so early thinning mistakes cannot block collection).
  bool offer(const Eigen::Vector3d& raw);

  [[nodiscard]] const std::vector<Eigen::Vector3d>& accepted() const { return kept_; }
  [[nodiscard]] std::size_t target() const { return target_; }
  [[nodiscard]] bool complete() const { return kept_.size() >= target_; }
  /// Chord distance two kept samples must at least be apart, raw units (with an estimated radius,
  /// kept samples are at least minimumSpacing() / 1.25 apart: thinning reruns at 25 % growth).
  [[nodiscard]] double minimumSpacing() const;
  /// Radius in use: the expected one, or half the largest extent of the kept samples.
  [[nodiscard]] double radius() const;
  void reset();

 private:
  void thin();  // re-applies the spacing after the radius estimate has grown
  std::size_t target_;
  std::optional<double> expectedRadius_;
  std::vector<Eigen::Vector3d> kept_;
  Eigen::Vector3d lo_, hi_;
  double radiusAtLastThin_ = 0;
};

}  // namespace magcal
