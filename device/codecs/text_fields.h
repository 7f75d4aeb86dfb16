#pragma once
// Strict parsing of comma-separated numeric fields for the text protocols: no locale, no spaces.
#include <charconv>
#include <cstddef>
#include <string_view>

namespace magcal::codec::text {

/// Parses exactly `count` comma-separated integers covering all of `s`.
template <typename T>
bool parseInts(std::string_view s, T* out, std::size_t count) {
  const char* p = s.data();
  const char* end = p + s.size();
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) {
      if (p == end || *p != ',') return false;
      ++p;
    }
    auto [next, ec] = std::from_chars(p, end, out[i]);
    if (ec != std::errc() || next == p) return false;
    p = next;
  }
  return p == end;
}

/// A plain decimal (optional sign, digits, optional fraction); rejects nan, inf and exponents.
inline bool parseDecimal(const char*& p, const char* end, double& out) {
  const char* q = p;
  if (q != end && (*q == '-' || *q == '+')) ++q;
  const char* digits = q;
  while (q != end && ((*q >= '0' && *q <= '9') || *q == '.')) ++q;
  if (q == digits) return false;
  const char* start = (*p == '+') ? p + 1 : p;
  auto [next, ec] = std::from_chars(start, q, out, std::chars_format::fixed);
  if (ec != std::errc() || next != q) return false;
  p = q;
  return true;
}

/// Parses exactly `count` comma-separated decimals covering all of `s`.
inline bool parseDecimals(std::string_view s, double* out, std::size_t count) {
  const char* p = s.data();
  const char* end = p + s.size();
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) {
      if (p == end || *p != ',') return false;
      ++p;
    }
    if (!parseDecimal(p, end, out[i])) return false;
  }
  return p == end;
}

}  // namespace magcal::codec::text
