#include "device/simulator/faults.h"

#include <cstdlib>
#include <sstream>

#include "core/common/input_error.h"

namespace magcal::sim {

bool FaultConfig::any() const {
  return flipPerByte > 0 || dropPerByte > 0 || duplicatePerByte > 0 || garbagePerSecond > 0 ||
         stallPerSecond > 0 || disconnectAfter > 0 || powerLossAtCommit;
}

namespace {

/// "0x12+0x1E" -> {0x12, 0x1E}; each a byte, decimal or 0x-hex.
std::vector<std::uint8_t> parseMids(const std::string& item, const std::string& text) {
  std::vector<std::uint8_t> mids;
  std::stringstream list(text);
  std::string one;
  while (std::getline(list, one, '+')) {
    char* end = nullptr;
    const long v = std::strtol(one.c_str(), &end, 0);
    if (one.empty() || *end != '\0' || v < 0 || v > 255)
      throw InputError("--faults", 0,
                       "'" + item + "': '" + one + "' is not a message id (0..255, e.g. 0x12)");
    mids.push_back(static_cast<std::uint8_t>(v));
  }
  if (mids.empty()) throw InputError("--faults", 0, "'" + item + "' lists no message id");
  return mids;
}

}  // namespace

FaultConfig parseFaults(const std::string& spec) {
  FaultConfig c;
  std::stringstream items(spec);
  std::string item;
  while (std::getline(items, item, ',')) {
    if (item.empty()) continue;
    if (item == "powerloss-commit") {
      c.powerLossAtCommit = true;
      continue;
    }
    auto eq = item.find('=');
    std::string key = item.substr(0, eq);
    if (eq == std::string::npos)
      throw InputError("--faults", 0, "'" + item + "' needs a value (e.g. " + key + "=0.001)");
    std::string text = item.substr(eq + 1);
    if (key == "refuse") {
      c.refusedXsensMids = parseMids(item, text);
      continue;
    }
    char* end = nullptr;
    double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || v < 0)
      throw InputError("--faults", 0, "'" + item + "': value is not a non-negative number");
    if (key == "flip")
      c.flipPerByte = v;
    else if (key == "drop")
      c.dropPerByte = v;
    else if (key == "dup")
      c.duplicatePerByte = v;
    else if (key == "garbage")
      c.garbagePerSecond = v;
    else if (key == "stall")
      c.stallPerSecond = v;
    else if (key == "stall-seconds")
      c.stallSeconds = v;
    else if (key == "disconnect")
      c.disconnectAfter = v;
    else
      throw InputError("--faults", 0,
                       "unknown fault '" + key +
                           "' (known: flip, drop, dup, garbage, stall, stall-seconds, disconnect, "
                           "powerloss-commit, refuse)");
    if ((key == "flip" || key == "drop" || key == "dup") && v > 1)
      throw InputError("--faults", 0, "'" + item + "': a per-byte probability must be <= 1");
  }
  return c;
}

void FaultInjector::apply(std::vector<std::uint8_t>& bytes, double dt) {
  if (!config_.any()) return;
  std::vector<std::uint8_t> out;
  out.reserve(bytes.size() + 8);
  for (std::uint8_t b : bytes) {
    if (chance(config_.dropPerByte)) {
      ++damaged_;
      continue;
    }
    if (chance(config_.flipPerByte)) {
      b ^= static_cast<std::uint8_t>(1u << (rng_() % 8));
      ++damaged_;
    }
    out.push_back(b);
    if (chance(config_.duplicatePerByte)) {
      out.push_back(b);
      ++damaged_;
    }
  }
  if (chance(config_.garbagePerSecond * dt)) {
    std::size_t n = 1 + rng_() % 64;
    for (std::size_t i = 0; i < n; ++i) out.push_back(static_cast<std::uint8_t>(rng_()));
    damaged_ += n;
  }
  bytes.swap(out);
}

bool FaultInjector::stallNow(double dt) { return chance(config_.stallPerSecond * dt); }

}  // namespace magcal::sim
