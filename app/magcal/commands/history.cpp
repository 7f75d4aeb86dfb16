// magcal history: list, show, diff, drift and rollback of recorded calibrations (docs/history.md).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <regex>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/calibration_write.h"
#include "app/magcal/commands/history_cli_support.h"
#include "core/common/input_error.h"
#include "core/history/history_json.h"

namespace magcal::cli {
namespace {

using history::HistoryRecord;
using history::HistoryStore;

std::int64_t recordId(const std::string& text) {
  std::size_t used = 0;
  long long id = 0;
  try {
    id = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || id <= 0)
    throw UsageError("record id must be a positive integer, not '" + text + "'");
  return id;
}

HistoryRecord findRecord(HistoryStore& store, std::int64_t id) {
  auto record = withHistoryErrors([&] { return store.find(id); });
  if (!record)
    throw InputError("history database '" + store.name() + "'", 0,
                     "no record " + std::to_string(id));
  return *record;
}

std::string figure(const std::optional<double>& v, const char* format = "%.3f") {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, *v);
  return buf;
}

std::string deviceText(const history::DeviceIdentity& d) {
  if (d.serial.empty() && d.model.empty()) return "(no device)";
  return d.model + " " + d.serial;
}

int runList(HistoryStore& store, const Arguments& args) {
  const long limit = args.integer("--limit", 0);
  if (limit < 0) throw UsageError("--limit must be 0 (all) or positive");
  const auto records = withHistoryErrors(
      [&] { return store.list(args.value("--serial", ""), static_cast<std::size_t>(limit)); });
  if (args.flag("--json")) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& r : records) out.push_back(history::toJson(r, false));
    std::cout << out.dump(2) << "\n";
    return kOk;
  }
  std::printf("%6s  %-20s  %-8s  %-24s  %-12s  %-12s  %-7s  %9s  %7s  %s\n", "id", "recorded (UTC)",
              "kind", "device", "station", "operator", "verdict", "|b|", "|B|", "write-back");
  for (const auto& r : records) {
    const Calibration& cal = r.calibration.fit.calibration;
    std::printf("%6lld  %-20s  %-8s  %-24s  %-12s  %-12s  %-7s  %9.3f  %7.3f  %s\n",
                static_cast<long long>(r.id), r.recordedUtc.c_str(), r.kind.c_str(),
                deviceText(r.device).c_str(), r.station.c_str(), r.operatorName.c_str(),
                r.validation.pass ? "pass" : "fail", cal.hardIron.norm(), cal.fieldStrength,
                r.writeBack.c_str());
  }
  std::printf("%zu record(s) in %s\n", records.size(), store.name().c_str());
  return kOk;
}

int runShow(HistoryStore& store, const Arguments& args) {
  args.requirePositional(2, "show ID");
  const HistoryRecord r = findRecord(store, recordId(args.positional()[1]));
  if (args.flag("--json")) {
    std::cout << history::toJson(r, true).dump(2) << "\n";
    return kOk;
  }
  const Calibration& cal = r.calibration.fit.calibration;
  const auto& v = r.validation;
  std::printf("record %lld (%s) recorded %s at station '%s' by '%s'\n",
              static_cast<long long>(r.id), r.kind.c_str(), r.recordedUtc.c_str(),
              r.station.c_str(), r.operatorName.c_str());
  std::printf("device: model '%s' serial '%s' firmware '%s' protocol '%s'\n",
              r.device.model.c_str(), r.device.serial.c_str(), r.device.firmware.c_str(),
              r.device.protocol.c_str());
  if (r.rollbackOf) std::printf("rollback of record %lld\n", static_cast<long long>(*r.rollbackOf));
  std::printf("hard iron b: %.4f %.4f %.4f %s\n", cal.hardIron.x(), cal.hardIron.y(),
              cal.hardIron.z(), cal.unit.c_str());
  for (int i = 0; i < 3; ++i)
    std::printf("%s %.6f %.6f %.6f\n", i == 0 ? "soft iron W:" : "            ", cal.softIron(i, 0),
                cal.softIron(i, 1), cal.softIron(i, 2));
  std::printf("field strength |B|: %.4f %s\n", cal.fieldStrength, r.calibration.outputUnit.c_str());
  std::printf(
      "residual %.4f (%.2f %%), coverage %.2f, predicted heading error %.2f deg, "
      "heading RMS %s deg, max %s deg\n",
      v.residualRms, v.residualRmsPercent, v.coverageFraction, v.predictedHeadingErrorDeg,
      figure(v.headingRmsDeg, "%.2f").c_str(), figure(v.headingMaxDeg, "%.2f").c_str());
  std::printf("verdict: %s\n", v.pass ? "pass" : "fail");
  for (const auto& reason : v.reasons) std::printf("  - %s\n", reason.c_str());
  std::printf("write-back: %s\n", r.writeBack.c_str());
  if (!r.writeBackTrace.empty()) std::printf("%s\n", r.writeBackTrace.c_str());
  if (!r.report.empty()) std::printf("report:\n%s\n", r.report.c_str());
  return kOk;
}

int runDiff(HistoryStore& store, const Arguments& args) {
  args.requirePositional(3, "diff ID ID");
  const HistoryRecord a = findRecord(store, recordId(args.positional()[1]));
  const HistoryRecord b = findRecord(store, recordId(args.positional()[2]));
  const auto changes = history::diffRecords(a, b);
  if (args.flag("--json")) {
    std::cout << nlohmann::json{{"before", a.id},
                                {"after", b.id},
                                {"changes", history::toJson(changes)}}
                     .dump(2)
              << "\n";
    return kOk;
  }
  std::printf("record %lld (%s) -> record %lld (%s)\n", static_cast<long long>(a.id),
              a.recordedUtc.c_str(), static_cast<long long>(b.id), b.recordedUtc.c_str());
  if (a.device.serial != b.device.serial)
    std::printf("note: different devices ('%s' and '%s')\n", a.device.serial.c_str(),
                b.device.serial.c_str());
  std::printf("%-28s %12s %12s %12s\n", "parameter", "before", "after", "change");
  for (const auto& c : changes)
    std::printf("%-28s %12s %12s %12s\n", c.name.c_str(), figure(c.before, "%.5f").c_str(),
                figure(c.after, "%.5f").c_str(), figure(c.delta(), "%+.5f").c_str());
  return kOk;
}

int runDrift(HistoryStore& store, const Arguments& args) {
  const std::string serial = args.required("--serial");
  const auto drift = history::driftOf(withHistoryErrors([&] { return store.list(serial); }));
  if (args.flag("--json")) {
    std::cout << nlohmann::json{{"serial", serial}, {"points", history::toJson(drift)}}.dump(2)
              << "\n";
    return kOk;
  }
  std::printf("%6s  %-20s  %-8s  %27s  %9s  %8s  %9s  %9s  %s\n", "id", "recorded (UTC)", "kind",
              "hard iron b", "|b|", "|B|", "pred. deg", "RMS deg", "verdict");
  for (const auto& p : drift)
    std::printf("%6lld  %-20s  %-8s  %8.3f %8.3f %9.3f  %9.3f  %8.3f  %9.2f  %9s  %s\n",
                static_cast<long long>(p.id), p.recordedUtc.c_str(), p.kind.c_str(), p.hardIron.x(),
                p.hardIron.y(), p.hardIron.z(), p.hardIronNorm, p.fieldStrength,
                p.predictedHeadingErrorDeg, figure(p.headingRmsDeg, "%.2f").c_str(),
                p.pass ? "pass" : "fail");
  if (drift.size() >= 2)
    std::printf("hard iron moved %.3f, |B| changed %+.3f from record %lld to %lld\n",
                (drift.back().hardIron - drift.front().hardIron).norm(),
                drift.back().fieldStrength - drift.front().fieldStrength,
                static_cast<long long>(drift.front().id), static_cast<long long>(drift.back().id));
  if (drift.empty())
    std::printf("no records for serial '%s' in %s\n", serial.c_str(), store.name().c_str());
  return kOk;
}

// The identity the mahrs write-back reports in its first step, so the rollback record names the
// device actually written.
void takeWrittenIdentity(const device::WriteResult& result, history::DeviceIdentity& device) {
  static const std::regex info(R"(^device (.*) serial (.*) firmware (.*), protocol)");
  for (const auto& step : result.steps) {
    std::smatch m;
    if (std::regex_search(step, m, info)) {
      device.model = m[1];
      device.serial = m[2];
      device.firmware = m[3];
      return;
    }
  }
}

int runRollback(HistoryStore& store, const Arguments& args) {
  args.requirePositional(2, "rollback ID");
  const HistoryRecord original = findRecord(store, recordId(args.positional()[1]));
  DeviceWriteTarget target;
  target.port = args.required("--port");
  target.protocol = args.value("--protocol", original.device.protocol);
  if (target.protocol.empty())
    throw UsageError("record " + std::to_string(original.id) +
                     " names no device protocol: give --protocol motioncal|mahrs");
  target.baud = static_cast<int>(args.integer("--baud", 115200));
  target.answerTimeoutMs = static_cast<int>(args.integer("--timeout-ms", 1500));
  if (target.answerTimeoutMs <= 0) throw UsageError("--timeout-ms must be positive");
  const std::string source = "record " + std::to_string(original.id);
  checkWritable(target, original.calibration, source);
  if (!original.calibration.fit.verdict.pass) {
    std::cerr << "magcal history: refused: " << source
              << " did not pass validation, nothing was written to the device\n";
    return kFailure;
  }

  const device::WriteResult result = writeCalibrationToDevice(target, original.calibration);
  HistoryRecord rollback = original;
  rollback.kind = "rollback";
  rollback.recordedUtc.clear();
  rollback.rollbackOf = original.id;
  rollback.device.protocol = target.protocol;
  takeWrittenIdentity(result, rollback.device);
  rollback.operatorName = operatorName(args);
  rollback.station = stationName(args);
  rollback.report = "rollback of " + source + " to " + target.port;
  rollback.writeBack = result.ok() ? "verified"
                                   : std::string("failed: ") + device::failureName(result.failure) +
                                         ": " + result.reason;
  rollback.writeBackTrace.clear();
  for (const auto& step : result.steps)
    rollback.writeBackTrace += (rollback.writeBackTrace.empty() ? "" : "\n") + step;
  try {
    rollback.id = withHistoryErrors([&] { return store.add(rollback); });
  } catch (const std::exception&) {
    std::cerr << "magcal history: "
              << (result.ok() ? "the device was written and verified" : "the write-back failed")
              << ", but the rollback is not in the history:\n";
    throw;
  }

  if (args.flag("--json")) {
    std::cout << history::toJson(rollback, false).dump(2) << "\n";
  } else {
    for (const auto& step : result.steps) std::cout << "  " << step << "\n";
    if (!original.device.serial.empty() && !rollback.device.serial.empty() &&
        original.device.serial != rollback.device.serial)
      std::cout << "warning: " << source << " was for serial '" << original.device.serial
                << "', the device written reports '" << rollback.device.serial << "'\n";
    if (result.ok())
      std::cout << "calibration of " << source << " written to " << target.port
                << " and verified by read-back\n";
    std::cout << "recorded as record " << rollback.id << " in " << store.name() << "\n";
  }
  if (!result.ok()) {
    std::cerr << "magcal history: rollback failed (" << device::failureName(result.failure)
              << "): " << result.reason << "\n";
    return kFailure;
  }
  return kOk;
}

int runHistory(const std::vector<std::string>& argv) {
  const Arguments args(argv,
                       {"--db", "--serial", "--limit", "--port", "--protocol", "--baud",
                        "--timeout-ms", "--operator", "--station"},
                       {"--json"});
  if (args.positional().empty())
    throw UsageError("give a sub-command: list, show, diff, drift or rollback");
  const std::string sub = args.positional()[0];
  if (sub != "list" && sub != "show" && sub != "diff" && sub != "drift" && sub != "rollback")
    throw UsageError("unknown sub-command '" + sub + "'");
  if (sub == "list" || sub == "drift") args.requirePositional(1, sub + " (no further arguments)");
  // Reading never creates a database: a mistyped path is an error, not an empty history.
  HistoryStore store = openHistory(args.required("--db"), false);
  if (sub == "list") return runList(store, args);
  if (sub == "show") return runShow(store, args);
  if (sub == "diff") return runDiff(store, args);
  if (sub == "drift") return runDrift(store, args);
  return runRollback(store, args);
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "history", "list, compare, follow and roll back recorded calibrations",
    "usage: magcal history --db DB list [--serial S] [--limit N] [--json]\n"
    "       magcal history --db DB show ID [--json]\n"
    "       magcal history --db DB diff ID ID [--json]\n"
    "       magcal history --db DB drift --serial S [--json]\n"
    "       magcal history --db DB rollback ID --port PORT [--protocol motioncal|mahrs]\n"
    "                      [--baud N] [--timeout-ms MS] [--operator NAME] [--station NAME] "
    "[--json]\n"
    "  DB: a SQLite file (as made by 'magcal fit --history DB'), or a PostgreSQL database as a\n"
    "  postgresql:// URI or libpq keyword string ('host=db.example dbname=magcal user=station').\n"
    "  diff: hard iron, soft iron, |B|, residual, coverage and heading figures of two records.\n"
    "  drift: those figures of one device over time. rollback: writes the stored calibration\n"
    "  back (verified by read-back like write-cal; protocol from the record unless given) and\n"
    "  records the rollback as a new record.\n"
    "  Exit status: 0 done, 1 database unreachable or locked, or write-back failed, 2 no such\n"
    "  record or a corrupt / newer database, 64 usage.",
    runHistory});

}  // namespace magcal::cli
