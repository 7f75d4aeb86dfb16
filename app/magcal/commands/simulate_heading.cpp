#include "app/magcal/commands/simulate_heading.h"

#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "app/magcal/command_registry.h"
#include "core/io/atomic_write.h"
#include "core/simulation/motion_family.h"
#include "core/simulation/turntable_scenario.h"
#include "core/simulation/walk_scenario.h"

namespace magcal::cli {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

constexpr const char* kFamilyPrefix = "family-";

const char* softIronName(sim::SoftIronKind k) {
  switch (k) {
    case sim::SoftIronKind::kLinear:
      return "linear soft iron";
    case sim::SoftIronKind::kSaturating:
      return "saturating soft-iron piece";
    case sim::SoftIronKind::kTemperatureDrift:
      return "linear soft iron drifting with temperature";
  }
  return "";
}

}  // namespace

std::vector<std::string> familyScenarioNames() {
  std::vector<std::string> names;
  for (const sim::FamilyMember& m : sim::motionFamily()) names.push_back(kFamilyPrefix + m.name);
  return names;
}

int simulateHeadingScenario(const Arguments& args, const std::string& scenario,
                            const std::string& dataPath, const std::string& truthPath) {
  const long seed = args.integer("--seed", 1);
  if (seed < 0) throw UsageError("option --seed must not be negative");
  sim::SensorNoise noise;
  noise.magNoise = args.number("--noise", 0.3);
  if (noise.magNoise < 0) throw UsageError("option --noise must not be negative");
  noise.fieldStrength = args.number("--field", 50.0);
  noise.dipDeg = args.number("--dip", 60.0);
  sim::HeadingScenario s;
  nlohmann::json settings;
  std::string disturbance =
      scenario == "walk-linear" ? "linear soft iron" : "saturating soft-iron piece";
  if (scenario.rfind(kFamilyPrefix, 0) == 0) {
    const sim::FamilyMember& member =
        sim::familyMember(scenario.substr(std::string(kFamilyPrefix).size()));
    const double duration = args.number("--duration", 600.0);
    if (duration < 20 || duration > 36000) throw UsageError("option --duration: 20 to 36000 s");
    const sim::FamilyScenario f =
        sim::simulateFamilyMember(member, std::uint64_t(seed), duration, 50.0, noise);
    s = f.scenario;
    noise.refHeadingNoiseDeg = f.draw.refNoiseDeg;
    disturbance = softIronName(member.softIron);
    const sim::FamilyDraw& d = f.draw;
    settings = {{"member", member.name},
                {"description", member.description},
                {"duration_s", duration},
                {"rate_hz", 50.0},
                {"speed_mps", d.speedMps},
                {"step_hz", d.stepHz},
                {"bounce_mps2", d.bounceMps2},
                {"surge_mps2", d.surgeMps2},
                {"sway_deg", d.swayDeg},
                {"sway_hz", d.swayHz},
                {"sway_m", d.swayM},
                {"temperature_rise_c", d.temperatureRiseC},
                {"mount_roll_deg", d.mountRollDeg},
                {"mount_pitch_deg", d.mountPitchDeg}};
  } else if (scenario == "turntable") {
    sim::TurntableOptions o;
    o.noise = noise;
    o.seed = std::uint64_t(seed);
    o.referenceLagS = args.number("--lag", o.referenceLagS);
    s = sim::simulateTurntable(o);
    settings = {{"step_deg", o.stepDeg}, {"dwell_s", o.dwellS}, {"tilts_deg", o.tiltsDeg}};
  } else {
    sim::WalkOptions o;
    o.noise = noise;
    o.seed = std::uint64_t(seed);
    o.durationS = args.number("--duration", o.durationS);
    if (o.durationS < 10 || o.durationS > 36000)
      throw UsageError("option --duration: 10 to 36000 s");
    o.referenceLagS = args.number("--lag", o.referenceLagS);
    if (scenario == "walk-linear") o.disturbance.kind = sim::HeadingDisturbance::Kind::kLinear;
    s = sim::simulateWalk(o);
    settings = {{"duration_s", o.durationS},       {"rate_hz", o.rateHz},
                {"speed_kmh", o.speedKmh},         {"turn_interval_s", o.turnIntervalS},
                {"step_acc_mps2", o.stepAcc},      {"step_hz", o.stepHz},
                {"acc_noise_mps2", noise.accNoise}};
  }
  io::writeFileAtomically(dataPath, [&](std::ostream& out) {
    out << "t,mag_x,mag_y,mag_z,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z,ref_heading_deg,"
           "true_heading_deg,true_roll_deg,true_pitch_deg\n"
        << std::setprecision(9);
    for (std::size_t i = 0; i < s.t.size(); ++i) {
      out << s.t[i];
      for (const auto* v : {&s.mag[i], &s.acc[i], &s.gyr[i]})
        out << ',' << v->x() << ',' << v->y() << ',' << v->z();
      out << ',' << s.refHeadingDeg[i] << ',' << s.trueHeadingDeg[i] << ',' << s.trueRollDeg[i]
          << ',' << s.truePitchDeg[i] << '\n';
    }
  });
  const Eigen::Matrix3d& w = s.calibration.softIron;
  const nlohmann::json truth = {
      {"scenario", scenario},
      {"seed", seed},
      {"samples", s.t.size()},
      {"reference_lag_s", s.referenceLagS},
      {"mag_noise_uT", noise.magNoise},
      {"ref_heading_noise_deg", noise.refHeadingNoiseDeg},
      {"field_strength_uT", noise.fieldStrength},
      {"dip_deg", noise.dipDeg},
      {"disturbance", disturbance},
      {"settings", settings},
      {"calibration",
       {{"hard_iron", vec(s.calibration.hardIron)},
        {"soft_iron",
         {{w(0, 0), w(0, 1), w(0, 2)}, {w(1, 0), w(1, 1), w(1, 2)}, {w(2, 0), w(2, 1), w(2, 2)}}},
        {"field_strength", s.calibration.fieldStrength},
        {"unit", s.calibration.unit}}}};
  io::writeFileAtomically(truthPath, truth.dump(2) + "\n");
  std::cerr << "magcal simulate: " << s.t.size() << " samples (" << scenario << ") -> " << dataPath
            << ", truth -> " << truthPath << "\n";
  return kOk;
}

}  // namespace magcal::cli
