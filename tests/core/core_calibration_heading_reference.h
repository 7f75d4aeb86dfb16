#pragma once
// Test helper: heading error of calibrated magnetometer data against an optical reference
// attitude, the way the BROAD notes (tests/data/broad/README.md) measure it.
//
// For every sample with a valid reference quaternion q (sensor to ENU) the calibrated field
// c = W (m - b) is turned into ENU, f = q c, and its horizontal angle atan2(f_north, f_east)
// is taken. The Earth's field is constant, so that angle should be constant too: its deviation
// from the circular mean (one constant offset removed: declination and the sensor-to-body
// alignment) is the heading error. Errors are averaged over 1 s blocks (noise and latency
// average out as the notes prescribe) and the RMS over blocks is returned, in degrees.
// Also a minimal CSV reader for the BROAD, CK-Explorer and x-io files, so these tests do not
// depend on the io module.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"

namespace magcal::testing {

/// Columns of a CSV file by header name; '#' lines are skipped; "nan" parses as NaN.
struct CsvTable {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  [[nodiscard]] const std::vector<double>& column(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return columns[i];
    throw std::runtime_error("no column " + name);
  }
  [[nodiscard]] std::size_t rows() const { return columns.empty() ? 0 : columns[0].size(); }
};

inline CsvTable readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  CsvTable t;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    std::string cell;
    std::vector<std::string> cells;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (t.names.empty()) {
      t.names = cells;
      t.columns.resize(cells.size());
      continue;
    }
    for (std::size_t i = 0; i < t.columns.size(); ++i)
      t.columns[i].push_back(i < cells.size() ? std::strtod(cells[i].c_str(), nullptr) : NAN);
  }
  return t;
}

inline std::vector<Eigen::Vector3d> vectors(const CsvTable& t, const std::string& x,
                                            const std::string& y, const std::string& z) {
  std::vector<Eigen::Vector3d> v;
  const auto &cx = t.column(x), &cy = t.column(y), &cz = t.column(z);
  for (std::size_t i = 0; i < cx.size(); ++i) v.emplace_back(cx[i], cy[i], cz[i]);
  return v;
}

/// One recording with the optical reference (BROAD layout).
struct ReferencedRecording {
  std::vector<double> time;
  std::vector<Eigen::Vector3d> mag;
  std::vector<Eigen::Quaterniond> reference;  ///< sensor to ENU; NaN where tracking was lost
  std::vector<bool> movement;
};

inline ReferencedRecording readBroad(const std::string& path) {
  const CsvTable t = readCsv(path);
  ReferencedRecording r;
  r.time = t.column("t_s");
  r.mag = vectors(t, "mag_x", "mag_y", "mag_z");
  const auto &w = t.column("opt_qw"), &x = t.column("opt_qx"), &y = t.column("opt_qy"),
             &z = t.column("opt_qz"), &m = t.column("movement");
  for (std::size_t i = 0; i < t.rows(); ++i) {
    r.reference.emplace_back(w[i], x[i], y[i], z[i]);
    r.movement.push_back(m[i] > 0.5);
  }
  return r;
}

/// Heading error RMS (deg, 1 s block means) of `calibration` over the samples selected by `use`.
template <typename Select>
double headingErrorAgainstReferenceDeg(const ReferencedRecording& r, const Calibration& calibration,
                                       Select use, double blockSeconds = 1.0) {
  std::vector<double> t, angle;
  double sx = 0, sy = 0;
  for (std::size_t i = 0; i < r.mag.size(); ++i) {
    if (!use(i) || !r.reference[i].coeffs().allFinite() || !r.mag[i].allFinite()) continue;
    const Eigen::Vector3d f = r.reference[i].normalized() * calibration.apply(r.mag[i]);
    const double a = std::atan2(f.y(), f.x());  // ENU: angle of the horizontal field from east
    t.push_back(r.time[i]);
    angle.push_back(a);
    sx += std::cos(a);
    sy += std::sin(a);
  }
  if (angle.empty()) throw std::runtime_error("no samples selected");
  const double offset = std::atan2(sy, sx);
  std::map<long, std::pair<double, int>> blocks;
  for (std::size_t i = 0; i < angle.size(); ++i) {
    auto& b = blocks[static_cast<long>(std::floor(t[i] / blockSeconds))];
    b.first += std::remainder(angle[i] - offset, 2 * M_PI);
    b.second += 1;
  }
  std::vector<double> means;
  double mean = 0;
  for (const auto& [k, b] : blocks) {
    means.push_back(b.first / b.second);
    mean += means.back();
  }
  mean /= static_cast<double>(means.size());
  double ss = 0;
  for (double m : means) ss += (m - mean) * (m - mean);
  return std::sqrt(ss / static_cast<double>(means.size())) * 180.0 / M_PI;
}

}  // namespace magcal::testing
