#pragma once
// Second-order Butterworth low-pass for vectors, as the robust attitude filter uses it (Laidig and
// Seel 2023, "VQF", section on inclination correction): the cut-off is given as a time constant
// tau, fc = sqrt(2) / (2 pi tau), so that the non-oscillating part of the step response decays
// with tau. Until tau seconds of samples have arrived the output is their running mean, and the
// filter then starts in the steady state of that mean: the result never depends on one first
// sample, and a filter started on a tilted unit does not swing through a long transient.
#include <Eigen/Core>

namespace magcal::heading {

/// Coefficients of y = (b0 x + b1 x' + b2 x'') - a1 y' - a2 y'' (a0 = 1).
struct Biquad {
  double b0 = 0, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

/// Bilinear-transform Butterworth coefficients for time constant tauS at sample period periodS.
[[nodiscard]] Biquad butterworthFromTau(double tauS, double periodS);

template <int N>
class ButterworthLowPass {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  ButterworthLowPass() = default;
  ButterworthLowPass(double tauS, double periodS)
      : c_(butterworthFromTau(tauS, periodS)), tauS_(tauS), periodS_(periodS) {}

  /// Filters one sample and returns the output.
  const Vector& step(const Vector& x) {
    if (!running_) return initialStep(x);
    // Transposed direct form II: two state vectors.
    const Vector y = c_.b0 * x + s1_;
    s1_ = c_.b1 * x - c_.a1 * y + s2_;
    s2_ = c_.b2 * x - c_.a2 * y;
    y_ = y;
    return y_;
  }
  /// Starts in the steady state of a constant input x0 (used by the backward pass of a
  /// zero-phase filter, which begins at the forward pass's last output).
  void startAt(const Vector& x0) {
    s1_ = x0 * (1.0 - c_.b0);
    s2_ = x0 * (c_.b2 - c_.a2);
    y_ = x0;
    running_ = true;
  }
  void reset() { *this = ButterworthLowPass(tauS_, periodS_); }
  [[nodiscard]] const Vector& output() const { return y_; }
  [[nodiscard]] bool started() const { return count_ > 0 || running_; }

 private:
  const Vector& initialStep(const Vector& x) {
    sum_ += x;
    ++count_;
    y_ = sum_ / double(count_);
    if (double(count_) * periodS_ >= tauS_) startAt(y_);
    return y_;
  }

  Biquad c_;
  double tauS_ = 1, periodS_ = 1;
  bool running_ = false;
  long count_ = 0;
  Vector sum_ = Vector::Zero(), s1_ = Vector::Zero(), s2_ = Vector::Zero(), y_ = Vector::Zero();
};

/// Gain of a first-order low-pass step, 1 - exp(-T / tau) (0 for tau < 0, 1 for tau = 0).
[[nodiscard]] double firstOrderGain(double tauS, double periodS);

}  // namespace magcal::heading
