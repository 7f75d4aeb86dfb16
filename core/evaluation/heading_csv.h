#pragma once
// Reads an AHRS + reference recording from CSV (the columns `magcal stream` writes):
//   t (s), mag_x,mag_y,mag_z, acc_x,acc_y,acc_z, optional gyr_x,gyr_y,gyr_z (rad/s), and the
//   reference: a heading column (default ref_heading_deg, deg clockwise from north) or a
//   quaternion ref_qw,ref_qx,ref_qy,ref_qz (body to ENU).
// Rows may carry only one of the two streams: a row whose field cells are empty (or nan) belongs
// to the reference only, a row without a reference value to the AHRS only.
#include <string>

#include "core/evaluation/heading_data.h"
#include "core/heading/frames.h"

namespace magcal::evaluation {

struct HeadingCsvOptions {
  std::string referenceColumn = "ref_heading_deg";
  /// Body axes of the file's vectors; FLU (z up) files are turned into FRD on reading.
  heading::BodyFrame body = heading::BodyFrame::kFrd;
  /// World frame of a reference quaternion (body to world).
  heading::WorldFrame referenceWorld = heading::WorldFrame::kEnu;
};

/// Throws magcal::InputError naming the file, line and column for anything missing or malformed,
/// including a reference column that is absent.
[[nodiscard]] HeadingRecording parseHeadingCsv(const std::string& text, const std::string& source,
                                               const HeadingCsvOptions& options = {});
[[nodiscard]] HeadingRecording readHeadingCsv(const std::string& path,
                                              const HeadingCsvOptions& options = {});

}  // namespace magcal::evaluation
