#pragma once
// Xsens MT binary protocol (the reference IMU): decoder and encoders.
#include <cstdint>
#include <string>
#include <vector>

#include "device/codecs/decoder.h"
#include "device/codecs/framer.h"
#include "device/codecs/xsens_messages.h"

namespace magcal::codec::xsens {

constexpr std::size_t kMaxPayload = 8185;  ///< XS_MAXDATALEN

/// Decodes Xbus messages. MTData2 becomes a Sample (orientation converted to body->ENU, heading
/// derived from it, Euler as the device sent it) and a Message carrying the raw DataPacket; every
/// other message becomes a Message. Frame start: 0xFA 0xFF; on a bad checksum only the 0xFA is
/// dropped.
class XsensDecoder : public Decoder {
 public:
  [[nodiscard]] std::string_view protocol() const override { return "xsens"; }
  using Decoder::feed;
  void feed(const std::uint8_t* data, std::size_t size, double hostTime) override;
  void finish() override;
  void reset() override { framer_.clear(); }
  /// MTData2 Messages are only emitted when asked for (the Sample has the data already).
  void setEmitDataMessages(bool on) { emitData_ = on; }

 private:
  void parse(bool final);
  /// False when the frame is not usable (malformed MTData2).
  bool handle(const std::uint8_t* frame, std::size_t headerSize, std::size_t payloadSize);
  Framer framer_;
  double hostTime_ = 0.0;
  bool emitData_ = false;
};

/// Throws magcal::InputError when an MTData2 payload is malformed (item overrunning, bad size).
[[nodiscard]] DataPacket parseMtData2(const std::uint8_t* payload, std::size_t size);
/// Bytes before the data of one whole frame as encodeMessage makes it: preamble, BID, MID and
/// the length byte, plus two for the extended length (length byte 0xFF). A checksum byte follows
/// the data.
[[nodiscard]] std::size_t frameHeaderSize(const std::vector<std::uint8_t>& frame);
/// Fills the Sample from a packet: orientation to body->ENU, SampleTimeFine to seconds.
void toSample(const DataPacket& packet, Sample& sample);

/// A complete Xbus frame (BID 0xFF), extended length when the payload is 255 bytes or more.
[[nodiscard]] std::vector<std::uint8_t> encodeMessage(std::uint8_t mid,
                                                      const std::vector<std::uint8_t>& payload = {},
                                                      std::uint8_t bid = 0xFF);
/// MTData2 frame with every present field of `packet`, in `precision` and
/// `packet.orientationFrame`.
[[nodiscard]] std::vector<std::uint8_t> encodeMtData2(const DataPacket& packet,
                                                      Precision precision = Precision::Float32);
[[nodiscard]] std::vector<std::uint8_t> encodeSetOutputConfiguration(
    const std::vector<OutputConfig>& entries);
/// Device side: the ack (MID 0xC1) listing what was applied.
[[nodiscard]] std::vector<std::uint8_t> encodeOutputConfigurationAck(
    const std::vector<OutputConfig>& applied);
[[nodiscard]] std::vector<std::uint8_t> encodeDeviceId(std::uint32_t deviceId);
[[nodiscard]] std::vector<std::uint8_t> encodeError(std::uint8_t code);
[[nodiscard]] std::vector<std::uint8_t> encodeGoToConfig();
[[nodiscard]] std::vector<std::uint8_t> encodeGoToMeasurement();
[[nodiscard]] std::vector<std::uint8_t> encodeReqDID();
[[nodiscard]] std::vector<std::uint8_t> encodeWakeUp();
[[nodiscard]] std::vector<std::uint8_t> encodeWakeUpAck();

/// Meaning of an Error (0x42) code, e.g. 4 -> "message invalid or not implemented".
[[nodiscard]] std::string errorMeaning(std::uint8_t code);

/// Result of comparing a SetOutputConfiguration ack with the request.
struct ConfigCheck {
  bool ok = true;
  std::vector<std::string> problems;  ///< one line per difference, naming the XDI
};
/// Items without a real rate (counter, time, status) may come back as 0xFFFF; anything else must
/// match entry by entry (order ignored).
[[nodiscard]] ConfigCheck compareOutputConfiguration(const std::vector<OutputConfig>& requested,
                                                     const std::vector<OutputConfig>& acked);

/// Quaternion rotating vectors of `frame` into ENU.
[[nodiscard]] Eigen::Quaterniond frameToEnu(CoordSystem frame);

}  // namespace magcal::codec::xsens
