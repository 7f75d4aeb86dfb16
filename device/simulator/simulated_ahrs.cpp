#include "device/simulator/simulated_ahrs.h"

#include <cmath>

#include "core/common/input_error.h"
#include "device/codecs/crc.h"

namespace magcal::sim {
namespace mahrs = codec::mahrs;
namespace motioncal = codec::motioncal;

namespace {
Eigen::Vector3f narrow(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}
Eigen::Vector3d widen(const Eigen::Vector3f& v) {
  return {static_cast<double>(v.x()), static_cast<double>(v.y()), static_cast<double>(v.z())};
}
}  // namespace

AhrsProtocol parseAhrsProtocol(const std::string& name) {
  if (name == "mahrs") return AhrsProtocol::Mahrs;
  if (name == "motioncal") return AhrsProtocol::MotionCal;
  throw InputError("--ahrs", 0, "unknown AHRS protocol '" + name + "' (known: mahrs, motioncal)");
}

SimulatedAhrs::SimulatedAhrs(const AhrsConfig& config)
    : config_(config),
      motion_(config.scenario, config.seed),
      physics_(typicalAhrsErrors(config.seed, config.scenario == Scenario::StaticSoftIron),
               EarthField{}, config.seed + 101),
      flash_(config.flashPath),
      decoder_(codec::makeDecoder(config.protocol == AhrsProtocol::Mahrs ? "mahrs" : "motioncal")) {
  decoder_->setMessageHandler([this](const codec::Message& m) {
    if (auto* mm = std::get_if<mahrs::Message>(&m)) {
      auto answer = handleMahrs(*mm);
      pendingAnswers_.insert(pendingAnswers_.end(), answer.begin(), answer.end());
    } else if (auto* mc = std::get_if<motioncal::Message>(&m)) {
      if (auto* packet = std::get_if<motioncal::CalPacket>(&mc->body)) {
        auto bytes = motioncal::encodeCalPacket(packet->calibration);
        flash_.writeMotionCal(std::vector<std::uint8_t>(bytes.begin(), bytes.end()));
        // Like NXPMotionSense: echo the stored calibration straight after receiving it.
        auto echo = motionCalEchoes();
        pendingAnswers_.insert(pendingAnswers_.end(), echo.begin(), echo.end());
        linesSinceEcho_ = 0;
      }
    }
  });
}

std::string SimulatedAhrs::protocol() const {
  return config_.protocol == AhrsProtocol::Mahrs ? "mahrs" : "motioncal";
}

std::vector<std::uint8_t> SimulatedAhrs::tick(double t) {
  if (poweredOff_) return {};
  AhrsReading r = physics_.ahrs(motion_.at(t));
  r.temperatureC = 25.0 + 2.0 * std::sin(t / 60.0);
  return config_.protocol == AhrsProtocol::Mahrs ? mahrsTick(t, r) : motionCalTick(t, r);
}

std::vector<std::uint8_t> SimulatedAhrs::mahrsTick(double t, const AhrsReading& r) {
  mahrs::SensorFrame f;
  f.counter = counter_++;
  f.deviceTimeUs = static_cast<std::uint64_t>(std::llround(config_.clock.deviceTime(t) * 1e6));
  f.mag = narrow(r.mag);
  f.acc = narrow(r.acc);
  f.gyr = narrow(r.gyr);
  f.temperatureC = static_cast<float>(r.temperatureC);
  f.status = 0;
  std::vector<std::uint8_t> frame = encoder_(f);
  // The truth is what the frame carries: read the payload back rather than trust the compiler to
  // round identically in two places (GCC 12 -O2 kept a double through float stores here).
  const auto sent = std::get<mahrs::SensorFrame>(
      mahrs::decodeBody(mahrs::Type::Sensor, frame.data() + mahrs::kHeaderSize,
                        frame.size() - mahrs::kHeaderSize - mahrs::kTrailerSize));
  Sample s;
  s.hostTime = t;
  s.deviceTime = static_cast<double>(sent.deviceTimeUs) * 1e-6;
  s.counter = sent.counter;
  s.mag = widen(sent.mag);
  s.acc = widen(sent.acc);
  s.gyr = widen(sent.gyr);
  s.temperature = sent.temperatureC;
  s.status = sent.status;
  emitTruth(s);
  return frame;
}

std::vector<std::uint8_t> SimulatedAhrs::motionCalTick(double t, const AhrsReading& r) {
  auto counts = motioncal::rawCounts(r.acc, r.gyr, r.mag);
  std::string text = motioncal::encodeRaw(counts);
  Sample s;
  s.hostTime = t;
  s.acc = Eigen::Vector3d(counts[0], counts[1], counts[2]) * (9.8 / 8192.0);
  s.gyr = Eigen::Vector3d(counts[3], counts[4], counts[5]) * (M_PI / 180.0 / 16.0);
  s.mag = Eigen::Vector3d(counts[6], counts[7], counts[8]) * 0.1;
  emitTruth(s);
  // The Adafruit sketch echoes its stored calibration about once per 100 lines.
  if (++linesSinceEcho_ >= 100) {
    linesSinceEcho_ = 0;
    auto echo = motionCalEchoes();
    text.append(echo.begin(), echo.end());
  }
  return std::vector<std::uint8_t>(text.begin(), text.end());
}

std::vector<std::uint8_t> SimulatedAhrs::motionCalEchoes() const {
  motioncal::Calibration stored;  // board defaults until a packet was received
  const auto& packet = flash_.state().motionCalPacket;
  if (packet.size() == motioncal::kPacketSize)
    stored = motioncal::decodeCalPacket(packet.data(), packet.size());
  std::string text = motioncal::encodeCal1(stored) + motioncal::encodeCal2(stored);
  return std::vector<std::uint8_t>(text.begin(), text.end());
}

std::vector<std::uint8_t> SimulatedAhrs::receive(const std::uint8_t* data, std::size_t size,
                                                 double t) {
  if (poweredOff_) return {};
  decoder_->feed(data, size, t);
  return std::exchange(pendingAnswers_, {});
}

std::vector<std::uint8_t> SimulatedAhrs::handleMahrs(const mahrs::Message& m) {
  auto type = mahrs::typeOf(m.body);
  auto ack = [&] { return encoder_(mahrs::Ack{type, m.sequence}); };
  auto nack = [&](mahrs::ErrorCode code, const std::string& reason) {
    return encoder_(mahrs::Nack{type, m.sequence, code, reason});
  };
  const auto& active = flash_.state().active;
  if (std::holds_alternative<mahrs::InfoRequest>(m.body)) {
    mahrs::DeviceInfo info;
    info.model = config_.protocol == AhrsProtocol::Mahrs ? "magcal-sim micro-AHRS" : "";
    info.serial = "SIM-" + std::to_string(config_.seed);
    info.firmware = "sim 1.0";
    return encoder_(info);
  }
  if (std::holds_alternative<mahrs::CalStatusRequest>(m.body)) {
    mahrs::CalStatus st;
    st.activeGeneration = active.generation;
    st.activeSize = static_cast<std::uint32_t>(active.image.size());
    st.activeCrc =
        active.image.empty() ? 0 : codec::crc32(active.image.data(), active.image.size());
    st.stagingTransaction = transaction_;
    st.stagingSize = stagingSize_;
    st.stagingWritten = stagingWritten_;
    st.stagingCrc = codec::crc32(staging_.data(), stagingWritten_);
    return encoder_(st);
  }
  if (auto* b = std::get_if<mahrs::CalBegin>(&m.body)) {
    if (transaction_ != 0 && transaction_ != b->transaction)
      return nack(mahrs::ErrorCode::Busy,
                  "transaction " + std::to_string(transaction_) + " is open");
    if (b->imageSize > 65536) return nack(mahrs::ErrorCode::TooLarge, "image larger than 65536");
    if (b->transaction == 0) return nack(mahrs::ErrorCode::WrongTransaction, "transaction id 0");
    transaction_ = b->transaction;
    stagingSize_ = b->imageSize;
    stagingCrc_ = b->imageCrc;
    stagingWritten_ = 0;
    staging_.assign(b->imageSize, 0xFF);  // erased flash reads as 0xFF
    return ack();
  }
  if (auto* w = std::get_if<mahrs::CalWrite>(&m.body)) {
    if (transaction_ == 0) return nack(mahrs::ErrorCode::NoTransaction, "no CalBegin");
    if (w->transaction != transaction_)
      return nack(mahrs::ErrorCode::WrongTransaction,
                  "open transaction is " + std::to_string(transaction_));
    if (std::size_t(w->offset) + w->data.size() > stagingSize_)
      return nack(mahrs::ErrorCode::OutOfRange, "write beyond the announced image size");
    if (w->offset > stagingWritten_)
      return nack(mahrs::ErrorCode::OutOfRange, "writes must be contiguous from offset 0");
    std::copy(w->data.begin(), w->data.end(), staging_.begin() + w->offset);
    stagingWritten_ = std::max<std::uint32_t>(stagingWritten_, w->offset + w->data.size());
    return ack();
  }
  if (auto* r = std::get_if<mahrs::CalRead>(&m.body)) {
    const std::vector<std::uint8_t>& src = r->slot == mahrs::Slot::Active ? active.image : staging_;
    if (r->slot == mahrs::Slot::Staging && (transaction_ == 0 || r->transaction != transaction_))
      return nack(mahrs::ErrorCode::NoTransaction,
                  "staging is only readable inside its transaction");
    if (std::size_t(r->offset) + r->length > src.size())
      return nack(mahrs::ErrorCode::OutOfRange, "read beyond the slot");
    mahrs::CalData d;
    d.transaction = r->transaction;
    d.slot = r->slot;
    d.offset = r->offset;
    d.data.assign(src.begin() + r->offset, src.begin() + r->offset + r->length);
    return encoder_(d);
  }
  if (auto* c = std::get_if<mahrs::CalCommit>(&m.body)) {
    if (transaction_ == 0) return nack(mahrs::ErrorCode::NoTransaction, "no CalBegin");
    if (c->transaction != transaction_)
      return nack(mahrs::ErrorCode::WrongTransaction,
                  "open transaction is " + std::to_string(transaction_));
    if (stagingWritten_ < stagingSize_)
      return nack(mahrs::ErrorCode::Incomplete, "image not fully written");
    std::uint32_t crc = codec::crc32(staging_.data(), staging_.size());
    if (crc != c->imageCrc || crc != stagingCrc_)
      return nack(mahrs::ErrorCode::CrcMismatch, "staging CRC differs from the announced one");
    try {
      (void)mahrs::decodeImage(staging_.data(), staging_.size());
    } catch (const InputError& e) {
      return nack(mahrs::ErrorCode::BadImage, e.what());
    }
    flash_.writeStaging(FlashSlot{active.generation + 1, staging_});
    if (config_.powerLossAtCommit) {
      flash_.commit(true);  // the flip never completes; the device goes dark mid-commit
      poweredOff_ = true;
      return {};
    }
    flash_.commit();
    transaction_ = 0;
    stagingSize_ = stagingWritten_ = stagingCrc_ = 0;
    staging_.clear();
    return ack();
  }
  if (auto* a = std::get_if<mahrs::CalAbort>(&m.body)) {
    if (a->transaction == transaction_) {
      transaction_ = 0;
      stagingSize_ = stagingWritten_ = stagingCrc_ = 0;
      staging_.clear();
    }
    return ack();
  }
  if (std::holds_alternative<mahrs::SensorFrame>(m.body) ||
      std::holds_alternative<mahrs::Ack>(m.body) || std::holds_alternative<mahrs::Nack>(m.body))
    return {};  // not requests
  return nack(mahrs::ErrorCode::UnknownType, "the device does not accept this frame type");
}

}  // namespace magcal::sim
