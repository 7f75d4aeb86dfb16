#include "device/recording/recording_reader.h"

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/common/input_error.h"

namespace magcal::device {

RecordingReader::RecordingReader(const std::string& path) : path_(path) {
  file_ = std::fopen(path.c_str(), "rb");
  if (!file_)
    throw InputError(path, 0, std::string("cannot open recording: ") + std::strerror(errno));
  char magic[sizeof kRecordingMagic - 1];
  if (std::fread(magic, 1, sizeof magic, file_) != sizeof magic ||
      std::memcmp(magic, kRecordingMagic, sizeof magic) != 0) {
    std::fclose(file_);
    throw InputError(path, 1, "not a MagCal raw recording (missing 'MAGCALREC 1' header)");
  }
  std::string line;
  for (int c; (c = std::fgetc(file_)) != EOF && c != '\n';) line.push_back(static_cast<char>(c));
  try {
    auto header = nlohmann::json::parse(line);
    startedUtc_ = header.value("started_utc", "");
    for (const auto& p : header.at("ports"))
      ports_.push_back({p.at("name").get<std::string>(), p.value("protocol", "")});
  } catch (const nlohmann::json::exception& e) {
    std::fclose(file_);
    throw InputError(path, 2, std::string("recording header is not valid JSON: ") + e.what());
  }
  offset_ = std::ftell(file_);
}

RecordingReader::~RecordingReader() {
  if (file_) std::fclose(file_);
}

std::optional<Record> RecordingReader::next() {
  std::uint8_t head[kRecordHeaderSize];
  std::size_t got = std::fread(head, 1, sizeof head, file_);
  if (got == 0) return std::nullopt;
  auto where = [&] { return "record at byte " + std::to_string(offset_); };
  if (got < sizeof head) {
    truncated_ = got;
    return std::nullopt;
  }
  Record r;
  if (head[0] != 'C' && head[0] != 'E')
    throw InputError(path_, 0, where() + ": unknown record tag " + std::to_string(head[0]));
  r.kind = static_cast<Record::Kind>(head[0]);
  r.port = head[1];
  std::uint32_t length = 0;
  for (int i = 0; i < 4; ++i) length |= std::uint32_t(head[4 + i]) << (8 * i);
  std::uint64_t bits = 0;
  for (int i = 0; i < 8; ++i) bits |= std::uint64_t(head[8 + i]) << (8 * i);
  std::memcpy(&r.hostTime, &bits, sizeof bits);
  // Recorders before the origin clamp (recorder.cpp) could stamp a record of a second port up to
  // a few ms before the origin: such a record plays at the origin.
  if (r.hostTime < 0 && r.hostTime >= -kMaxEarlyRecordS) r.hostTime = 0;
  // Replay waits until hostTime / speed: a NaN, negative or absurd time would be undefined
  // behaviour when converted to a clock duration, or a wait of centuries.
  if (!(r.hostTime >= 0 && r.hostTime <= kMaxRecordHostTime))
    throw InputError(path_, 0,
                     where() + ": host time " + std::to_string(r.hostTime) +
                         " s is not between 0 and " + std::to_string(kMaxRecordHostTime) + " s");
  if (length > kMaxRecordLength)
    throw InputError(path_, 0,
                     where() + ": record length " + std::to_string(length) + " too large");
  if (r.port >= ports_.size())
    throw InputError(path_, 0,
                     where() + ": port index " + std::to_string(r.port) + " but the header lists " +
                         std::to_string(ports_.size()));
  r.bytes.resize(length);
  std::size_t body = std::fread(r.bytes.data(), 1, length, file_);
  if (body < length) {
    truncated_ = sizeof head + body;
    return std::nullopt;
  }
  offset_ += static_cast<long>(sizeof head + length);
  return r;
}

}  // namespace magcal::device
