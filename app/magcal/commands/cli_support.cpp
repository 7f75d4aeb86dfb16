#include "app/magcal/commands/cli_support.h"

#include "core/common/input_error.h"
#include "core/io/calibration_file.h"

namespace magcal::cli {

std::optional<std::array<double, 3>> parseLocation(const Arguments& args) {
  if (!args.value("--location")) return std::nullopt;
  const auto v = args.numbers("--location");
  if (v.size() < 2 || v.size() > 3)
    throw UsageError("option --location: expected LAT,LON or LAT,LON,ALT_M");
  if (v[0] < -90 || v[0] > 90)
    throw UsageError("option --location: latitude " + std::to_string(v[0]) + " is outside -90..90");
  if (v[1] < -180 || v[1] > 360)
    throw UsageError("option --location: longitude " + std::to_string(v[1]) +
                     " is outside -180..360");
  const double alt = v.size() == 3 ? v[2] : 0.0;
  if (alt < -1000 || alt > 1.0e6)
    throw UsageError("option --location: altitude " + std::to_string(alt) +
                     " m is outside -1 km..1000 km");
  return std::array<double, 3>{v[0], v[1], alt};
}

std::string todayUtc() { return io::utcNowIso8601().substr(0, 10); }  // YYYY-MM-DD

std::optional<ExpectedField> expectedField(const Arguments& args) {
  const auto location = parseLocation(args);
  if (!location) {
    if (args.value("--date")) throw UsageError("option --date needs --location as well");
    return std::nullopt;
  }
  ExpectedField e;
  e.location = *location;
  e.date = args.value("--date", todayUtc());
  try {
    e.decimalYear = geomag::decimalYearFromDate(e.date, "--date");
  } catch (const InputError& error) {
    throw UsageError(std::string("option ") + error.what());
  }
  const auto model = geomag::WorldMagneticModel::load(args.value("--wmm-file"));
  e.dateOutsideModel = !model.covers(e.decimalYear);
  e.field = model.field(e.location[0], e.location[1], e.location[2], e.decimalYear);
  return e;
}

std::string csvCell(const std::string& text) {
  const bool quote = text.find_first_of(",\"\n") != std::string::npos ||
                     (!text.empty() && (text.front() == ' ' || text.back() == ' '));
  if (!quote) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace magcal::cli
