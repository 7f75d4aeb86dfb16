#include "core/heading/complementary_tilt.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/heading/attitude_steps.h"

namespace magcal::heading {
namespace {

/// Gaps longer than this are not integrated (the state is kept as it was).
constexpr double kMaxStepS = 1.0;
/// s of accelerometer averaged for the initial gravity direction of a pass.
constexpr double kInitialWindowS = 1.0;

struct PassState {
  Eigen::Vector3d down = Eigen::Vector3d::UnitZ();  ///< gravity direction in the body frame
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();   ///< gyro bias estimate, rad/s
};

struct Pass {
  std::vector<Eigen::Vector3d> down;
  std::vector<Eigen::Vector3d> bias;
  PassState end;
};

PassState initialState(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& acc) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < t.size() && t[i] - t.front() <= kInitialWindowS; ++i) sum += acc[i];
  PassState s;
  if (sum.norm() > 0) s.down = -sum.normalized();
  return s;
}

// One pass forward in time; gyr[i] is the rate over (t[i-1], t[i]].
struct Gains {
  double kp = 0, ki = 0;
};

Gains piGains(double timeConstantS) {
  const double kp = 1.0 / timeConstantS;
  return {kp, 0.25 * kp * kp};  // critically damped PI loop
}

// Accelerometer weight from the net heading change over a window: a turn lowers it, an
// oscillating hand (whose yaw swings back) does not modulate it at its own rhythm. `centred`:
// window centred on the sample (offline); otherwise the window ending at it (real time).
std::vector<double> turnWeights(const std::vector<double>& t,
                                const std::vector<Eigen::Vector3d>& gyr,
                                const std::vector<Eigen::Vector3d>& acc,
                                const ComplementaryTiltOptions& o, bool centred) {
  const std::size_t n = t.size();
  // Heading angle about the (roughly known) vertical: gyro along the mean accelerometer
  // direction of the surrounding second is enough to tell a turn from a swing.
  std::vector<double> psi(n, 0.0);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (hi < n && t[hi] <= t[i] + 0.5 * kInitialWindowS) sum += acc[hi++];
    while (t[lo] < t[i] - 0.5 * kInitialWindowS) sum -= acc[lo++];
    const Eigen::Vector3d down =
        sum.norm() > 0 ? Eigen::Vector3d(-sum.normalized()) : Eigen::Vector3d::UnitZ();
    const double dt = i == 0 ? 0.0 : t[i] - t[i - 1];
    psi[i] = (i == 0 ? 0.0 : psi[i - 1]) + (dt > 0 && dt < kMaxStepS ? gyr[i].dot(down) * dt : 0.0);
  }
  std::vector<double> w(n, 1.0);
  const double half = centred ? 0.5 * o.turnWindowS : o.turnWindowS;
  std::size_t a = 0, b = 0;
  for (std::size_t i = 0; i < n; ++i) {
    while (a < i && t[a] < t[i] - half) ++a;
    if (b < i) b = i;
    while (centred && b + 1 < n && t[b + 1] <= t[i] + half) ++b;
    const double span = t[b] - t[a];
    const double r = span > 0 ? std::abs(psi[b] - psi[a]) / span / o.turnRateRadS : 0.0;
    w[i] = 1.0 / (1.0 + r * r);
  }
  return w;
}

Pass runPass(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
             const std::vector<Eigen::Vector3d>& acc, const std::vector<double>& turnWeight,
             PassState s, const ComplementaryTiltOptions& o, Gains g) {
  const double kp = g.kp, ki = g.ki;
  Pass p;
  p.down.resize(t.size());
  p.bias.resize(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double dt = i == 0 ? 0.0 : t[i] - t[i - 1];
    if (dt > 0 && dt < kMaxStepS) {
      const Eigen::Vector3d omega = gyr[i] - s.bias;
      double w = turnWeight[i];
      const double norm = acc[i].norm();
      if (!(norm > 0) || std::abs(norm - o.gravity) > o.accRejectionMps2) w = 0;
      // Scaled by g, not normalised: the mean of a * (1/|a|) over a step is tilted by
      // surge x bounce / (2 g^2) (0.85 deg for 1.5 and 2.5 m/s^2 in phase), the mean of a is not.
      const Eigen::Vector3d measuredDown = -acc[i] / o.gravity;
      const Eigen::Vector3d e = w * measuredDown.cross(s.down);  // turns the estimate toward it
      const Eigen::Vector3d corrected = omega + kp * e;
      s.bias -= ki * e * dt;
      const double angle = corrected.norm() * dt;
      if (angle > 0) s.down = Eigen::AngleAxisd(-angle, corrected.normalized()) * s.down;
      s.down.normalize();
    }
    p.down[i] = s.down;
    p.bias[i] = s.bias;
  }
  p.end = s;
  return p;
}

// The same pass run backward in time: time reversed, the interval (t[i], t[i+1]] turned by
// -gyr[i+1], so the bias seen is -bias.
Pass runBackward(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                 const std::vector<Eigen::Vector3d>& acc, const std::vector<double>& turnWeight,
                 PassState s, const ComplementaryTiltOptions& o, Gains g) {
  const std::size_t n = t.size();
  std::vector<double> tr(n), wr(turnWeight.rbegin(), turnWeight.rend());
  std::vector<Eigen::Vector3d> gr(n), ar(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = n - 1 - k;
    tr[k] = -t[i];
    ar[k] = acc[i];
    gr[k] = i + 1 < n ? Eigen::Vector3d(-gyr[i + 1]) : Eigen::Vector3d::Zero();
  }
  s.bias = -s.bias;
  Pass r = runPass(tr, gr, ar, wr, s, o, g);
  std::reverse(r.down.begin(), r.down.end());
  std::reverse(r.bias.begin(), r.bias.end());
  for (auto& b : r.bias) b = -b;
  r.end.bias = -r.end.bias;
  return r;
}

}  // namespace

TiltTrack complementaryTilt(const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                            const std::vector<Eigen::Vector3d>& acc,
                            const ComplementaryTiltOptions& o) {
  const std::size_t n = t.size();
  if (gyr.size() != n || acc.size() != n)
    throw std::invalid_argument("complementary tilt: t, gyr and acc differ in length");
  const std::vector<Eigen::Vector3d> step = o.twoSampleIntegration ? stepRates(gyr) : gyr;
  TiltTrack out;
  if (n == 0) return out;
  const double duration = t.back() - t.front();
  std::vector<Eigen::Vector3d> down(n), bias(n);
  const std::vector<double> w = turnWeights(t, step, acc, o, o.smooth);
  if (o.smooth) {
    // Backward from the end to converge the state at the start; forward from there; backward
    // again from the forward pass's end; average the last two.
    std::vector<double> tr(t.rbegin(), t.rend());
    std::vector<Eigen::Vector3d> ar(acc.rbegin(), acc.rend());
    for (double& v : tr) v = -v;
    const Gains g = piGains(o.timeConstantS);
    const Pass settle = runBackward(t, step, acc, w, initialState(tr, ar), o, g);
    PassState start;
    start.down = settle.down.front();
    start.bias = settle.bias.front();
    const Pass forward = runPass(t, step, acc, w, start, o, g);
    const Pass backward = runBackward(t, step, acc, w, forward.end, o, g);
    for (std::size_t i = 0; i < n; ++i) {
      down[i] = (forward.down[i] + backward.down[i]).normalized();
      bias[i] = 0.5 * (forward.bias[i] + backward.bias[i]);
    }
    if (o.refineTimeConstantS > 0) {
      // Second stage: the recording's mean bias held fixed, a longer time constant.
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for (const auto& b : bias) mean += b;
      mean /= double(n);
      const Gains fixed{1.0 / o.refineTimeConstantS, 0.0};
      PassState a, b;
      a.down = down.front(), a.bias = mean;
      b.down = down.back(), b.bias = mean;
      const Pass f2 = runPass(t, step, acc, w, a, o, fixed);
      const Pass b2 = runBackward(t, step, acc, w, b, o, fixed);
      for (std::size_t i = 0; i < n; ++i) {
        down[i] = (f2.down[i] + b2.down[i]).normalized();
        bias[i] = mean;
      }
    }
  } else {
    const Pass forward =
        runPass(t, step, acc, w, initialState(t, acc), o, piGains(o.timeConstantS));
    down = forward.down;
    bias = forward.bias;
  }
  out.tilt.resize(n);
  out.verticalRateRadS.resize(n);
  out.converged.resize(n);
  out.gyroBias = bias;
  for (std::size_t i = 0; i < n; ++i) {
    out.tilt[i] = tiltFromAccelerometer(-down[i]);
    out.verticalRateRadS[i] = (gyr[i] - bias[i]).dot(down[i]);
    out.converged[i] = o.smooth ? duration >= o.settleS : t[i] - t.front() >= o.settleS;
  }
  return out;
}

TiltFilterFn complementaryTiltFilter(const ComplementaryTiltOptions& options) {
  return [options](const std::vector<double>& t, const std::vector<Eigen::Vector3d>& gyr,
                   const std::vector<Eigen::Vector3d>& acc) {
    return complementaryTilt(t, gyr, acc, options);
  };
}

}  // namespace magcal::heading
