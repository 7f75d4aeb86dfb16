#include "device/writeback/calibration_writer.h"

#include <chrono>
#include <cstdio>

#include "core/common/input_error.h"
#include "device/codecs/crc.h"
#include "device/codecs/mahrs.h"
#include "device/codecs/motioncal.h"

namespace magcal::device {
namespace mahrs = codec::mahrs;
namespace motioncal = codec::motioncal;

codec::motioncal::Calibration toMotionCal(const Calibration& c) {
  motioncal::Calibration m;
  m.hardIron = c.hardIron;
  m.softIron = 0.5 * (c.softIron + c.softIron.transpose());  // only the symmetric part travels
  m.fieldUt = c.fieldStrength;
  return m;
}

codec::mahrs::CalibrationImage toMahrsImage(const Calibration& c) {
  mahrs::CalibrationImage image;
  image.softIron = c.softIron;
  image.hardIron = c.hardIron;
  image.fieldStrengthUt = c.fieldStrength;
  return image;
}

namespace {

WriteResult fail(WriteResult r, WriteFailure f, const std::string& why) {
  r.failure = f;
  r.reason = why;
  return r;
}

bool vanished(StreamReader& s) { return s.stats().state == StreamState::Vanished; }

/// Sends one mahrs request and waits for its answer (an Ack/Nack naming it, or `answerType`).
class MahrsLink {
 public:
  MahrsLink(StreamReader& stream, int timeoutMs) : stream_(stream), timeoutMs_(timeoutMs) {}

  /// nullopt on failure, with failure_/why_ set.
  std::optional<mahrs::Body> request(const mahrs::Body& body, std::optional<mahrs::Type> answerType,
                                     const char* step) {
    const mahrs::Type type = mahrs::typeOf(body);
    const std::uint8_t seq = encoder_.nextSequence();
    std::vector<std::uint8_t> frame = encoder_(body);
    try {
      stream_.send(frame, timeoutMs_);
    } catch (const DisconnectedError& e) {
      return failed(WriteFailure::DeviceVanished, std::string(step) + ": " + e.what());
    } catch (const TransportError& e) {
      return failed(WriteFailure::LinkError, std::string(step) + ": " + e.what());
    }
    auto answer = stream_.waitForMessage(
        [&](const codec::Message& m) {
          auto* mm = std::get_if<mahrs::Message>(&m);
          if (!mm) return false;
          if (auto* a = std::get_if<mahrs::Ack>(&mm->body))
            return a->type == type && a->sequence == seq;
          if (auto* n = std::get_if<mahrs::Nack>(&mm->body))
            return n->type == type && n->sequence == seq;
          return answerType && mahrs::typeOf(mm->body) == *answerType;
        },
        timeoutMs_);
    if (!answer) {
      if (vanished(stream_))
        return failed(WriteFailure::DeviceVanished, std::string(step) + ": the device vanished (" +
                                                        stream_.stats().disconnectReason + ")");
      return failed(WriteFailure::NoAnswer,
                    std::string(step) + ": no answer within " + std::to_string(timeoutMs_) + " ms");
    }
    const auto& body2 = std::get<mahrs::Message>(*answer).body;
    if (auto* n = std::get_if<mahrs::Nack>(&body2))
      return failed(WriteFailure::Rejected, std::string(step) + ": device answered Nack " +
                                                std::to_string(static_cast<int>(n->code)) + " (" +
                                                mahrs::errorText(n->code) + ")" +
                                                (n->reason.empty() ? "" : ": " + n->reason));
    return body2;
  }

  WriteFailure failure = WriteFailure::None;
  std::string why;

 private:
  std::nullopt_t failed(WriteFailure f, std::string text) {
    failure = f;
    why = std::move(text);
    return std::nullopt;
  }
  StreamReader& stream_;
  int timeoutMs_;
  mahrs::Encoder encoder_;
};

std::optional<std::vector<std::uint8_t>> readSlot(MahrsLink& link, std::uint32_t transaction,
                                                  mahrs::Slot slot, std::uint32_t size,
                                                  std::size_t chunk, const char* step) {
  std::vector<std::uint8_t> bytes;
  while (bytes.size() < size) {
    mahrs::CalRead r;
    r.transaction = transaction;
    r.slot = slot;
    r.offset = static_cast<std::uint32_t>(bytes.size());
    r.length = static_cast<std::uint16_t>(std::min<std::size_t>(chunk, size - bytes.size()));
    auto answer = link.request(r, mahrs::Type::CalData, step);
    if (!answer) return std::nullopt;
    auto* d = std::get_if<mahrs::CalData>(&*answer);
    if (!d || d->offset != r.offset || d->data.size() != r.length) {
      link.failure = WriteFailure::ReadBackMismatch;
      link.why = std::string(step) + ": device sent the wrong chunk for offset " +
                 std::to_string(r.offset);
      return std::nullopt;
    }
    bytes.insert(bytes.end(), d->data.begin(), d->data.end());
  }
  return bytes;
}

}  // namespace

WriteResult writeMahrs(StreamReader& stream, const mahrs::CalibrationImage& image,
                       const WriteOptions& options) {
  WriteResult r;
  if (!options.validationPassed)
    return fail(r, WriteFailure::NotValidated,
                "refused: the calibration has not passed validation, nothing was sent");
  MahrsLink link(stream, options.answerTimeoutMs);
  auto failed = [&](WriteResult res) { return fail(std::move(res), link.failure, link.why); };

  auto infoBody = link.request(mahrs::InfoRequest{}, mahrs::Type::Info, "device info");
  if (!infoBody) return failed(r);
  auto info = std::get<mahrs::DeviceInfo>(*infoBody);
  r.steps.push_back("device " + info.model + " serial " + info.serial + " firmware " +
                    info.firmware + ", protocol " + std::to_string(info.protocolVersion));
  const std::vector<std::uint8_t> bytes = mahrs::encodeImage(image);
  if (bytes.size() > info.maxImageSize)
    return fail(r, WriteFailure::Rejected,
                "image of " + std::to_string(bytes.size()) +
                    " bytes exceeds the device's maximum of " + std::to_string(info.maxImageSize));
  const std::uint32_t crc = codec::crc32(bytes.data(), bytes.size());
  const std::size_t chunk =
      std::max<std::size_t>(1, std::min<std::size_t>(info.maxChunk, mahrs::kMaxChunk));

  auto before =
      link.request(mahrs::CalStatusRequest{}, mahrs::Type::CalStatus, "status before write");
  if (!before) return failed(r);
  const auto oldStatus = std::get<mahrs::CalStatus>(*before);

  auto transaction = static_cast<std::uint32_t>(
                         std::chrono::steady_clock::now().time_since_epoch().count() % 0x7FFFFFFF) |
                     1u;
  if (!link.request(mahrs::CalBegin{transaction, static_cast<std::uint32_t>(bytes.size()), crc},
                    std::nullopt, "begin transaction"))
    return failed(r);
  for (const auto& w : mahrs::chunkImage(transaction, bytes, chunk))
    if (!link.request(w, std::nullopt, "write staging")) return failed(r);
  char text[160];
  std::snprintf(text, sizeof text, "staged %zu bytes in transaction %u, CRC-32 %08X", bytes.size(),
                transaction, crc);
  r.steps.push_back(text);

  auto staged = readSlot(link, transaction, mahrs::Slot::Staging,
                         static_cast<std::uint32_t>(bytes.size()), chunk, "read back staging");
  if (!staged) return failed(r);
  if (*staged != bytes) {
    (void)link.request(mahrs::CalAbort{transaction}, std::nullopt, "abort");
    return fail(
        r, WriteFailure::ReadBackMismatch,
        "read back staging: the staged bytes differ from what was sent; transaction aborted, "
        "the active calibration is unchanged");
  }
  auto mid = link.request(mahrs::CalStatusRequest{}, mahrs::Type::CalStatus, "staging status");
  if (!mid) return failed(r);
  const auto st = std::get<mahrs::CalStatus>(*mid);
  if (st.stagingCrc != crc || st.stagingWritten != bytes.size()) {
    (void)link.request(mahrs::CalAbort{transaction}, std::nullopt, "abort");
    std::snprintf(
        text, sizeof text,
        "staging status: device reports CRC %08X over %u bytes, expected %08X over %zu; aborted",
        st.stagingCrc, st.stagingWritten, crc, bytes.size());
    return fail(r, WriteFailure::ReadBackMismatch, text);
  }
  r.steps.push_back("staging read back and CRC compared: equal");

  if (!link.request(mahrs::CalCommit{transaction, crc}, std::nullopt, "commit")) return failed(r);
  auto after =
      link.request(mahrs::CalStatusRequest{}, mahrs::Type::CalStatus, "status after commit");
  if (!after) return failed(r);
  const auto newStatus = std::get<mahrs::CalStatus>(*after);
  if (newStatus.activeCrc != crc || newStatus.activeSize != bytes.size())
    return fail(
        r, WriteFailure::ReadBackMismatch,
        "after commit the active slot does not hold the written image (CRC or size differ)");
  if (newStatus.activeGeneration != oldStatus.activeGeneration + 1)
    return fail(r, WriteFailure::ReadBackMismatch,
                "after commit the active generation is " +
                    std::to_string(newStatus.activeGeneration) + ", expected " +
                    std::to_string(oldStatus.activeGeneration + 1));
  auto active =
      readSlot(link, 0, mahrs::Slot::Active, newStatus.activeSize, chunk, "read back active");
  if (!active) return failed(r);
  if (*active != bytes)
    return fail(r, WriteFailure::ReadBackMismatch,
                "read back active: bytes differ from what was sent");
  r.generation = newStatus.activeGeneration;
  r.steps.push_back("committed; active generation " + std::to_string(r.generation) +
                    ", active slot read back and equal");
  return r;
}

std::optional<mahrs::CalibrationImage> readActiveMahrs(StreamReader& stream, int timeoutMs,
                                                       std::string& why,
                                                       std::uint32_t* generation) {
  MahrsLink link(stream, timeoutMs);
  auto status = link.request(mahrs::CalStatusRequest{}, mahrs::Type::CalStatus, "status");
  if (!status) {
    why = link.why;
    return std::nullopt;
  }
  auto st = std::get<mahrs::CalStatus>(*status);
  if (generation) *generation = st.activeGeneration;
  if (st.activeSize == 0) {
    why = "the device holds no calibration (factory state)";
    return std::nullopt;
  }
  auto bytes =
      readSlot(link, 0, mahrs::Slot::Active, st.activeSize, mahrs::kMaxChunk, "read active");
  if (!bytes) {
    why = link.why;
    return std::nullopt;
  }
  try {
    return mahrs::decodeImage(bytes->data(), bytes->size());
  } catch (const InputError& e) {
    why = e.what();
    return std::nullopt;
  }
}

WriteResult writeMotionCal(StreamReader& stream, const motioncal::Calibration& calibration,
                           const WriteOptions& options) {
  WriteResult r;
  if (!options.validationPassed)
    return fail(r, WriteFailure::NotValidated,
                "refused: the calibration has not passed validation, nothing was sent");
  const auto packet = motioncal::encodeCalPacket(calibration);
  std::string lastProblem;
  for (int attempt = 1; attempt <= std::max(1, options.attempts); ++attempt) {
    (void)stream.takeMessages();  // echoes printed before this packet prove nothing
    try {
      stream.send(std::vector<std::uint8_t>(packet.begin(), packet.end()), options.answerTimeoutMs);
    } catch (const DisconnectedError& e) {
      return fail(r, WriteFailure::DeviceVanished, std::string("send packet: ") + e.what());
    } catch (const TransportError& e) {
      return fail(r, WriteFailure::LinkError, std::string("send packet: ") + e.what());
    }
    r.steps.push_back("sent the 68-byte calibration packet (attempt " + std::to_string(attempt) +
                      ")");
    std::optional<motioncal::Cal1Echo> cal1;
    std::optional<motioncal::Cal2Echo> cal2;
    auto deadline =
        std::chrono::steady_clock::now() + std::chrono::milliseconds(options.answerTimeoutMs);
    while ((!cal1 || !cal2) && std::chrono::steady_clock::now() < deadline) {
      int left = static_cast<int>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                      deadline - std::chrono::steady_clock::now())
                                      .count());
      auto m = stream.waitForMessage(
          [](const codec::Message& msg) {
            auto* mc = std::get_if<motioncal::Message>(&msg);
            return mc && (std::holds_alternative<motioncal::Cal1Echo>(mc->body) ||
                          std::holds_alternative<motioncal::Cal2Echo>(mc->body));
          },
          std::max(1, left));
      if (!m) break;
      const auto& body = std::get<motioncal::Message>(*m).body;
      if (auto* c1 = std::get_if<motioncal::Cal1Echo>(&body)) cal1 = *c1;
      if (auto* c2 = std::get_if<motioncal::Cal2Echo>(&body)) cal2 = *c2;
    }
    if (vanished(stream))
      return fail(r, WriteFailure::DeviceVanished,
                  "waiting for the Cal1:/Cal2: echo: the device vanished (" +
                      stream.stats().disconnectReason + ")");
    if (!cal1 || !cal2) {
      lastProblem = std::string("no ") + (!cal1 ? "Cal1:" : "Cal2:") + " echo within " +
                    std::to_string(options.answerTimeoutMs) + " ms";
      continue;
    }
    auto check = motioncal::compareEcho(calibration, *cal1, *cal2);
    if (check.matches) {
      r.steps.push_back(std::string("Cal1:/Cal2: echo matches the packet") +
                        (check.motionCalStrict ? "" : " (within print resolution only)"));
      return r;
    }
    lastProblem = "echo differs: ";
    for (std::size_t i = 0; i < check.problems.size(); ++i)
      lastProblem += (i ? "; " : "") + check.problems[i];
  }
  return fail(
      r, lastProblem.rfind("no ", 0) == 0 ? WriteFailure::NoAnswer : WriteFailure::EchoMismatch,
      "after " + std::to_string(std::max(1, options.attempts)) + " attempts: " + lastProblem);
}

}  // namespace magcal::device
