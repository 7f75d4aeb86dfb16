#include "app/magcal/commands/heading_cli.h"

#include "core/evaluation/heading_csv.h"
#include "core/io/calibration_file.h"

namespace magcal::cli {

std::set<std::string> headingValueOptions(std::set<std::string> extra) {
  extra.insert({"--calibration", "--reference-column", "--frame", "--reference-frame", "--motion"});
  return extra;
}

HeadingInput loadHeadingInput(const Arguments& args) {
  HeadingInput in;
  in.inputPath = args.positional()[0];
  in.calibrationPath = args.required("--calibration");
  evaluation::HeadingCsvOptions csv;
  csv.referenceColumn = args.value("--reference-column", "ref_heading_deg");
  const std::string frame = args.value("--frame", "frd");
  if (frame == "frd")
    csv.body = heading::BodyFrame::kFrd;
  else if (frame == "flu")
    csv.body = heading::BodyFrame::kFlu;
  else
    throw UsageError("option --frame: expected frd (x forward, y right, z down) or flu (z up)");
  try {
    csv.referenceWorld = heading::parseWorldFrame(args.value("--reference-frame", "enu"));
  } catch (const std::invalid_argument&) {
    throw UsageError("option --reference-frame: expected enu, ned or nwu");
  }
  evaluation::HeadingDataOptions options;
  // Tilt source. "any" (default): the complementary and robust filters combined, no motion
  // assumed (evaluation::TiltSource::kCombined). The EKF
  // presets remain as options: a walker at the paper's 5 km/h, or a unit turned in place.
  const std::string motion = args.value("--motion", "any");
  if (motion == "walk" || motion == "handheld") {
    options.tiltSource = evaluation::TiltSource::kEkf;
    options.ekf = motion == "walk" ? heading::EkfOptions::walking() : heading::EkfOptions{};
    options.ekf.smooth = true;
  } else if (motion != "any") {
    throw UsageError("option --motion: expected any, walk or handheld");
  }
  // Calibration first: a bad calibration file is reported before a long read of the input.
  const io::CalibrationFile cal = io::readCalibrationFile(in.calibrationPath);
  in.calibrationHeadingModel = cal.headingModel;
  const evaluation::HeadingRecording rec = evaluation::readHeadingCsv(in.inputPath, csv);
  in.referenceName = rec.referenceName;
  // True heading when the calibration knows the declination (from the WMM at fit time).
  options.declinationDeg = cal.expectedDeclinationDeg.value_or(0.0);
  in.data = evaluation::prepareHeadingData(rec, cal.fit.calibration, options);
  return in;
}

}  // namespace magcal::cli
