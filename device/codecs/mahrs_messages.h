#pragma once
// mahrs, the project's own micro-AHRS protocol (docs/protocol.md): message bodies. The same types
// serve both directions; the host and the (simulated) device each decode what the other encodes.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace magcal::codec::mahrs {

constexpr std::uint16_t kProtocolVersion = 1;
constexpr std::size_t kMaxPayload = 1024;  ///< larger LEN values are rejected as garbage
constexpr std::size_t kMaxChunk = 512;     ///< CalWrite / CalData data bytes per frame

enum class Type : std::uint8_t {
  Sensor = 0x01,
  InfoRequest = 0x02,
  Info = 0x03,
  CalBegin = 0x10,
  CalWrite = 0x11,
  CalRead = 0x12,
  CalData = 0x13,
  CalStatusRequest = 0x14,
  CalStatus = 0x15,
  CalCommit = 0x16,
  CalAbort = 0x17,
  Ack = 0x7E,
  Nack = 0x7F,
};

enum class ErrorCode : std::uint16_t {
  None = 0,
  UnknownType = 1,       ///< frame type not supported by the receiver
  BadLength = 2,         ///< payload length wrong for its type
  NoTransaction = 3,     ///< CalWrite/CalRead/CalCommit without a CalBegin
  WrongTransaction = 4,  ///< transaction id does not match the open one
  OutOfRange = 5,        ///< offset/length outside the announced image size
  TooLarge = 6,          ///< image larger than the device's maxImageSize
  Incomplete = 7,        ///< commit before every byte of the image was written
  CrcMismatch = 8,       ///< staging CRC-32 differs from the one announced/committed
  BadImage = 9,          ///< image CRC fine but its content is invalid (magic, version, sizes)
  FlashError = 10,       ///< the device could not write or read its storage
  Busy = 11,             ///< another transaction is in progress
};
[[nodiscard]] const char* errorText(ErrorCode code);

/// Sensor frame: device time, counter, mag/acc/gyro, temperature, status.
struct SensorFrame {
  std::uint32_t counter = 0;                      ///< +1 per sample, wraps at 2^32
  std::uint64_t deviceTimeUs = 0;                 ///< device clock, microseconds
  Eigen::Vector3f mag = Eigen::Vector3f::Zero();  ///< uT
  Eigen::Vector3f acc = Eigen::Vector3f::Zero();  ///< m/s^2 (specific force)
  Eigen::Vector3f gyr = Eigen::Vector3f::Zero();  ///< rad/s
  float temperatureC = 0.0f;
  std::uint32_t status = 0;  ///< bit field, docs/protocol.md
};

struct InfoRequest {};
struct DeviceInfo {
  std::uint16_t protocolVersion = kProtocolVersion;
  std::uint16_t maxChunk = kMaxChunk;
  std::uint32_t maxImageSize = 65536;
  std::string model, serial, firmware;  ///< each at most 64 bytes
};

/// Opens a transaction: the device erases its staging slot; the active slot is untouched.
struct CalBegin {
  std::uint32_t transaction = 0;
  std::uint32_t imageSize = 0;
  std::uint32_t imageCrc = 0;  ///< CRC-32 of the whole image
};
struct CalWrite {
  std::uint32_t transaction = 0;
  std::uint32_t offset = 0;
  std::vector<std::uint8_t> data;  ///< at most kMaxChunk bytes
};
enum class Slot : std::uint8_t { Staging = 0, Active = 1 };
struct CalRead {
  std::uint32_t transaction = 0;  ///< 0 for reading the active slot outside a transaction
  Slot slot = Slot::Staging;
  std::uint32_t offset = 0;
  std::uint16_t length = 0;  ///< at most kMaxChunk
};
/// Answer to CalRead.
struct CalData {
  std::uint32_t transaction = 0;
  Slot slot = Slot::Staging;
  std::uint32_t offset = 0;
  std::vector<std::uint8_t> data;
};
struct CalStatusRequest {};
/// Answer to CalStatusRequest: what each slot holds.
struct CalStatus {
  std::uint32_t activeGeneration = 0;  ///< increments with every commit; 0 = factory default
  std::uint32_t activeSize = 0;
  std::uint32_t activeCrc = 0;
  std::uint32_t stagingTransaction = 0;  ///< 0 when no transaction is open
  std::uint32_t stagingSize = 0;         ///< announced image size
  std::uint32_t stagingWritten = 0;      ///< bytes written so far (contiguous from 0)
  std::uint32_t stagingCrc = 0;          ///< CRC-32 of the staged bytes [0, stagingWritten)
};
/// Makes staging active if its CRC equals imageCrc: one atomic flip of the active-slot flag.
struct CalCommit {
  std::uint32_t transaction = 0;
  std::uint32_t imageCrc = 0;
};
struct CalAbort {
  std::uint32_t transaction = 0;
};
/// Positive answer to any request, naming the request by its type and sequence number.
struct Ack {
  Type type = Type::Ack;
  std::uint8_t sequence = 0;
};
struct Nack {
  Type type = Type::Nack;
  std::uint8_t sequence = 0;
  ErrorCode code = ErrorCode::None;
  std::string reason;  ///< at most 128 bytes, human readable
};

using Body = std::variant<SensorFrame, InfoRequest, DeviceInfo, CalBegin, CalWrite, CalRead,
                          CalData, CalStatusRequest, CalStatus, CalCommit, CalAbort, Ack, Nack>;

struct Message {
  double hostTime = 0.0;
  std::uint8_t sequence = 0;  ///< sender's frame sequence number
  Body body;
};

/// The full improved calibration model of the paper plus the neural heading model, as one image
/// that a transaction writes to the staging slot (layout in docs/protocol.md).
struct CalibrationImage {
  Eigen::Vector3d misalignment = Eigen::Vector3d::Zero();      ///< mounting ax, ay, az (rad)
  Eigen::Vector3d nonOrthogonality = Eigen::Vector3d::Zero();  ///< alpha, beta, gamma (rad)
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();             ///< kx, ky, kz
  Eigen::Matrix3d softIron = Eigen::Matrix3d::Identity();  ///< calibrated = softIron*(raw-hardIron)
  Eigen::Vector3d hardIron = Eigen::Vector3d::Zero();      ///< uT
  double fieldStrengthUt = 50.0;
  std::vector<std::uint8_t> neuralModel;  ///< opaque heading model blob (may be empty)
  bool operator==(const CalibrationImage& o) const;
};

}  // namespace magcal::codec::mahrs
