#pragma once
// JSON parsing for files a user hands us: a syntax error becomes an InputError that names the
// file and the line (nlohmann reports a byte offset, which no editor shows).
#include <nlohmann/json.hpp>
#include <string>

namespace magcal::io {

/// Parses `text` read from `source`; throws InputError(source, line, "not valid JSON: ...").
[[nodiscard]] nlohmann::json parseJsonText(const std::string& text, const std::string& source);

}  // namespace magcal::io
