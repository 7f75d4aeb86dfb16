#include "core/export/px4_params.h"

#include <cmath>
#include <sstream>

namespace magcal::exporting {
namespace {

constexpr double kGaussPerMicrotesla = 0.01;
// mag_calibration.cpp MAG_MAX_OFFSET_LEN: PX4 warns "mag with large offsets" above 1.3 G per
// axis (the sensor range is about 1.9 G, so such offsets saturate in some directions).
constexpr double kMaxOffsetGauss = 1.3;
constexpr int kMavParamTypeReal32 = 9;

}  // namespace

Px4Magnetometer toPx4(const Eigen::Matrix3d& s, const MicroteslaCorrection& correction,
                      std::vector<std::string>& warnings) {
  Px4Magnetometer m;
  m.offsets = correction.offset * kGaussPerMicrotesla;  // both subtract: OFF = b
  m.scales = s.diagonal();
  m.offDiagonals = {s(0, 1), s(0, 2), s(1, 2)};
  if (m.offsets.cwiseAbs().maxCoeff() > kMaxOffsetGauss)
    warnings.push_back(
        "PX4: an offset exceeds 1.3 gauss, which PX4's own calibration reports "
        "as \"mag with large offsets\" (the sensor saturates in some directions)");
  return m;
}

std::string px4ParamFile(const Px4Magnetometer& m, const Px4FileOptions& o,
                         const std::vector<std::string>& comments) {
  std::ostringstream out;
  out << "# Onboard parameters for Vehicle " << o.systemId << "\n#\n";
  for (const auto& line : comments) out << "# " << line << "\n";
  out << "#\n# Vehicle-Id Component-Id Name Value Type\n";
  const std::string prefix = "CAL_MAG" + std::to_string(o.instance) + "_";
  const char axis[3] = {'X', 'Y', 'Z'};
  auto row = [&](const std::string& name, double value) {
    out << o.systemId << '\t' << o.componentId << '\t' << prefix << name << '\t' << decimal(value)
        << '\t' << kMavParamTypeReal32 << "\n";
  };
  for (int i = 0; i < 3; ++i) row(std::string(1, axis[i]) + "OFF", m.offsets[i]);
  for (int i = 0; i < 3; ++i) row(std::string(1, axis[i]) + "SCALE", m.scales[i]);
  for (int i = 0; i < 3; ++i) row(std::string(1, axis[i]) + "ODIAG", m.offDiagonals[i]);
  return out.str();
}

}  // namespace magcal::exporting
