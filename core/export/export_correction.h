#pragma once
// What every export starts from: the file's correction restated for raw readings in uT, and the
// symmetric matrix the autopilots and the MotionCal EEPROM can hold.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/io/calibration_file.h"

namespace magcal::exporting {

/// calibrated_uT = matrix * (raw_uT - offset); |calibrated| is about fieldStrength (uT).
struct MicroteslaCorrection {
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  double fieldStrength = 50.0;
};

/// Converts the file's W (raw - b) to uT in and out. InputError(source) when input_unit or
/// output_unit is not a known physical unit: the autopilots need Gauss-based units.
[[nodiscard]] MicroteslaCorrection microteslaCorrection(const io::CalibrationFile& file,
                                                        const std::string& source);

/// What to do with a matrix a symmetric-only target cannot hold.
enum class AsymmetricMatrix {
  Refuse,       ///< InputError naming the target and the asymmetry (default)
  DropRotation  ///< W = R S (polar decomposition): export S, warn with R's angle
};

/// The symmetric positive-definite matrix to export for `w`. A matrix symmetric to within
/// rounding is symmetrised silently; otherwise `policy` decides. Warnings are appended.
[[nodiscard]] Eigen::Matrix3d symmetricForTarget(const Eigen::Matrix3d& w, AsymmetricMatrix policy,
                                                 const std::string& target,
                                                 const std::string& source,
                                                 std::vector<std::string>& warnings);

/// Right polar decomposition W = R S: R a rotation, S symmetric positive definite (det W > 0).
struct PolarDecomposition {
  Eigen::Matrix3d rotation, symmetric;
  double rotationDeg = 0.0;  ///< angle of R
};
[[nodiscard]] PolarDecomposition polarDecomposition(const Eigen::Matrix3d& w);

/// A number as plain decimal text with `significant` digits and no exponent (ground stations
/// parse it with a plain float parser); trailing zeros trimmed.
[[nodiscard]] std::string decimal(double value, int significant = 9);

}  // namespace magcal::exporting
