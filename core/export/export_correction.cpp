#include "core/export/export_correction.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/common/input_error.h"
#include "core/io/magnetometer_reader.h"

namespace magcal::exporting {
namespace {

// |W - W^T| / |W| (Frobenius) below which W counts as symmetric and is averaged with its
// transpose. Fitted W are symmetric up to double rounding (~1e-15) after the JSON round trip;
// averaging at this level changes exports by far less than the 1e-6 round-trip tolerance.
constexpr double kSymmetricTolerance = 1e-9;

double unitScale(const std::string& unit, const std::string& key, const std::string& source) {
  const auto scale = io::microteslaPerUnit(unit);
  if (!scale)
    throw InputError(source, 0,
                     key + " is '" + unit +
                         "': this export needs readings in a physical unit (uT, mG, G, nT); fit "
                         "with --unit or a known input unit");
  return *scale;
}

std::string format(double value, const char* pattern) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

}  // namespace

MicroteslaCorrection microteslaCorrection(const io::CalibrationFile& file,
                                          const std::string& source) {
  const Calibration& c = file.fit.calibration;
  const double in = unitScale(c.unit, "input_unit", source);             // uT per raw unit
  const double out = unitScale(file.outputUnit, "output_unit", source);  // uT per output unit
  MicroteslaCorrection m;
  m.matrix = c.softIron * (out / in);
  m.offset = c.hardIron * in;
  m.fieldStrength = c.fieldStrength * out;
  return m;
}

PolarDecomposition polarDecomposition(const Eigen::Matrix3d& w) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(w, Eigen::ComputeFullU | Eigen::ComputeFullV);
  PolarDecomposition p;
  const Eigen::Matrix3d& v = svd.matrixV();
  p.rotation = svd.matrixU() * v.transpose();
  p.symmetric = v * svd.singularValues().asDiagonal() * v.transpose();
  const double cosAngle = std::clamp((p.rotation.trace() - 1.0) / 2.0, -1.0, 1.0);
  p.rotationDeg = std::acos(cosAngle) * 180.0 / M_PI;
  return p;
}

Eigen::Matrix3d symmetricForTarget(const Eigen::Matrix3d& w, AsymmetricMatrix policy,
                                   const std::string& target, const std::string& source,
                                   std::vector<std::string>& warnings) {
  const double asymmetry = (w - w.transpose()).norm() / w.norm();
  if (asymmetry <= kSymmetricTolerance) {
    const Eigen::Matrix3d s = (w + w.transpose()) / 2.0;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(s, Eigen::EigenvaluesOnly);
    if (eig.eigenvalues().minCoeff() > 0.0) return s;
  }
  const PolarDecomposition polar = polarDecomposition(w);
  const std::string angle = format(polar.rotationDeg, "%.3f");
  if (policy == AsymmetricMatrix::Refuse)
    throw InputError(source, 0,
                     "soft_iron is not a symmetric positive-definite matrix (it holds a rotation "
                     "of " +
                         angle + " deg); " + target +
                         " can only hold a symmetric matrix. --drop-rotation exports its "
                         "symmetric part S of W = R S instead");
  warnings.push_back(
      "soft_iron is not symmetric positive definite: exported its symmetric part S "
      "of W = R S; the dropped rotation R is " +
      angle + " deg, so " + target +
      " output is rotated by that angle against magcal's (same magnitude)");
  return polar.symmetric;
}

std::string decimal(double value, int significant) {
  if (value == 0.0 || !std::isfinite(value)) return value == 0.0 ? "0" : format(value, "%g");
  const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(value))));
  const int decimals = std::clamp(significant - 1 - exponent, 0, 30);
  char text[80];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  std::string s = text;
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

}  // namespace magcal::exporting
