#include "app/magcal/commands/fit_gyro.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

namespace magcal::cli {
namespace {

// "Gyroscope X (deg/s)" -> "gyroscopexdegs", "gyr_x" -> "gyrx".
std::string squash(const std::string& name) {
  std::string out;
  for (char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

struct Found {
  int column = -1;
  double scale = 1.0;  ///< to rad/s or s
};

// First column whose squashed name is <prefix><suffix>, with the unit suffixes given.
Found find(const io::Table& table, const std::vector<std::string>& names,
           const std::vector<std::pair<std::string, double>>& units) {
  for (const auto& name : names)
    for (const auto& [unit, scale] : units)
      for (std::size_t i = 0; i < table.columns.size(); ++i)
        if (squash(table.columns[i]) == name + unit) return {static_cast<int>(i), scale};
  return {};
}

}  // namespace

GyroColumns gyroColumnsOf(const io::MagnetometerData& data) {
  GyroColumns g;
  const io::Table& table = data.table;
  if (data.format != io::MagFormat::Csv || table.rows.size() != data.mag.size()) return g;
  const double degree = M_PI / 180.0;
  const std::vector<std::pair<std::string, double>> rateUnits = {
      {"", 1.0}, {"rads", 1.0}, {"degs", degree}, {"dps", degree}};
  Found axis[3];
  for (int a = 0; a < 3; ++a) {
    std::vector<std::string> names;
    for (const char* prefix : {"gyroscope", "gyro", "gyr", "g"})
      names.push_back(prefix + std::string(1, "xyz"[a]));
    axis[a] = find(table, names, rateUnits);
  }
  const Found time =
      find(table, {"ts", "time", "t", "timestamp"}, {{"", 1.0}, {"s", 1.0}, {"ms", 1e-3}});
  if (axis[0].column < 0 || axis[1].column < 0 || axis[2].column < 0) return g;
  if (time.column < 0) {
    g.note = "gyroscope columns found but no time column (t_s, time, ...): gyroscope not used";
    return g;
  }
  std::vector<Eigen::Vector3d> gyro;
  std::vector<double> stamps;
  for (const auto& row : table.rows) {
    const auto number = [&](const Found& f, double& out) {
      const std::string& cell = row.cells[static_cast<std::size_t>(f.column)];
      char* end = nullptr;
      out = std::strtod(cell.c_str(), &end) * f.scale;
      return end != cell.c_str() && *end == '\0' && std::isfinite(out);
    };
    Eigen::Vector3d w;
    double t = 0;
    bool ok = number(time, t);
    for (int a = 0; a < 3; ++a) ok = number(axis[a], w[a]) && ok;
    if (!ok) {
      g.note = data.source + ":" + std::to_string(row.line) +
               ": gyroscope or time cell is not a number: gyroscope not used";
      return g;
    }
    if (!stamps.empty() && !(t > stamps.back())) {
      g.note = data.source + ":" + std::to_string(row.line) +
               ": time does not increase: gyroscope not used";
      return g;
    }
    gyro.push_back(w);
    stamps.push_back(t);
  }
  g.gyro = std::move(gyro);
  g.time = std::move(stamps);
  return g;
}

}  // namespace magcal::cli
