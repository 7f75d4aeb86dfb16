// FitResult::report(): the one readable summary the CLI, the GUI and the PDF print.
#include <sstream>

#include "core/calibration/fit.h"

namespace magcal {

std::string FitResult::report() const {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  const std::string& u = calibration.unit;
  s.precision(3);
  if (model == FitModel::Keep)
    s << "Model: keep the current calibration (" << sampleCount << " samples judged)\n";
  else
    s << "Model: " << toString(model) << " (" << sampleCount << " samples, " << iterations
      << " iterations, " << terminationReason << ")\n";
  for (const auto& c : candidates)
    s << "  candidate " << toString(c.model) << (c.gyroscopePrior ? "+gyro" : "") << ": held-out "
      << c.heldOutRms << " " << u << ", train " << c.trainRms << " " << u << ", heading change "
      << c.headingChangeDeg << " deg" << (c.chosen ? "  <- " : "  ") << c.note << "\n";
  s << "Robust fit: " << (rejection.robust ? "yes" : "no") << " (" << rejection.robustWhy
    << "); rejected " << rejection.count << " samples (" << 100.0 * rejection.fraction
    << " %, warn above " << 100.0 * rejection.warnAbove << " %, fail above "
    << 100.0 * rejection.failAbove << " %)\n";
  const auto& b = calibration.hardIron;
  const auto& sb = uncertainty.hardIron;
  s << "Hard iron: (" << b.x() << ", " << b.y() << ", " << b.z() << ") +- (" << sb.x() << ", "
    << sb.y() << ", " << sb.z() << ") " << u << "\n";
  s << "Soft iron W (symmetric, applied), 1-sigma in brackets:\n";
  for (int i = 0; i < 3; ++i) {
    s << "  ";
    for (int j = 0; j < 3; ++j)
      s << calibration.softIron(i, j) << " (" << uncertainty.softIron(i, j) << ")  ";
    s << "\n";
  }
  s << "Field strength R: " << calibration.fieldStrength << " +- " << uncertainty.fieldStrength
    << " " << u << "\n";
  s << "Upper-triangular form U (paper, reported only):\n";
  for (int i = 0; i < 3; ++i)
    s << "  " << physical.upperTriangular(i, 0) << "  " << physical.upperTriangular(i, 1) << "  "
      << physical.upperTriangular(i, 2) << "\n";
  s.precision(4);
  s << "Scale kx, ky, kz: " << physical.scale.x() << " +- " << physical.scaleSigma.x() << ", "
    << physical.scale.y() << " +- " << physical.scaleSigma.y() << ", " << physical.scale.z()
    << " +- " << physical.scaleSigma.z() << "\n";
  s.precision(3);
  s << "Non-orthogonality alpha, beta, gamma: " << physical.alphaDeg << " +- "
    << physical.alphaSigmaDeg << ", " << physical.betaDeg << " +- " << physical.betaSigmaDeg << ", "
    << physical.gammaDeg << " +- " << physical.gammaSigmaDeg << " deg\n";
  s << "Residual RMS: " << residualRms << " " << u << " (" << residualRmsPercent << " % of R)\n";
  s << "|B| spread: " << magnitudeSpreadBefore << " -> " << magnitudeSpreadAfter << " " << u
    << "\n";
  s.precision(1);
  s << "Coverage: " << 100.0 * coverage.fraction << " % of regions, gaps " << coverage.gapsPercent
    << " %, variance " << coverage.variancePercent << " %, wobble " << coverage.wobblePercent
    << " %, fit error " << coverage.fitErrorPercent << " %\n";
  s.precision(3);
  s << "Predicted heading error (1 sigma): " << predictedHeadingErrorDeg << " deg (noise "
    << heading.noiseDeg << ", coverage " << heading.coverageDeg << ", model " << heading.modelDeg
    << ")\n";
  if (const auto& a = accelerometerAlignment; a.used) {
    s.precision(2);
    s << "Accelerometer (joint dip fit): dip " << a.dipDeg << " +- " << a.dipSigmaDeg
      << " deg; magnetometer-to-accelerometer rotation (" << a.rotationDeg.x() << ", "
      << a.rotationDeg.y() << ", " << a.rotationDeg.z() << ") +- (" << a.rotationSigmaDeg.x()
      << ", " << a.rotationSigmaDeg.y() << ", " << a.rotationSigmaDeg.z()
      << ") deg, reported only (the applied W is symmetric); residual sigma vertical "
      << a.verticalSigma << ", horizontal " << a.horizontalSigma << " " << u << "\n";
    s.precision(3);
  }
  s << "Verdict: "
    << (verdict.summary.empty() ? std::string(verdict.pass ? "PASS" : "FAIL") : verdict.summary)
    << "\n";
  for (const auto& r : verdict.reasons) s << "  reason: " << r << "\n";
  for (const auto& w : verdict.warnings) s << "  warning: " << w << "\n";
  return s.str();
}

}  // namespace magcal
