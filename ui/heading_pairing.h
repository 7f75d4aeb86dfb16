#pragma once
// Pairs each AHRS heading with the reference heading at the same host time, interpolated between
// the two reference samples around it (wrap-aware). Decided by time stamps only, not by the order
// in which the two streams' batches reach the GUI, so live and replayed data pair the same way.
// Plain C++ (no Qt) so it is tested directly.
#include <deque>
#include <utility>
#include <vector>

namespace magcal::ui {

class HeadingPairing {
 public:
  struct Pair {
    double time;      ///< host time of the AHRS sample, s
    double refDeg;    ///< reference heading interpolated at that time
    double errorDeg;  ///< AHRS - reference, wrapped to -180..180
  };
  /// `maxGap`: reference samples further apart than this are not interpolated across.
  explicit HeadingPairing(double maxGap = 0.1) : maxGap_(maxGap) {}
  void addReference(double time, double headingDeg);
  void addAhrs(double time, double headingDeg);
  /// The pairs that can be decided now (an AHRS sample waits for a reference sample after it;
  /// one the reference never reaches within a second is dropped).
  std::vector<Pair> take();
  void clear();

 private:
  std::deque<std::pair<double, double>> ref_, pending_;
  double maxGap_;
  double latestAhrs_ = -1e300;
};

}  // namespace magcal::ui
