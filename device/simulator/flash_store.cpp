#include "device/simulator/flash_store.h"

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/input_error.h"

namespace magcal::sim {
namespace {

std::string toHex(const std::vector<std::uint8_t>& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string out;
  for (auto b : bytes) {
    out.push_back(digits[b >> 4]);
    out.push_back(digits[b & 15]);
  }
  return out;
}

std::vector<std::uint8_t> fromHex(const std::string& text, const std::string& where) {
  if (text.size() % 2) throw InputError(where, 0, "odd number of hex digits");
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < text.size(); i += 2) {
    auto nibble = [&](char c) {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      throw InputError(where, 0, "not a hex digit: '" + std::string(1, c) + "'");
    };
    out.push_back(static_cast<std::uint8_t>(nibble(text[i]) * 16 + nibble(text[i + 1])));
  }
  return out;
}

nlohmann::json slotJson(const FlashSlot& s) {
  return {{"generation", s.generation}, {"image", toHex(s.image)}};
}

}  // namespace

FlashStore::FlashStore(std::string path) : path_(std::move(path)) {
  if (path_.empty()) return;
  std::ifstream in(path_);
  if (!in) return;  // first boot: factory state
  std::stringstream text;
  text << in.rdbuf();
  try {
    auto j = nlohmann::json::parse(text.str());
    state_.active.generation = j.at("active").at("generation").get<std::uint32_t>();
    state_.active.image = fromHex(j.at("active").at("image").get<std::string>(), path_);
    state_.staging.generation = j.at("staging").at("generation").get<std::uint32_t>();
    state_.staging.image = fromHex(j.at("staging").at("image").get<std::string>(), path_);
    state_.motionCalPacket = fromHex(j.value("motioncal", std::string()), path_);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path_, 0, std::string("flash file is corrupt: ") + e.what());
  }
}

void FlashStore::save(const FlashState& state, bool tornWrite) {
  if (path_.empty()) return;
  nlohmann::json j;
  j["format"] = "magcal-sim flash 1";
  j["active"] = slotJson(state.active);
  j["staging"] = slotJson(state.staging);
  j["motioncal"] = toHex(state.motionCalPacket);
  std::string text = j.dump(1) + "\n";
  std::string tmp = path_ + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << (tornWrite ? text.substr(0, text.size() / 2) : text);
    out.flush();
    if (!out) throw InputError(tmp, 0, "cannot write the flash file");
  }
  if (tornWrite) return;  // the power went before the rename
  if (std::rename(tmp.c_str(), path_.c_str()) != 0)
    throw InputError(path_, 0, "cannot replace the flash file");
}

void FlashStore::writeStaging(FlashSlot staging) {
  FlashState next = state_;
  next.staging = std::move(staging);
  save(next);
  state_ = std::move(next);
}

void FlashStore::commit(bool powerLoss) {
  FlashState next = state_;
  next.active.generation = state_.active.generation + 1;
  next.active.image = state_.staging.image;
  next.staging = FlashSlot{};
  save(next, powerLoss);
  if (!powerLoss) state_ = std::move(next);
}

void FlashStore::writeMotionCal(const std::vector<std::uint8_t>& packet) {
  FlashState next = state_;
  next.motionCalPacket = packet;
  save(next);
  state_ = std::move(next);
}

}  // namespace magcal::sim
