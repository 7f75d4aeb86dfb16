#include "core/export/ardupilot_params.h"

#include <Eigen/LU>
#include <cmath>
#include <sstream>

namespace magcal::exporting {
namespace {

constexpr double kMilligaussPerMicrotesla = 10.0;
// AP_Compass_config.h COMPASS_MAX_SCALE_FACTOR 1.5 and MIN 1/1.5: Compass::have_scale_factor
// ignores COMPASS_SCALE outside this range (correct_field then applies no scale at all).
constexpr double kMaxScale = 1.5, kMinScale = 1.0 / kMaxScale;
// AP_Compass.cpp AP_COMPASS_OFFSETS_MAX_DEFAULT (COMPASS_OFFS_MAX): AP_Arming fails with
// "Compass offsets too high" when |OFS| exceeds it.
constexpr double kOffsetsMaxMilligauss = 1800.0;
// CompassCalibrator::fit_acceptable: diagonals in (0.2, 5), |off-diagonals| < 1.
constexpr double kMinDiagonal = 0.2, kMaxDiagonal = 5.0, kMaxOffDiagonal = 1.0;
// AP_Arming.cpp AP_ARMING_COMPASS_MAGFIELD_MIN/MAX: "Check mag field" outside 185..875 mGauss.
constexpr double kFieldMinMilligauss = 185.0, kFieldMaxMilligauss = 875.0;

std::string fixed(double v, int decimals = 1) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(decimals);
  s << v;
  return s.str();
}

void checkLimits(const ArduPilotCompass& c, double fieldMilligauss,
                 std::vector<std::string>& warnings) {
  if (c.offsets.norm() > kOffsetsMaxMilligauss)
    warnings.push_back("ArduPilot: |COMPASS_OFS| = " + fixed(c.offsets.norm()) +
                       " mGauss exceeds COMPASS_OFFS_MAX's default 1800: arming fails with "
                       "\"Compass offsets too high\" unless COMPASS_OFFS_MAX is raised");
  for (int i = 0; i < 3; ++i) {
    if (c.diagonals[i] <= kMinDiagonal || c.diagonals[i] >= kMaxDiagonal ||
        std::fabs(c.offDiagonals[i]) >= kMaxOffDiagonal) {
      warnings.push_back(
          "ArduPilot: COMPASS_DIA/ODI outside the range its own calibrator "
          "accepts (DIA 0.2..5, |ODI| < 1)");
      break;
    }
  }
  if (fieldMilligauss < kFieldMinMilligauss || fieldMilligauss > kFieldMaxMilligauss)
    warnings.push_back("ArduPilot: corrected field " + fixed(fieldMilligauss) +
                       " mGauss is outside 185..875: arming fails with \"Check mag field\"");
}

}  // namespace

ArduPilotCompass toArduPilot(const Eigen::Matrix3d& m, const MicroteslaCorrection& correction,
                             std::vector<std::string>& warnings) {
  ArduPilotCompass c;
  // corrected = M*SCALE*(raw + OFS) = W (raw - b): the matrix is unitless, OFS = -b.
  c.offsets = -correction.offset * kMilligaussPerMicrotesla;
  const double gain = std::cbrt(m.determinant());
  const bool gainApplied = gain >= kMinScale && gain <= kMaxScale;
  c.scale = gainApplied ? gain : 1.0;
  const Eigen::Matrix3d shape = m / c.scale;
  c.diagonals = shape.diagonal();
  c.offDiagonals = {shape(0, 1), shape(0, 2), shape(1, 2)};
  if (!gainApplied)
    warnings.push_back("ArduPilot: overall gain " + fixed(gain, 3) +
                       " is outside the COMPASS_SCALE range ArduPilot applies (0.667..1.5); "
                       "COMPASS_SCALE = 1 and the gain stays in DIA/ODI");
  checkLimits(c, correction.fieldStrength * kMilligaussPerMicrotesla, warnings);
  return c;
}

std::string arduPilotParamFile(const ArduPilotCompass& c, int instance,
                               const std::vector<std::string>& comments) {
  const std::string n = instance == 1 ? "" : std::to_string(instance);
  std::ostringstream out;
  for (const auto& line : comments) out << "# " << line << "\n";
  const char axis[3] = {'X', 'Y', 'Z'};
  for (int i = 0; i < 3; ++i)
    out << "COMPASS_OFS" << n << '_' << axis[i] << ',' << decimal(c.offsets[i]) << "\n";
  for (int i = 0; i < 3; ++i)
    out << "COMPASS_DIA" << n << '_' << axis[i] << ',' << decimal(c.diagonals[i]) << "\n";
  for (int i = 0; i < 3; ++i)
    out << "COMPASS_ODI" << n << '_' << axis[i] << ',' << decimal(c.offDiagonals[i]) << "\n";
  out << "COMPASS_SCALE" << n << ',' << decimal(c.scale) << "\n";
  return out.str();
}

}  // namespace magcal::exporting
