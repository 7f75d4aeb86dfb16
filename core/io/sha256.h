#pragma once
// SHA-256 of input files, recorded in calibration files so a result can be traced to its data.
#include <string>

namespace magcal::io {

/// Lower-case hex digest of `data` (OpenSSL libcrypto).
std::string sha256Hex(const std::string& data);

}  // namespace magcal::io
