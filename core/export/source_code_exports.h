#pragma once
// Exports as source code: a C header for firmware and a MATLAB script in the (A, b, expmfs)
// convention of MATLAB's magcal. Both keep the file's own units and accept any W (det > 0).
#include <string>
#include <vector>

#include "core/io/calibration_file.h"

namespace magcal::exporting {

/// static const float <prefix>_hard_iron[3], <prefix>_soft_iron[3][3] (row-major W),
/// <PREFIX>_FIELD_STRENGTH and static inline <prefix>_apply(raw, calibrated); `prefix` must be a
/// C identifier (InputError otherwise). `comments` head the file.
[[nodiscard]] std::string cHeader(const io::CalibrationFile& file, const std::string& prefix,
                                  const std::vector<std::string>& comments);

/// MATLAB: C = (D - b) * A with samples as rows, so A = W' (transpose), b = hard iron as a row,
/// expmfs = field strength.
[[nodiscard]] std::string matlabScript(const io::CalibrationFile& file,
                                       const std::vector<std::string>& comments);

}  // namespace magcal::exporting
