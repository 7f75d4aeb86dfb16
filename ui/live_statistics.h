#pragma once
// Running heading-error statistics over a time window, and error binned by reference heading.
// Plain C++ (no Qt) so it is tested directly.
#include <array>
#include <deque>
#include <utility>

namespace magcal::ui {

struct ErrorStats {
  int count = 0;
  double mean = 0.0, rms = 0.0, maxAbs = 0.0;  ///< degrees
};

class LiveStatistics {
 public:
  static constexpr int kBins = 12;  ///< 30 deg heading bins, as the paper's Table 1
  explicit LiveStatistics(double windowSeconds = 30.0) : window_(windowSeconds) {}
  void setWindow(double seconds) { window_ = seconds; }
  [[nodiscard]] double window() const { return window_; }
  /// errorDeg = AHRS heading - reference heading (wrapped), at reference heading refDeg.
  void add(double time, double refDeg, double errorDeg);
  void clear();
  [[nodiscard]] ErrorStats windowStats() const;
  [[nodiscard]] ErrorStats binStats(int bin) const;
  [[nodiscard]] static int binOf(double headingDeg);

 private:
  struct Entry {
    double time, ref, error;
  };
  std::deque<Entry> entries_;
  struct Acc {
    int n = 0;
    double sum = 0, sumSq = 0, maxAbs = 0;
  };
  std::array<Acc, kBins> bins_{};
  double window_;
};

}  // namespace magcal::ui
