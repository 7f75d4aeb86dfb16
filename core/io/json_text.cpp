#include "core/io/json_text.h"

#include <algorithm>

#include "core/common/input_error.h"

namespace magcal::io {
namespace {

long lineOfByte(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  return 1 + static_cast<long>(std::count(text.begin(), text.begin() + byte, '\n'));
}

}  // namespace

nlohmann::json parseJsonText(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, lineOfByte(text, e.byte), std::string("not valid JSON: ") + e.what());
  } catch (const nlohmann::json::out_of_range& e) {
    // A number too large even for a double (1e4426900707): nlohmann names the token, not where it
    // is, so the line is that of the token's first occurrence (found by the heading-model fuzzer).
    const std::string what = e.what();
    const auto open = what.find('\''), close = what.rfind('\'');
    long line = 0;
    if (open != std::string::npos && close > open) {
      const auto at = text.find(what.substr(open + 1, close - open - 1));
      if (at != std::string::npos) line = lineOfByte(text, at);
    }
    throw InputError(source, line, std::string("not valid JSON: ") + what);
  }
}

}  // namespace magcal::io
