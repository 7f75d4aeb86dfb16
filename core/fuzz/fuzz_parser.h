#pragma once
// Shared driver of the file-parser fuzzers. A parser handed any bytes must either accept them or
// throw magcal::InputError with a message; any other exception (it reaches std::terminate), a
// crash, a sanitizer report, a hang (-timeout) or a huge allocation (-rss_limit_mb) is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/common/input_error.h"

namespace magcal::fuzz {

inline void check(bool ok) {
  if (!ok) std::abort();
}

/// Runs `parse(text)` on the input as text; an InputError must say something.
template <class Parse>
int parseOrRefuse(const std::uint8_t* data, std::size_t size, Parse&& parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse(text);
  } catch (const InputError& e) {
    check(std::string(e.what()).size() > e.source().size());
  }
  return 0;
}

}  // namespace magcal::fuzz
