#include "core/io/json_text.h"

#include <algorithm>

#include "core/common/input_error.h"

namespace magcal::io {

nlohmann::json parseJsonText(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    const std::size_t byte = std::min<std::size_t>(e.byte, text.size());
    const long line = 1 + static_cast<long>(std::count(text.begin(), text.begin() + byte, '\n'));
    throw InputError(source, line, std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace magcal::io
