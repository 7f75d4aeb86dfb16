#pragma once
// Xsens MT binary ("Xbus") message types, shared by the decoder and the encoders.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace magcal::codec::xsens {

namespace mid {
constexpr std::uint8_t ReqDID = 0x00, DeviceID = 0x01;
constexpr std::uint8_t GoToMeasurement = 0x10, GoToMeasurementAck = 0x11;
constexpr std::uint8_t SetBaudrate = 0x18, SetBaudrateAck = 0x19;
constexpr std::uint8_t ReqProductCode = 0x1C, ProductCode = 0x1D;
constexpr std::uint8_t GoToConfig = 0x30, GoToConfigAck = 0x31;
constexpr std::uint8_t ReqData = 0x34, MTData2 = 0x36;
constexpr std::uint8_t WakeUp = 0x3E, WakeUpAck = 0x3F;
constexpr std::uint8_t Reset = 0x40, ResetAck = 0x41;
constexpr std::uint8_t Error = 0x42, Warning = 0x43;
constexpr std::uint8_t SetOutputConfiguration = 0xC0, OutputConfiguration = 0xC1;
// Requests a host sends while connecting (docs/device-layer.md lists the sources). A "Set" MID
// with an empty payload is the matching request; the answer carries the value, MID + 1.
constexpr std::uint8_t ReqConfiguration = 0x0C, Configuration = 0x0D;
constexpr std::uint8_t RestoreFactoryDef = 0x0E, RestoreFactoryDefAck = 0x0F;
constexpr std::uint8_t ReqFWRev = 0x12, FirmwareRev = 0x13;
constexpr std::uint8_t ReqHardwareVersion = 0x1E, HardwareVersion = 0x1F;
constexpr std::uint8_t SetSyncSettings = 0x2C, SetSyncSettingsAck = 0x2D;
constexpr std::uint8_t SetOptionFlags = 0x48, SetOptionFlagsAck = 0x49;
constexpr std::uint8_t ReqAvailableFilterProfiles = 0x62, AvailableFilterProfiles = 0x63;
constexpr std::uint8_t SetFilterProfile = 0x64, SetFilterProfileAck = 0x65;
constexpr std::uint8_t SetLatLonAlt = 0x6E, SetLatLonAltAck = 0x6F;
constexpr std::uint8_t SetLocationID = 0x84, SetLocationIDAck = 0x85;
constexpr std::uint8_t SetStringOutputType = 0x8E, SetStringOutputTypeAck = 0x8F;
constexpr std::uint8_t SetErrorMode = 0xDA, SetErrorModeAck = 0xDB;
constexpr std::uint8_t SetAlignmentRotation = 0xEC, SetAlignmentRotationAck = 0xED;
}  // namespace mid

namespace xdi {
constexpr std::uint16_t PacketCounter = 0x1020, SampleTimeFine = 0x1060;
constexpr std::uint16_t Quaternion = 0x2010, RotationMatrix = 0x2020, EulerAngles = 0x2030;
constexpr std::uint16_t Acceleration = 0x4020, RateOfTurn = 0x8020, MagneticField = 0xC020;
constexpr std::uint16_t StatusByte = 0xE010, StatusWord = 0xE020;
constexpr std::uint16_t TypeMask = 0xFFF0, PrecisionMask = 0x0003, CoordMask = 0x000C;
}  // namespace xdi

enum class Precision : std::uint8_t { Float32 = 0, Fp1220 = 1, Fp1632 = 2, Float64 = 3 };
enum class CoordSystem : std::uint8_t { ENU = 0x0, NED = 0x4, NWU = 0x8 };

/// One SetOutputConfiguration entry: data identifier (with format bits) and rate (0xFFFF = max).
struct OutputConfig {
  std::uint16_t xdi = 0;
  std::uint16_t frequency = 0;
  bool operator==(const OutputConfig& o) const { return xdi == o.xdi && frequency == o.frequency; }
};

/// An MTData2 payload as the device sent it (orientation in the device's own reference frame).
struct DataPacket {
  std::optional<std::uint16_t> packetCounter;
  std::optional<std::uint32_t> sampleTimeFine;    ///< 10 kHz ticks
  std::optional<Eigen::Quaterniond> quaternion;   ///< sensor -> `orientationFrame`
  std::optional<Eigen::Matrix3d> rotationMatrix;  ///< sensor -> `orientationFrame`
  std::optional<Eigen::Vector3d> eulerDeg;        ///< roll, pitch, yaw in `orientationFrame`
  std::optional<Eigen::Vector3d> acc, gyr, mag;   ///< m/s^2, rad/s, a.u.
  std::optional<std::uint32_t> statusWord;
  CoordSystem orientationFrame = CoordSystem::ENU;
  std::vector<std::uint16_t> unknownXdis;  ///< skipped items, by identifier
};

/// Any Xbus message; the fields that apply to its MID are filled in.
struct Message {
  double hostTime = 0.0;
  std::uint8_t bid = 0xFF;
  std::uint8_t mid = 0;
  std::vector<std::uint8_t> payload;       ///< raw payload (empty for MTData2, see `data`)
  std::optional<DataPacket> data;          ///< MTData2
  std::optional<std::uint32_t> deviceId;   ///< DeviceID (ack of ReqDID)
  std::optional<std::uint8_t> errorCode;   ///< Error
  std::string errorText;                   ///< meaning of errorCode
  std::vector<OutputConfig> outputConfig;  ///< SetOutputConfiguration / its ack
  std::string productCode;                 ///< ProductCode
};

}  // namespace magcal::codec::xsens
