#pragma once
// The workstation session: everything a technician needs to continue a calibration or export it
// again later: the accepted raw samples (with accelerometer), the heading recording, the fit and
// calibration (core/io calibration-file JSON, heading model included), device identities,
// operator, location, date and expected field. Versioned JSON; readers validate every key and
// throw magcal::InputError naming the file and the key, so a damaged file changes nothing.
// Qt-free (the report library, the magcal CLI and fuzz_session_json use it); ui/session_file.h
// adds the wizard's side.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/evaluation/heading_data.h"
#include "core/io/calibration_file.h"
#include "core/io/expected_field.h"

namespace magcal::io {

inline constexpr int kSessionFileVersion = 1;
inline constexpr char kSessionFormat[] = "magcal-session";

struct SessionDevice {
  std::string protocol, port;  ///< as chosen in the device panel ("simulated", a path, tcp://)
  int baud = 115200;
  std::string identity;  ///< what the device said about itself, if anything
  bool operator==(const SessionDevice& o) const {
    return protocol == o.protocol && port == o.port && baud == o.baud && identity == o.identity;
  }
};

/// One epoch of the heading network's training, as the report's loss chart draws it.
struct TrainingLossPoint {
  int epoch = 0;
  double train = 0;
  double validation = 0;  ///< on the early-stopping blocks; NaN when there were none
};

struct SessionFile {
  std::string createdUtc;  ///< ISO 8601
  std::string software = "magcal-workstation 0.1.0";
  std::string operatorName, location;
  std::string dateUtc;  ///< when the calibration was made (ISO 8601)
  ExpectedField expected;
  SessionDevice ahrs, reference;
  std::vector<Eigen::Vector3d> raw;  ///< accepted samples, uT
  std::vector<Eigen::Vector3d> acc;  ///< same length as raw; NaN where the AHRS gave none
  bool collectionForced = false;
  evaluation::HeadingRecording recording;
  std::optional<CalibrationFile> calibration;  ///< the fit, with the heading model if trained
  std::string chosenMethod;                    ///< heading correction chosen on validation
  bool validationPassed = false, validationOverridden = false;
  /// The heading network's loss per epoch ("training_loss"; absent in older sessions).
  std::vector<TrainingLossPoint> trainingLoss;
  /// The training's coverage warnings ("training_warnings"; absent in older sessions).
  std::vector<std::string> trainingWarnings;
};

[[nodiscard]] nlohmann::json toJson(const SessionFile& session);
/// Validates and converts; InputError(source, 0, "key 'raw_ut' row 4: ...") on anything wrong.
[[nodiscard]] SessionFile sessionFromJson(const nlohmann::json& json, const std::string& source);
/// The file's text as writeSessionFile writes it.
[[nodiscard]] std::string sessionFileText(const SessionFile& session);
/// Temporary file + rename: a failed save leaves the previous file as it was.
void writeSessionFile(const std::string& path, const SessionFile& session);
/// Reads and validates; JSON syntax errors name the line.
[[nodiscard]] SessionFile readSessionFile(const std::string& path);

}  // namespace magcal::io
