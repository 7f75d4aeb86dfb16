#include "ui/wizard/stored_calibration_check.h"

#include <cmath>
#include <sstream>

#include "core/calibration/fit_quality.h"

namespace magcal::ui {
namespace {

std::string fixed(double v, int digits = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace

const char* verdictName(StoredVerdict verdict) {
  switch (verdict) {
    case StoredVerdict::Keep:
      return "keep";
    case StoredVerdict::Recalibrate:
      return "recalibrate";
    case StoredVerdict::Undetermined:
      return "undetermined";
  }
  return "?";
}

StoredCalibrationCheck checkStoredCalibration(const std::optional<Calibration>& stored,
                                              const std::vector<Eigen::Vector3d>& raw,
                                              const FitResult& fresh, double dipDeg,
                                              const StoredCalibrationLimits& limits) {
  StoredCalibrationCheck c;
  c.stored = stored;
  c.fresh = fresh;
  // Without a trustworthy fresh fit there is nothing to compare the stored one against.
  if (!fresh.verdict.pass) {
    c.verdict = StoredVerdict::Undetermined;
    c.reasons.push_back("the new samples do not determine a calibration; collect again");
    for (const auto& r : fresh.verdict.reasons) c.reasons.push_back(r);
    return c;
  }
  if (!stored) {
    c.verdict = StoredVerdict::Recalibrate;
    c.reasons.push_back("the device holds no calibration");
    return c;
  }
  double ss = 0, sum = 0;
  for (const auto& m : raw) {
    const double b = stored->apply(m).norm();
    sum += b;
    ss += (b - stored->fieldStrength) * (b - stored->fieldStrength);
  }
  const double n = double(std::max<std::size_t>(raw.size(), 1));
  c.storedResidualRms = std::sqrt(ss / n);
  c.storedResidualPercent = 100.0 * c.storedResidualRms / stored->fieldStrength;
  c.storedMeanFieldUt = sum / n;
  c.headingDifferenceDeg = headingDifferenceDeg(*stored, fresh.calibration, dipDeg);
  c.hardIronChangeUt = (stored->hardIron - fresh.calibration.hardIron).norm();
  if (c.headingDifferenceDeg > limits.headingLimitDeg)
    c.reasons.push_back("heading with the stored calibration differs from a fresh fit by " +
                        fixed(c.headingDifferenceDeg) + " deg RMS (limit " +
                        fixed(limits.headingLimitDeg) + " deg)");
  if (c.storedResidualPercent > limits.residualLimitPercent)
    c.reasons.push_back("the stored calibration leaves a residual of " +
                        fixed(c.storedResidualPercent) +
                        " % of its radius on the new samples "
                        "(limit " +
                        fixed(limits.residualLimitPercent, 1) + " %)");
  c.verdict = c.reasons.empty() ? StoredVerdict::Keep : StoredVerdict::Recalibrate;
  if (c.verdict == StoredVerdict::Keep)
    c.reasons.push_back("heading differs from a fresh fit by " + fixed(c.headingDifferenceDeg) +
                        " deg RMS (limit " + fixed(limits.headingLimitDeg) + " deg); residual " +
                        fixed(c.storedResidualPercent) + " % (limit " +
                        fixed(limits.residualLimitPercent, 1) + " %)");
  return c;
}

}  // namespace magcal::ui
