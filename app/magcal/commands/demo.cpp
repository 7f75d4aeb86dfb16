// magcal demo: a walk through calibration on simulated data, for ./magcal.sh demo until the
// workstation GUI exists.
#include <cstdio>
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "core/calibration/fit.h"
#include "core/geomag/wmm.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal::cli {
namespace {

void showCase(const char* title, sim::Scenario scenario, double outliers, bool robust) {
  sim::ScenarioOptions s;
  s.scenario = scenario;
  s.samples = 1000;
  s.noise = 0.5;
  s.seed = 7;
  s.outlierFraction = outliers;
  const auto data = sim::simulate(s);
  FitOptions options;
  options.robust = robust;
  options.expectedFieldStrength = s.fieldStrength;
  options.expectedDipDeg = s.dipDeg;
  std::printf("\n=== %s: %zu samples, noise %.1f uT%s ===\n", title, data.mag.size(), s.noise,
              outliers > 0 ? ", 5 % gross outliers" : "");
  try {
    const auto result = fitCalibration(data.mag, options);
    const auto& t = data.truth;
    const auto& c = result.calibration;
    std::printf("hard iron  truth %8.2f %8.2f %8.2f uT\n", t.hardIron.x(), t.hardIron.y(),
                t.hardIron.z());
    std::printf("           fit   %8.2f %8.2f %8.2f uT  (+-%.2f %.2f %.2f)\n", c.hardIron.x(),
                c.hardIron.y(), c.hardIron.z(), result.uncertainty.hardIron.x(),
                result.uncertainty.hardIron.y(), result.uncertainty.hardIron.z());
    std::printf("heading error due to the calibration: %.3f deg RMS\n",
                sim::headingErrorRmsDeg(c, data.model, s.fieldStrength, s.dipDeg));
    std::cout << result.report();
  } catch (const std::exception& e) {
    std::printf("fit refused: %s\n", e.what());
  }
}

int runDemo(const std::vector<std::string>& argv) {
  const Arguments args(argv, {}, {});
  args.requirePositional(0, "no arguments");
  std::cout << "MagCal Workstation " MAGCAL_VERSION
               ": command-line demo on simulated data (the GUI is not built yet).\n";
  const auto berlin = geomag::WorldMagneticModel::load().field(52.52, 13.40, 34.0, 2026.95);
  std::printf(
      "WMM2025, Berlin, December 2026: |B| %.2f uT, inclination %.2f deg, declination "
      "%.2f deg\n",
      berlin.total, berlin.inclinationDeg, berlin.declinationDeg);
  showCase("full tumble", sim::Scenario::Tumble, 0.0, false);
  showCase("hand-held, tilt <= 30 deg", sim::Scenario::Tilt30, 0.0, false);
  showCase("full tumble with disturbances, --robust", sim::Scenario::Tumble, 0.05, true);
  showCase("planar (vehicle)", sim::Scenario::Planar, 0.0, false);
  std::cout
      << "\nTry: magcal simulate --scenario tumble -o data.csv --truth truth.json &&\n"
         "     magcal fit data.csv -o cal.json && magcal apply cal.json data.csv -o out.csv\n";
  return kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{"demo", "calibration demo on simulated data (no GUI needed)",
                                "usage: magcal demo", runDemo});

}  // namespace magcal::cli
