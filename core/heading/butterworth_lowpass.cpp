#include "core/heading/butterworth_lowpass.h"

#include <cmath>

#include "core/heading/angles.h"

namespace magcal::heading {

Biquad butterworthFromTau(double tauS, double periodS) {
  const double fc = std::sqrt(2.0) / (2.0 * kPi * tauS);
  const double c = std::tan(kPi * fc * periodS);  // pre-warped analogue cut-off
  const double d = c * c + std::sqrt(2.0) * c + 1.0;
  Biquad q;
  q.b0 = c * c / d;
  q.b1 = 2.0 * q.b0;
  q.b2 = q.b0;
  q.a1 = 2.0 * (c * c - 1.0) / d;
  q.a2 = (1.0 - std::sqrt(2.0) * c + c * c) / d;
  return q;
}

double firstOrderGain(double tauS, double periodS) {
  if (tauS < 0) return 0.0;
  if (tauS == 0) return 1.0;
  return 1.0 - std::exp(-periodS / tauS);
}

}  // namespace magcal::heading
