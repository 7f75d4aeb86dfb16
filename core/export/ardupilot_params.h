#pragma once
// ArduPilot's compass calibration parameters (AP_Compass_Backend::correct_field):
//   corrected_mG = M * (SCALE * (raw_mG + OFS)),  M = [[DIA_X ODI_X ODI_Y] [ODI_X DIA_Y ODI_Z]
//                                                      [ODI_Y ODI_Z DIA_Z]]
// with raw and corrected in milligauss in the vehicle frame (after
// COMPASS_ORIENT/AHRS_ORIENTATION).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/export/export_correction.h"

namespace magcal::exporting {

struct ArduPilotCompass {
  Eigen::Vector3d offsets = Eigen::Vector3d::Zero();  ///< OFS_X/Y/Z, mGauss (added to raw)
  Eigen::Vector3d diagonals = Eigen::Vector3d::Ones();
  Eigen::Vector3d offDiagonals = Eigen::Vector3d::Zero();  ///< ODI_X = xy, ODI_Y = xz, ODI_Z = yz
  double scale = 1.0;                                      ///< COMPASS_SCALE
};

/// Splits the symmetric `matrix` into SCALE = cbrt(det) and M = matrix / SCALE (ArduPilot's
/// ellipsoid shape with its overall gain apart); SCALE = 1 when cbrt(det) is outside the range
/// ArduPilot applies. Appends warnings for values ArduPilot's checks would reject.
[[nodiscard]] ArduPilotCompass toArduPilot(const Eigen::Matrix3d& symmetricMatrix,
                                           const MicroteslaCorrection& correction,
                                           std::vector<std::string>& warnings);

/// Parameter names of compass `instance` (1..3): COMPASS_OFS_X or COMPASS_OFS2_X, ...
/// The file is "NAME,VALUE" lines and '#' comment lines: Mission Planner's format, which
/// MAVProxy's "param load" reads too.
[[nodiscard]] std::string arduPilotParamFile(const ArduPilotCompass& compass, int instance,
                                             const std::vector<std::string>& comments);

}  // namespace magcal::exporting
