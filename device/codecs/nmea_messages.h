#pragma once
// NMEA 0183 heading sentences: HDT, HDM, HDG (any talker) and PASHR attitude.
#include <optional>
#include <string>

namespace magcal::codec::nmea {

enum class Kind { HDT, HDM, HDG, PASHR };

struct Message {
  double hostTime = 0.0;
  Kind kind = Kind::HDT;
  std::string talker;                        ///< "HE", "HC", ... ("P" + "ASH" for PASHR: "ASH")
  std::optional<double> trueHeadingDeg;      ///< HDT; HDG when variation is given; PASHR
  std::optional<double> magneticHeadingDeg;  ///< HDM; HDG = sensor + deviation
  std::optional<double> sensorHeadingDeg;    ///< HDG field 1
  std::optional<double> deviationDeg;        ///< HDG, east positive
  std::optional<double> variationDeg;        ///< HDG, east positive
  // PASHR
  std::string utcTime;  ///< hhmmss.sss as sent
  std::optional<double> rollDeg, pitchDeg, heaveM;
  std::optional<double> rollSigmaDeg, pitchSigmaDeg, headingSigmaDeg;
  std::optional<int> gnssQuality, imuAlignment;
};

}  // namespace magcal::codec::nmea
