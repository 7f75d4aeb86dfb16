// magcal attitude: run the robust attitude filter over a 9-axis recording and write one attitude
// row per input row.
#include <cmath>
#include <iomanip>
#include <iostream>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "core/heading/angles.h"
#include "core/heading/frames.h"
#include "core/heading/robust_attitude_filter.h"
#include "core/io/atomic_write.h"
#include "core/io/calibration_file.h"
#include "core/io/imu_csv.h"

namespace magcal::cli {
namespace {

heading::BodyFrame bodyFrameOption(const Arguments& args) {
  const std::string frame = args.value("--frame", "frd");
  if (frame == "frd") return heading::BodyFrame::kFrd;
  if (frame == "flu") return heading::BodyFrame::kFlu;
  throw UsageError("option --frame: expected frd (x forward, y right, z down) or flu (z up)");
}

heading::WorldFrame worldFrameOption(const Arguments& args) {
  const std::string world = args.value("--world", "ned");
  if (world == "ned") return heading::WorldFrame::kNed;
  if (world == "enu") return heading::WorldFrame::kEnu;
  throw UsageError("option --world: expected ned or enu");
}

std::vector<heading::ImuSample> toSamples(const io::ImuRecording& rec, const Eigen::Matrix3d& toFrd,
                                          const Calibration* calibration) {
  std::vector<heading::ImuSample> samples(rec.t.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    heading::ImuSample& s = samples[i];
    s.t = rec.t[i];
    s.gyr = toFrd * rec.gyr[i];
    s.acc = toFrd * rec.acc[i];
    if (rec.mag[i]) s.mag = toFrd * (calibration ? calibration->apply(*rec.mag[i]) : *rec.mag[i]);
  }
  return samples;
}

int runAttitude(const std::vector<std::string>& argv) {
  const Arguments args(argv, {"-o", "--output", "--frame", "--world", "--calibration"},
                       {"--offline"});
  args.requirePositional(1, "one INPUT.csv");
  const std::string input = args.positional()[0];
  const std::string output = args.value("-o").value_or(args.value("--output").value_or(""));
  if (output.empty()) throw UsageError("option -o OUT.csv is required");
  const heading::BodyFrame body = bodyFrameOption(args);
  const heading::WorldFrame world = worldFrameOption(args);

  std::optional<io::CalibrationFile> cal;
  if (auto path = args.value("--calibration")) cal = io::readCalibrationFile(*path);
  const io::ImuRecording rec = io::readImuCsv(input);
  const Eigen::Matrix3d toFrd = heading::bodyToFrd(body);
  const auto samples = toSamples(rec, toFrd, cal ? &cal->fit.calibration : nullptr);
  const bool offline = args.flag("--offline");
  const auto estimates =
      offline ? heading::estimateAttitudeOffline(samples) : heading::estimateAttitude(samples);

  // The filter's north is the field's; a calibration that knows the declination makes it true.
  const double declination = cal ? cal->expectedDeclinationDeg.value_or(0.0) : 0.0;
  const Eigen::Matrix3d toTrueNorth =
      Eigen::AngleAxisd(declination * heading::kRadPerDeg, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  const Eigen::Matrix3d nedToWorld = heading::worldToNed(world).transpose();
  std::size_t converged = 0;
  io::writeFileAtomically(output, [&](std::ostream& out) {
    out << "t,qw,qx,qy,qz,roll_deg,pitch_deg,heading_deg,gyr_bias_x,gyr_bias_y,gyr_bias_z,"
           "at_rest,acc_rejected,mag_rejected,converged\n"
        << std::setprecision(9);
    for (std::size_t i = 0; i < estimates.size(); ++i) {
      const heading::AttitudeEstimate& e = estimates[i];
      const Eigen::Matrix3d frdToNed = toTrueNorth * e.bodyToNed.toRotationMatrix();
      const Eigen::Quaterniond q(nedToWorld * frdToNed * toFrd.transpose());
      const heading::Tilt tilt = heading::tiltOf(Eigen::Quaterniond(frdToNed));
      const Eigen::Vector3d bias = toFrd.transpose() * e.gyroBias;
      converged += e.converged();
      out << rec.t[i] << ',' << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z() << ','
          << tilt.rollRad * heading::kDegPerRad << ',' << tilt.pitchRad * heading::kDegPerRad << ','
          << heading::headingDeg(Eigen::Quaterniond(frdToNed)) << ',' << bias.x() << ',' << bias.y()
          << ',' << bias.z() << ',' << int(e.atRest) << ',' << int(e.accRejected) << ','
          << int(e.magRejected) << ',' << int(e.converged()) << '\n';
    }
  });
  std::cerr << "magcal attitude: " << estimates.size() << " samples from " << input << " -> "
            << output << " (" << (offline ? "offline" : "real-time") << ", " << converged
            << " converged)\n";
  return kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "attitude", "attitude, heading and gyro bias from a 9-axis recording (robust filter)",
    "usage: magcal attitude INPUT.csv -o OUT.csv [--frame frd|flu] [--world ned|enu]\n"
    "                       [--calibration CAL.json] [--offline]\n"
    "  INPUT.csv: t (s), mag_x..mag_z, acc_x..acc_z (m/s^2), gyr_x..gyr_z (rad/s); empty or nan\n"
    "  field cells mean no field sample. --frame: the input's body axes (default frd).\n"
    "  OUT.csv, one row per input row: t, qw,qx,qy,qz (input body axes to --world, default ned),\n"
    "  roll_deg, pitch_deg, heading_deg (x forward/y right/z down against NED, heading clockwise\n"
    "  from north), gyr_bias_x..z (rad/s, input axes), at_rest, acc_rejected, mag_rejected,\n"
    "  converged (0 during the filter's start-up: do not trust those rows).\n"
    "  --calibration: the field is corrected first; its declination, if known, makes north true.\n"
    "  --offline: smoothing over the whole recording (no lag, converged from the first row).",
    runAttitude});

}  // namespace magcal::cli
