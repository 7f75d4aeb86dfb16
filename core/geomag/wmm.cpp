#include "core/geomag/wmm.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/common/input_error.h"

namespace magcal::geomag {
namespace detail {
extern const char* const kEmbeddedCof;
}

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kWgs84A = 6378.137;  // km
constexpr double kWgs84F = 1.0 / 298.257223563;
constexpr double kReferenceRadius = 6371.2;  // km, WMM geomagnetic reference sphere

bool fileExists(const std::string& path) { return std::ifstream(path).good(); }

}  // namespace

WorldMagneticModel WorldMagneticModel::fromText(const std::string& text,
                                                const std::string& source) {
  WorldMagneticModel model;
  model.source_ = source;
  std::istringstream in(text);
  std::string line;
  long lineNo = 0;
  bool header = false, ended = false;
  std::vector<bool> seen(kCount, false);
  while (std::getline(in, line)) {
    ++lineNo;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto first = line.find_first_not_of(" \t");
    if (line.compare(first, 4, "9999") == 0) {  // terminator lines of the .COF format
      ended = true;
      break;
    }
    std::istringstream fields(line);
    if (!header) {
      if (!(fields >> model.epoch_ >> model.name_) || model.epoch_ < 1900 || model.epoch_ > 2200)
        throw InputError(source, lineNo, "expected the header 'EPOCH NAME DATE' of a .COF file");
      header = true;
      continue;
    }
    int n = 0, m = 0;
    double g = 0, h = 0, gd = 0, hd = 0;
    if (!(fields >> n >> m >> g >> h >> gd >> hd))
      throw InputError(source, lineNo, "expected 'n m g h g_dot h_dot' (six numbers)");
    if (n < 1 || n > kDegree || m < 0 || m > n)
      throw InputError(source, lineNo,
                       "degree/order out of range (n=" + std::to_string(n) + ", m=" +
                           std::to_string(m) + ", model degree " + std::to_string(kDegree) + ")");
    const int k = index(n, m);
    if (seen[k])
      throw InputError(source, lineNo,
                       "duplicate coefficient n=" + std::to_string(n) + " m=" + std::to_string(m));
    seen[k] = true;
    model.g_[k] = g;
    model.h_[k] = h;
    model.gDot_[k] = gd;
    model.hDot_[k] = hd;
  }
  if (!header) throw InputError(source, 0, "empty coefficient file");
  for (int n = 1; n <= kDegree; ++n)
    for (int m = 0; m <= n; ++m)
      if (!seen[index(n, m)])
        throw InputError(source, 0,
                         "missing coefficient n=" + std::to_string(n) + " m=" + std::to_string(m) +
                             (ended ? "" : " (file ends without the 9999 terminator)"));
  return model;
}

WorldMagneticModel WorldMagneticModel::fromFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the WMM coefficient file");
  std::ostringstream text;
  text << in.rdbuf();
  return fromText(text.str(), path);
}

const WorldMagneticModel& WorldMagneticModel::embedded() {
  static const WorldMagneticModel model = fromText(detail::kEmbeddedCof, "embedded WMM2025.COF");
  return model;
}

WorldMagneticModel WorldMagneticModel::load(const std::optional<std::string>& explicitPath) {
  if (explicitPath) return fromFile(*explicitPath);
  if (const char* env = std::getenv("MAGCAL_RESOURCES"); env && *env) {
    const std::string path = std::string(env) + "/wmm/WMM2025.COF";
    if (!fileExists(path))
      throw InputError(path, 0, "not found (MAGCAL_RESOURCES is set, so this file is required)");
    return fromFile(path);
  }
  const std::string built = std::string(MAGCAL_RESOURCES_DIR) + "/wmm/WMM2025.COF";
  if (fileExists(built)) return fromFile(built);
  return embedded();
}

FieldElements WorldMagneticModel::field(double latDeg, double lonDeg, double altMeters,
                                        double decimalYear) const {
  // Geodetic (WGS-84) to geocentric spherical coordinates.
  const double lat = latDeg * kDeg, lon = lonDeg * kDeg, hKm = altMeters / 1000.0;
  const double e2 = kWgs84F * (2.0 - kWgs84F);
  const double sinLat = std::sin(lat), cosLat = std::cos(lat);
  const double rc = kWgs84A / std::sqrt(1.0 - e2 * sinLat * sinLat);
  const double p = (rc + hKm) * cosLat, zc = (rc * (1.0 - e2) + hKm) * sinLat;
  const double r = std::sqrt(p * p + zc * zc);
  const double latC = std::asin(zc / r);
  // Colatitude theta; Schmidt semi-normalised P_n^m(cos theta) and dP/dtheta by recursion.
  const double ct = std::sin(latC), st = std::max(std::cos(latC), 1e-12);
  std::vector<double> P(kCount, 0.0), dP(kCount, 0.0);
  P[0] = 1.0;
  P[index(1, 0)] = ct;
  dP[index(1, 0)] = -st;
  P[index(1, 1)] = st;
  dP[index(1, 1)] = ct;
  for (int n = 2; n <= kDegree; ++n) {
    const double k = std::sqrt((2.0 * n - 1.0) / (2.0 * n));
    P[index(n, n)] = k * st * P[index(n - 1, n - 1)];
    dP[index(n, n)] = k * (ct * P[index(n - 1, n - 1)] + st * dP[index(n - 1, n - 1)]);
    for (int m = 0; m < n; ++m) {
      const double a = (2.0 * n - 1.0) / std::sqrt(double(n * n - m * m));
      const double b = std::sqrt(double((n - 1) * (n - 1) - m * m) / double(n * n - m * m));
      const double p2 = n - 2 >= m ? P[index(n - 2, m)] : 0.0;
      const double dp2 = n - 2 >= m ? dP[index(n - 2, m)] : 0.0;
      P[index(n, m)] = a * ct * P[index(n - 1, m)] - b * p2;
      dP[index(n, m)] = a * (ct * dP[index(n - 1, m)] - st * P[index(n - 1, m)]) - b * dp2;
    }
  }
  const double dt = decimalYear - epoch_;
  double bNorth = 0, bEast = 0, bDown = 0;  // geocentric components
  double ratio = kReferenceRadius / r, ratioPow = ratio * ratio;
  for (int n = 1; n <= kDegree; ++n) {
    ratioPow *= ratio;  // (a/r)^(n+2)
    for (int m = 0; m <= n; ++m) {
      const int k = index(n, m);
      const double g = g_[k] + dt * gDot_[k], h = h_[k] + dt * hDot_[k];
      const double cm = std::cos(m * lon), sm = std::sin(m * lon);
      const double gc = g * cm + h * sm;
      bNorth += ratioPow * gc * dP[k];
      bEast += ratioPow * m * (g * sm - h * cm) * P[k] / st;
      bDown -= ratioPow * (n + 1) * gc * P[k];
    }
  }
  // Rotate from the geocentric to the geodetic frame; nT to uT.
  const double psi = latC - lat;
  FieldElements f;
  f.x = (bNorth * std::cos(psi) - bDown * std::sin(psi)) / 1000.0;
  f.y = bEast / 1000.0;
  f.z = (bNorth * std::sin(psi) + bDown * std::cos(psi)) / 1000.0;
  f.horizontal = std::hypot(f.x, f.y);
  f.total = std::hypot(f.horizontal, f.z);
  f.inclinationDeg = std::atan2(f.z, f.horizontal) / kDeg;
  f.declinationDeg = std::atan2(f.y, f.x) / kDeg;
  return f;
}

double decimalYearFromDate(const std::string& date, const std::string& what) {
  int y = 0, m = 0, d = 0;
  char dash1 = 0, dash2 = 0, extra = 0;
  std::istringstream in(date);
  if (!(in >> y >> dash1 >> m >> dash2 >> d) || dash1 != '-' || dash2 != '-' || (in >> extra))
    throw InputError(what, 0, "'" + date + "' is not a date YYYY-MM-DD");
  const bool leap = (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
  const int monthDays[] = {31, leap ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (y < 1900 || y > 2200 || m < 1 || m > 12 || d < 1 || d > monthDays[m - 1])
    throw InputError(what, 0, "'" + date + "' is not a valid calendar date");
  int dayOfYear = d;
  for (int i = 0; i < m - 1; ++i) dayOfYear += monthDays[i];
  return y + (dayOfYear - 1) / (leap ? 366.0 : 365.0);
}

}  // namespace magcal::geomag
