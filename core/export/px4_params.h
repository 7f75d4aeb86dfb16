#pragma once
// PX4's magnetometer calibration (src/lib/sensor_calibration/Magnetometer.hpp, Correct()):
//   corrected_G = R_rot * (S * (raw_G - OFF)),  S = [[XSCALE XODIAG YODIAG] [XODIAG YSCALE ZODIAG]
//                                                    [YODIAG ZODIAG ZSCALE]]
// with raw and corrected in gauss; R_rot is CAL_MAGn_ROT (external) or the board rotation.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/export/export_correction.h"

namespace magcal::exporting {

struct Px4Magnetometer {
  Eigen::Vector3d offsets = Eigen::Vector3d::Zero();  ///< X/Y/ZOFF, gauss (subtracted from raw)
  Eigen::Vector3d scales = Eigen::Vector3d::Ones();   ///< X/Y/ZSCALE: diagonal of S
  Eigen::Vector3d offDiagonals =
      Eigen::Vector3d::Zero();  ///< XODIAG = S01, YODIAG = S02, ZODIAG = S12
};

/// S = the symmetric matrix, OFF = b in gauss; warnings for values PX4's calibration flags.
[[nodiscard]] Px4Magnetometer toPx4(const Eigen::Matrix3d& symmetricMatrix,
                                    const MicroteslaCorrection& correction,
                                    std::vector<std::string>& warnings);

struct Px4FileOptions {
  int instance = 0;     ///< CAL_MAG<instance>_..., 0..3
  int systemId = 1;     ///< MAVLink system id: QGroundControl refuses a file from another id
  int componentId = 1;  ///< the autopilot's component
};

/// QGroundControl's parameter file: '#' comments, then tab-separated
/// "vehicle-id component-id name value type" rows, type 9 = MAV_PARAM_TYPE_REAL32.
[[nodiscard]] std::string px4ParamFile(const Px4Magnetometer& mag, const Px4FileOptions& options,
                                       const std::vector<std::string>& comments);

}  // namespace magcal::exporting
