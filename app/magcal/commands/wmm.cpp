// magcal wmm: the World Magnetic Model's field for a place and date.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/cli_support.h"

namespace magcal::cli {
namespace {

int runWmm(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"--location", "--date", "--wmm-file"}, {"--json"});
  args.requirePositional(0, "no positional arguments");
  if (!args.value("--location")) throw UsageError("option --location is required");
  const auto e = *expectedField(args);
  const auto& f = e.field;
  if (e.dateOutsideModel)
    std::cerr << "magcal wmm: warning: " << e.date
              << " is outside WMM2025's validity (2025.0 to 2030.0); the field is extrapolated\n";
  if (args.flag("--json")) {
    nlohmann::json j = {{"location", e.location},
                        {"date", e.date},
                        {"decimal_year", e.decimalYear},
                        {"x_uT", f.x},
                        {"y_uT", f.y},
                        {"z_uT", f.z},
                        {"horizontal_uT", f.horizontal},
                        {"total_uT", f.total},
                        {"inclination_deg", f.inclinationDeg},
                        {"declination_deg", f.declinationDeg},
                        {"model", "WMM2025"}};
    std::cout << j.dump(2) << "\n";
    return kOk;
  }
  std::printf("WMM2025 at %.5f, %.5f, %.0f m on %s (%.4f)\n", e.location[0], e.location[1],
              e.location[2], e.date.c_str(), e.decimalYear);
  std::printf("  north X      %10.3f uT\n  east Y       %10.3f uT\n  down Z       %10.3f uT\n", f.x,
              f.y, f.z);
  std::printf("  horizontal H %10.3f uT\n  total F      %10.3f uT\n", f.horizontal, f.total);
  std::printf("  inclination  %10.3f deg (positive down)\n", f.inclinationDeg);
  std::printf("  declination  %10.3f deg (positive east)\n", f.declinationDeg);
  return kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "wmm", "expected Earth field (WMM2025) for a place and date",
    "usage: magcal wmm --location LAT,LON[,ALT_M] [--date YYYY-MM-DD] [--json] [--wmm-file COF]\n"
    "  LAT, LON in degrees (WGS-84), ALT_M metres above the ellipsoid (default 0);\n"
    "  --date defaults to today (UTC); --wmm-file reads another WMM .COF file\n"
    "  (default: $MAGCAL_RESOURCES/wmm/WMM2025.COF, the build's resources/, else built in).",
    runWmm});

}  // namespace magcal::cli
