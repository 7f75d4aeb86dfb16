#pragma once
// Magnetometer recordings in the formats people have: CSV with a header naming the field columns
// (mx/my/mz, mag_x/..., x/y/z, "Magnetometer X (uT)", ...), Magneto's whitespace "x y z" text, and
// MotionCal `Raw:` logs. The format is detected from the content, not the file name.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "core/io/table.h"

namespace magcal::io {

enum class MagFormat { Csv, Xyz, MotionCalRaw };
std::string toString(MagFormat format);

struct MagnetometerData {
  std::string source;
  MagFormat format = MagFormat::Csv;
  std::string unit = "unknown";  ///< "uT", "mG", "G", "nT" when the file says so, else "unknown"
  std::vector<Eigen::Vector3d> mag;  ///< one per data row, in `unit`
  std::vector<long> lines;           ///< source line of each sample
  std::vector<Eigen::Vector3d> acc;  ///< m/s^2, one per sample when the file has them, else empty
  Table table;                       ///< every column as read (the CLI's apply keeps them)
  int magColumn[3] = {-1, -1, -1};   ///< indices into table.columns
};

struct ReadOptions {
  std::size_t minSamples = 10;  ///< fewer is bad input
  bool checkGeometry = true;    ///< identical / collinear samples are bad input (for fitting)
};

/// Reads and validates (non-numeric cell, missing column, NaN/inf, too few samples, all samples
/// identical or collinear): InputError naming file, line and problem.
MagnetometerData readMagnetometerFile(const std::string& path, const ReadOptions& options = {});
MagnetometerData parseMagnetometer(const std::string& text, const std::string& source,
                                   const ReadOptions& options = {});

/// Factor that turns `unit` into uT (1 for "uT", 100 for "G", ...), nullopt if unknown.
std::optional<double> microteslaPerUnit(const std::string& unit);

/// Throws InputError when the samples cannot define an ellipsoid at all: identical or on a line.
void checkSampleGeometry(const std::vector<Eigen::Vector3d>& samples,
                         const std::vector<long>& lines, const std::string& source);

}  // namespace magcal::io
