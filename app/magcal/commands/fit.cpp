// magcal fit: fit a calibration to a recording and write the calibration file.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/cli_support.h"
#include "app/magcal/commands/fit_gyro.h"
#include "app/magcal/commands/history_cli_support.h"
#include "core/calibration/fit.h"
#include "core/io/calibration_file.h"
#include "core/io/magnetometer_reader.h"
#include "core/io/sha256.h"
#include "core/io/table.h"

namespace magcal::cli {
namespace {

// Name of the known unit that a factor to uT is closest to, if it is within 25 %.
std::string likelyUnit(double microteslaPerUnit) {
  for (const char* unit : {"uT", "mG", "G", "nT"}) {
    const double f = *io::microteslaPerUnit(unit);
    if (std::abs(std::log(microteslaPerUnit / f)) < std::log(1.25)) return unit;
  }
  return "";
}

// Makes W (raw - b) come out in uT: W, R and their uncertainties scale by s; b stays in raw units.
void scaleOutput(FitResult& result, double s) {
  result.calibration.softIron *= s;
  result.calibration.fieldStrength *= s;
  result.uncertainty.softIron *= s;
  result.uncertainty.fieldStrength *= s;
  result.residualRms *= s;
  result.magnitudeSpreadAfter *= s;
}

// One history record for this fit: no device was involved, so the identity is what was given.
std::int64_t recordFit(history::HistoryStore& store, const Arguments& args,
                       const io::CalibrationFile& file, const std::string& report) {
  history::HistoryRecord record;
  record.kind = "fit";
  record.recordedUtc = file.provenance.createdUtc;
  record.station = stationName(args);
  record.operatorName = operatorName(args);
  record.device = {args.value("--device-model", ""), args.value("--device-serial", ""),
                   args.value("--device-firmware", ""), args.value("--device-protocol", "")};
  record.calibration = file;
  record.validation = history::validationOf(file.fit);
  record.report = report;
  return withHistoryErrors([&] { return store.add(record); });
}

int runFit(const std::vector<std::string>& argv) {
  const Arguments args(
      argv,
      {"--model", "--location", "--date", "-o", "--output", "--wmm-file", "--history", "--operator",
       "--station", "--device-model", "--device-serial", "--device-firmware", "--device-protocol"},
      {"--robust", "--no-robust", "--json"});
  args.requirePositional(1, "one INPUT file");
  const std::string input = args.positional()[0];
  const std::string output = args.value("-o").value_or(args.value("--output").value_or(""));
  if (output.empty()) throw UsageError("option -o CAL.json is required");
  FitOptions options;
  try {
    options.model = fitModelFromString(args.value("--model", "auto"));
  } catch (const std::invalid_argument&) {
    throw UsageError("option --model: expected auto, sphere, diag, full or keep");
  }
  if (args.flag("--robust") && args.flag("--no-robust"))
    throw UsageError("options --robust and --no-robust exclude each other");
  // Unset: robust when the residuals show heavy tails (core/calibration/robust_screen.h).
  if (args.flag("--robust")) options.robust = true;
  if (args.flag("--no-robust")) options.robust = false;
  const auto expected = expectedField(args);
  // Opened before the fit, so an unreachable database stops the run before any output.
  std::optional<history::HistoryStore> store;
  if (auto db = args.value("--history")) store.emplace(openHistory(*db, true));

  const std::string bytes = io::readTextFile(input);
  const auto data = io::parseMagnetometer(bytes, input);
  const auto toMicrotesla = io::microteslaPerUnit(data.unit);
  options.unit = data.unit;
  if (expected) {
    if (toMicrotesla) options.expectedFieldStrength = expected->field.total / *toMicrotesla;
    options.expectedDipDeg = expected->field.inclinationDeg;
  }
  bool accUsable = data.acc.size() == data.mag.size();
  for (const auto& a : data.acc) accUsable = accUsable && a.allFinite();
  if (accUsable) options.accelerometer = data.acc;
  const GyroColumns gyro = gyroColumnsOf(data);
  options.gyroscope = gyro.gyro;
  options.time = gyro.time;

  io::CalibrationFile file;
  file.fit = fitCalibration(data.mag, options);
  file.fit.calibration.unit = data.unit;
  file.robust = file.fit.rejection.robust;
  std::vector<std::string> notes;
  double scale = 1.0;  // input unit -> uT, folded into W and R
  if (toMicrotesla) {
    scale = *toMicrotesla;
    file.outputUnit = "uT";
  } else if (expected && file.fit.calibration.fieldStrength > 0) {
    // Unknown unit: the world magnetic model says how long the calibrated vector must be.
    scale = expected->field.total / file.fit.calibration.fieldStrength;
    file.outputUnit = "uT";
    const std::string guess = likelyUnit(scale);
    std::ostringstream note;
    note << "input unit unknown: scaled to uT by the WMM field (" << scale << " uT per input unit"
         << (guess.empty() ? ", raw counts?" : ", looks like " + guess) << ")";
    notes.push_back(note.str());
  } else {
    notes.push_back("input unit unknown and no --location: calibrated output is in input units");
  }
  if (expected) {
    file.expectedFieldStrength = expected->field.total;
    file.expectedInclinationDeg = expected->field.inclinationDeg;
    file.expectedDeclinationDeg = expected->field.declinationDeg;
    file.provenance.location = expected->location;
    file.provenance.date = expected->date;
    if (expected->dateOutsideModel)
      notes.push_back(expected->date + " is outside WMM2025's validity (2025 to 2030)");
  }
  if (!gyro.note.empty()) notes.push_back(gyro.note);
  for (const auto& n : notes) file.fit.verdict.warnings.push_back(n);
  const std::string report = file.fit.report();  // in input units, before the output scaling
  scaleOutput(file.fit, scale);
  file.provenance.inputFile = input;
  file.provenance.inputSha256 = io::sha256Hex(bytes);
  file.provenance.sampleCount = data.mag.size();
  file.provenance.createdUtc = io::utcNowIso8601();
  file.provenance.software = "magcal " MAGCAL_VERSION;
  io::writeCalibrationFile(output, file);
  std::optional<std::int64_t> recordId;
  try {
    if (store) recordId = recordFit(*store, args, file, report);
  } catch (const std::exception&) {
    std::cerr << "magcal fit: " << output << " was written but is not in the history:\n";
    throw;
  }

  if (args.flag("--json")) {
    std::cout << io::toJson(file).dump(2) << "\n";
  } else {
    std::cout << "input: " << input << " (" << io::toString(data.format) << ", " << data.mag.size()
              << " samples, unit " << data.unit << ")\n";
    if (expected)
      std::printf("expected field (WMM2025, %s): |B| %.2f uT, inclination %.2f deg\n",
                  expected->date.c_str(), expected->field.total, expected->field.inclinationDeg);
    std::cout << report;
    if (scale != 1.0)
      std::printf("Output in uT: W and R scaled by %.6g, field strength %.3f uT\n", scale,
                  file.fit.calibration.fieldStrength);
    std::cout << "output unit: " << file.outputUnit << "\nwrote " << output << "\n";
  }
  if (recordId)  // stderr under --json, so stdout stays one JSON document
    (args.flag("--json") ? std::cerr : std::cout)
        << "recorded as history record " << *recordId << " in " << store->name() << "\n";
  return file.fit.verdict.pass ? kOk : kFailure;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "fit", "fit a magnetometer calibration to a recording",
    "usage: magcal fit INPUT [--model auto|sphere|diag|full|keep] [--robust|--no-robust]\n"
    "                  [--location LAT,LON[,ALT_M]] [--date YYYY-MM-DD] -o CAL.json [--json]\n"
    "                  [--history DB [--device-serial S] [--device-model M]\n"
    "                   [--device-firmware F] [--device-protocol P] [--operator NAME]\n"
    "                   [--station NAME]]\n"
    "  INPUT: CSV with a header naming the field columns (mx,my,mz / mag_x,... / x,y,z /\n"
    "  \"Magnetometer X (uT)\" ...), Magneto's 'x y z' text, or a MotionCal Raw: log.\n"
    "  --location/--date: expected field from WMM2025 for the verdict, and to scale output\n"
    "  to uT when the input unit is unknown. --json prints the calibration file on stdout.\n"
    "  --robust / --no-robust: always / never the robust fit (default: when the residuals\n"
    "  show heavy tails). --model keep: only judge the current calibration.\n"
    "  --history DB: records the fit in a calibration history (a SQLite file, created if\n"
    "  missing, or a postgresql:// URI / libpq keyword string; see 'magcal help history').\n"
    "  Operator and station default to $MAGCAL_OPERATOR / $USER and $MAGCAL_STATION / host name.\n"
    "  Exit status: 0 verdict pass, 1 verdict fail (CAL.json still written), 2 bad input,\n"
    "  64 usage.",
    runFit});

}  // namespace magcal::cli
