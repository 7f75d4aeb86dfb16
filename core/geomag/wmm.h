#pragma once
// World Magnetic Model 2025 (NOAA/NGA): the expected Earth field for a place and time, used to put
// calibrated output in uT when the input unit is unknown and to judge a fit's field strength.
// Spherical-harmonic synthesis to degree 12 written from the WMM technical report; see
// docs/cli.md for why this is not GeographicLib's MagneticModel.
#include <optional>
#include <string>
#include <vector>

namespace magcal::geomag {

/// Field at one point, in uT (x north, y east, z down) and degrees (declination east positive,
/// inclination positive down).
struct FieldElements {
  double x = 0, y = 0, z = 0;
  double horizontal = 0;  ///< H
  double total = 0;       ///< F = |B|
  double inclinationDeg = 0;
  double declinationDeg = 0;
};

class WorldMagneticModel {
 public:
  /// Parses a NOAA .COF coefficient file; throws magcal::InputError naming the line.
  static WorldMagneticModel fromText(const std::string& text, const std::string& source);
  static WorldMagneticModel fromFile(const std::string& path);
  /// The WMM2025 coefficients compiled into the program (works without any file).
  static const WorldMagneticModel& embedded();
  /// explicitPath if given, else $MAGCAL_RESOURCES/wmm/WMM2025.COF, else the build's
  /// resources/wmm/WMM2025.COF, else the embedded copy. A path that is named but missing is an
  /// error, not a silent fallback.
  static WorldMagneticModel load(const std::optional<std::string>& explicitPath = std::nullopt);

  /// latitude/longitude in degrees (WGS-84 geodetic), altitude in metres above the ellipsoid,
  /// time as a decimal year (e.g. 2026.5).
  [[nodiscard]] FieldElements field(double latDeg, double lonDeg, double altMeters,
                                    double decimalYear) const;

  [[nodiscard]] double epoch() const { return epoch_; }
  [[nodiscard]] bool covers(double decimalYear) const {
    return decimalYear >= epoch_ && decimalYear <= epoch_ + 5.0;
  }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::string& source() const { return source_; }

 private:
  static constexpr int kDegree = 12;
  static constexpr int kCount = (kDegree + 1) * (kDegree + 2) / 2;
  static int index(int n, int m) { return n * (n + 1) / 2 + m; }
  double epoch_ = 0;
  std::string name_, source_;
  std::vector<double> g_ = std::vector<double>(kCount, 0.0), h_ = g_, gDot_ = g_, hDot_ = g_;
};

/// Decimal year of a calendar date "YYYY-MM-DD" (start of day); throws magcal::InputError on a
/// malformed or impossible date, naming `what` (e.g. "--date").
double decimalYearFromDate(const std::string& date, const std::string& what = "date");

}  // namespace magcal::geomag
