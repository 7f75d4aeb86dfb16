// magcal simulate: a simulated recording from a known error model, with the truth beside it.
// Scenarios are a table (name -> function), so new motions join with one entry.
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/simulate_heading.h"
#include "core/io/atomic_write.h"
#include "core/io/magnetometer_reader.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal::cli {
namespace {

using nlohmann::json;

struct SimulateRequest {
  const Arguments& args;
  std::string scenario, dataPath, truthPath;
};

json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
json mat(const Eigen::Matrix3d& m) {
  return {{m(0, 0), m(0, 1), m(0, 2)}, {m(1, 0), m(1, 1), m(1, 2)}, {m(2, 0), m(2, 1), m(2, 2)}};
}

// tumble / tilt30 / planar: calibration sessions (core/simulation/calibration_scenario.h).
int simulateCalibration(const SimulateRequest& request) {
  const Arguments& args = request.args;
  sim::ScenarioOptions options;
  options.scenario = sim::scenarioFromString(request.scenario);
  const long samples = args.integer("--samples", 1000);
  if (samples < 1 || samples > 100000000) throw UsageError("option --samples: 1 to 1e8");
  options.samples = static_cast<std::size_t>(samples);
  options.noise = args.number("--noise", 0.5);
  if (options.noise < 0) throw UsageError("option --noise must not be negative");
  options.seed = static_cast<unsigned>(args.integer("--seed", 1));
  options.outlierFraction = args.number("--outliers", 0.0);
  if (options.outlierFraction < 0 || options.outlierFraction > 0.5)
    throw UsageError("option --outliers: a fraction 0 to 0.5");
  options.fieldStrength = args.number("--field", 50.0);
  options.dipDeg = args.number("--dip", 60.0);
  options.maxTiltDeg = args.number("--max-tilt", 30.0);
  options.unit = args.value("--unit", "uT");
  if (options.unit == "counts") {
    options.unitsPerMicrotesla = args.number("--counts-per-ut", 6.7);
  } else if (const auto f = io::microteslaPerUnit(options.unit)) {
    options.unitsPerMicrotesla = 1.0 / *f;
  } else {
    throw UsageError("option --unit: expected uT, mG, G, nT or counts");
  }
  const auto data = sim::simulate(options);

  // Counts have no physical name the reader could find, so the header says "raw".
  const std::string unitTag = options.unit == "counts" ? "raw" : options.unit;
  io::writeFileAtomically(request.dataPath, [&](std::ostream& out) {
    out << "sample,mx (" << unitTag << "),my (" << unitTag << "),mz (" << unitTag
        << "),acc_x (m/s^2),acc_y (m/s^2),acc_z (m/s^2),heading_deg,outlier\n"
        << std::setprecision(10);
    for (std::size_t i = 0; i < data.mag.size(); ++i) {
      const auto& m = data.mag[i];
      const auto& a = data.accelerometer[i];
      out << i << ',' << m.x() << ',' << m.y() << ',' << m.z() << ',' << a.x() << ',' << a.y()
          << ',' << a.z() << ',' << data.headingDeg[i] << ',' << int(data.outlier[i]) << '\n';
    }
  });
  const auto& model = data.model;
  const json truth = {{"scenario", request.scenario},
                      {"samples", options.samples},
                      {"noise_uT", options.noise},
                      {"seed", options.seed},
                      {"unit", options.unit},
                      {"units_per_uT", options.unitsPerMicrotesla},
                      {"field_strength_uT", options.fieldStrength},
                      {"dip_deg", options.dipDeg},
                      {"max_tilt_deg", options.maxTiltDeg},
                      {"outlier_fraction", options.outlierFraction},
                      {"calibration",
                       {{"hard_iron", vec(data.truth.hardIron)},
                        {"soft_iron", mat(data.truth.softIron)},
                        {"field_strength", data.truth.fieldStrength},
                        {"unit", data.truth.unit}}},
                      {"error_model",
                       {{"misalignment_rad", vec(model.misalignment)},
                        {"alpha_rad", model.alpha},
                        {"beta_rad", model.beta},
                        {"gamma_rad", model.gamma},
                        {"scale", vec(model.scale)},
                        {"soft_iron", mat(model.softIron)},
                        {"zero_bias", vec(model.zeroBias)},
                        {"hard_iron_field", vec(model.hardIronField)},
                        {"noise_sigma", model.noiseSigma}}}};
  // Written after the data, so a failure cannot leave a truth without its data.
  io::writeFileAtomically(request.truthPath, truth.dump(2) + "\n");
  std::cerr << "magcal simulate: " << data.mag.size() << " samples (" << request.scenario << ") -> "
            << request.dataPath << ", truth -> " << request.truthPath << "\n";
  return kOk;
}

int simulateHeading(const SimulateRequest& r) {
  return simulateHeadingScenario(r.args, r.scenario, r.dataPath, r.truthPath);
}

const std::map<std::string, std::function<int(const SimulateRequest&)>>& scenarios() {
  static const std::map<std::string, std::function<int(const SimulateRequest&)>> table = [] {
    std::map<std::string, std::function<int(const SimulateRequest&)>> t = {
        {"tumble", simulateCalibration},
        {"tilt30", simulateCalibration},
        {"planar", simulateCalibration},
        {"walk", simulateHeading},  // heading scenarios: simulate_heading.cpp
        {"walk-linear", simulateHeading},
        {"turntable", simulateHeading},
    };
    for (const std::string& name : familyScenarioNames()) t[name] = simulateHeading;
    return t;
  }();
  return table;
}

// Options of every scenario; a scenario ignores those it has no use for.
const std::set<std::string> kValueOptions = {
    "--scenario", "--samples", "--noise",    "--seed",     "--outliers",
    "--field",    "--dip",     "--max-tilt", "--unit",     "--counts-per-ut",
    "-o",         "--output",  "--truth",    "--duration", "--lag"};

int runSimulate(const std::vector<std::string>& argv) {
  const Arguments args(argv, kValueOptions, {});
  args.requirePositional(0, "no positional arguments");
  const std::string scenario = args.required("--scenario");
  const auto it = scenarios().find(scenario);
  if (it == scenarios().end()) {
    std::string names;
    for (const auto& [name, run] : scenarios()) names += (names.empty() ? "" : ", ") + name;
    throw UsageError("option --scenario: unknown '" + scenario + "' (one of " + names + ")");
  }
  const std::string data = args.value("-o").value_or(args.value("--output").value_or(""));
  if (data.empty()) throw UsageError("option -o DATA.csv is required");
  return it->second({args, scenario, data, args.required("--truth")});
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "simulate", "simulated recording from a known error model, truth beside it",
    "usage: magcal simulate --scenario tumble|tilt30|planar|walk|walk-linear|turntable\n"
    "                       [--samples N] [--noise UT]\n"
    "                       [--seed S] -o DATA.csv --truth TRUTH.json\n"
    "  more: [--outliers FRACTION] [--unit uT|mG|G|nT|counts] [--counts-per-ut K]\n"
    "        [--field UT] [--dip DEG] [--max-tilt DEG]\n"
    "  DATA.csv: sample, mx,my,mz (unit in the header), acc_x..z, heading_deg, outlier.\n"
    "  walk, walk-linear, turntable: [--duration S] [--lag S]; DATA.csv has t, mag_x..z,\n"
    "  acc_x..z, gyr_x..z, ref_heading_deg and the true heading, roll and pitch.\n"
    "  family-<member> (spot-turns, walk-turns, brisk, slow-stops, hand-sway, mixed-linear,\n"
    "  warming, slow-turns-strong, vehicle): [--duration S]; motion drawn from the seed.",
    runSimulate});

}  // namespace magcal::cli
