// Exports: each file is read back with the rules its target's loader uses, the target's own
// formula is applied to raw samples, and the result must equal magcal's W (raw - b) to 1e-6.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <cstring>
#include <map>
#include <regex>
#include <sstream>

#include "core/common/input_error.h"
#include "core/export/calibration_export.h"
#include "core/export/motioncal_eeprom.h"

using namespace magcal;
using namespace magcal::exporting;

namespace {

constexpr double kRoundTripTolerance = 1e-6;  // relative, the issue's requirement

Eigen::Matrix3d symmetricW() {
  Eigen::Matrix3d w;
  w << 1.04, 0.021, -0.013, 0.021, 0.96, 0.034, -0.013, 0.034, 1.01;
  return w;
}

io::CalibrationFile calibration(const Eigen::Matrix3d& w, const std::string& unit = "uT",
                                double uTPerUnit = 1.0) {
  io::CalibrationFile f;
  f.fit.calibration.softIron = w / uTPerUnit;  // maps raw in `unit` to uT
  f.fit.calibration.hardIron = Eigen::Vector3d(23.5, -41.2, -8.7) / uTPerUnit;
  f.fit.calibration.fieldStrength = 48.7;
  f.fit.calibration.unit = unit;
  f.outputUnit = "uT";
  f.fit.verdict.pass = true;
  f.provenance.software = "magcal 0.1.0";
  f.provenance.inputFile = "trial.csv";
  return f;
}

/// Raw readings in uT that a sensor with this calibration reports in ~100 directions.
std::vector<Eigen::Vector3d> rawSamplesUt(const io::CalibrationFile& f, double uTPerUnit = 1.0) {
  const Calibration& c = f.fit.calibration;
  std::vector<Eigen::Vector3d> raw;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < 100; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 100.0, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d u(r * std::cos(golden * i), r * std::sin(golden * i), z);
    raw.push_back((c.softIron.inverse() * (c.fieldStrength * u) + c.hardIron) * uTPerUnit);
  }
  return raw;
}

Eigen::Vector3d magcalUt(const io::CalibrationFile& f, const Eigen::Vector3d& rawUt,
                         double uTPerUnit = 1.0) {
  return f.fit.calibration.apply(rawUt / uTPerUnit);
}

double relativeError(const Eigen::Vector3d& got, const Eigen::Vector3d& want) {
  return (got - want).norm() / want.norm();
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

// Mission Planner, ExtLibs/Utilities/ParamFile.cs loadParamFile: skip lines starting with '#',
// split on ' ', ',' and tab, keep lines of exactly two items (others are skipped silently, so
// the test also counts them).
std::map<std::string, double> loadMissionPlanner(const std::string& text, int& skipped) {
  std::map<std::string, double> params;
  skipped = 0;
  for (const auto& line : lines(text)) {
    if (line.rfind('#', 0) == 0) continue;
    std::vector<std::string> items;
    std::string item;
    for (char c : line + " ") {
      if (c == ' ' || c == ',' || c == '\t') {
        if (!item.empty()) items.push_back(item);
        item.clear();
      } else {
        item += c;
      }
    }
    if (items.size() != 2) {
      skipped += items.empty() ? 0 : 1;
      continue;
    }
    params[items[0]] = std::stod(items[1]);
  }
  return params;
}

// MAVProxy / pymavlink mavparm.py load(): strip, skip empty and '#' lines, commas to spaces,
// split on whitespace, "Invalid line" unless exactly two fields.
std::map<std::string, double> loadMavproxy(const std::string& text, int& invalid) {
  std::map<std::string, double> params;
  invalid = 0;
  for (auto line : lines(text)) {
    line.erase(0, line.find_first_not_of(" \t\r"));
    if (line.empty() || line[0] == '#') continue;
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream fields(line);
    std::vector<std::string> a;
    for (std::string f; fields >> f;) a.push_back(f);
    if (a.size() != 2) {
      ++invalid;
      continue;
    }
    params[a[0]] = std::stod(a[1]);
  }
  return params;
}

// QGroundControl ParameterManager::readParametersFromStream: lines not starting with '#' are
// split on tabs; five fields: vehicle id (must match), component id, name, value, MAV type.
struct QgcRow {
  int vehicle = 0, component = 0, type = 0;
  double value = 0;
};
std::map<std::string, QgcRow> loadQgc(const std::string& text, int& malformed) {
  std::map<std::string, QgcRow> rows;
  malformed = 0;
  for (const auto& line : lines(text)) {
    if (line.rfind('#', 0) == 0) continue;
    std::vector<std::string> f;
    std::string field;
    std::istringstream in(line);
    while (std::getline(in, field, '\t')) f.push_back(field);
    if (f.size() != 5) {
      malformed += line.empty() ? 0 : 1;
      continue;
    }
    rows[f[2]] = {std::stoi(f[0]), std::stoi(f[1]), std::stoi(f[4]), std::stod(f[3])};
  }
  return rows;
}

// AP_Compass_Backend::correct_field, with Compass::have_scale_factor's range check.
Eigen::Vector3d arduPilotCorrect(const std::map<std::string, double>& p, const std::string& n,
                                 Eigen::Vector3d mag) {
  auto v = [&](const std::string& name) { return p.at("COMPASS_" + name); };
  mag += Eigen::Vector3d(v("OFS" + n + "_X"), v("OFS" + n + "_Y"), v("OFS" + n + "_Z"));
  const double scale = v("SCALE" + n);
  if (scale >= 1.0 / 1.5 && scale <= 1.5) mag *= scale;
  Eigen::Matrix3d m;
  m << v("DIA" + n + "_X"), v("ODI" + n + "_X"), v("ODI" + n + "_Y"), v("ODI" + n + "_X"),
      v("DIA" + n + "_Y"), v("ODI" + n + "_Z"), v("ODI" + n + "_Y"), v("ODI" + n + "_Z"),
      v("DIA" + n + "_Z");
  return m * mag;
}

// PX4 calibration::Magnetometer::Correct with rotation none: S * (data - offset).
Eigen::Vector3d px4Correct(const std::map<std::string, QgcRow>& p, Eigen::Vector3d mag) {
  auto v = [&](const std::string& name) { return p.at("CAL_MAG0_" + name).value; };
  Eigen::Matrix3d s;
  s << v("XSCALE"), v("XODIAG"), v("YODIAG"), v("XODIAG"), v("YSCALE"), v("ZODIAG"), v("YODIAG"),
      v("ZODIAG"), v("ZSCALE");
  return s * (mag - Eigen::Vector3d(v("XOFF"), v("YOFF"), v("ZOFF")));
}

ExportResult run(const io::CalibrationFile& f, ExportFormat format, ExportOptions o = {}) {
  return exportCalibration(f, format, o);
}

TEST(ExportArduPilot, LoadsInMissionPlannerAndMavproxyAndMatchesMagcal) {
  const auto f = calibration(symmetricW());
  const auto text = run(f, ExportFormat::ArduPilot).bytes;
  int skipped = -1, invalid = -1;
  const auto mp = loadMissionPlanner(text, skipped);
  const auto mav = loadMavproxy(text, invalid);
  EXPECT_EQ(skipped, 0);
  EXPECT_EQ(invalid, 0);
  EXPECT_EQ(mp, mav);
  ASSERT_EQ(mp.size(), 10u);                          // OFS, DIA, ODI x3 and SCALE
  EXPECT_NEAR(mp.at("COMPASS_OFS_X"), -235.0, 1e-9);  // -b in mGauss
  EXPECT_NEAR(mp.at("COMPASS_SCALE"), std::cbrt(symmetricW().determinant()), 1e-8);
  for (const auto& raw : rawSamplesUt(f)) {
    const Eigen::Vector3d ap = arduPilotCorrect(mp, "", raw * 10.0) / 10.0;  // mGauss -> uT
    EXPECT_LT(relativeError(ap, magcalUt(f, raw)), kRoundTripTolerance);
  }
}

TEST(ExportArduPilot, ConvertsAMilligaussCalibration) {
  const auto f = calibration(symmetricW(), "mG", 0.1);
  const auto text = run(f, ExportFormat::ArduPilot).bytes;
  int skipped = 0;
  const auto p = loadMissionPlanner(text, skipped);
  for (const auto& raw : rawSamplesUt(f, 0.1)) {
    const Eigen::Vector3d rawUt = raw * 0.1;
    const Eigen::Vector3d ap = arduPilotCorrect(p, "", rawUt * 10.0) / 10.0;
    EXPECT_LT(relativeError(ap, magcalUt(f, raw)), kRoundTripTolerance);
  }
}

TEST(ExportArduPilot, GainOutsideScaleRangeStaysInTheMatrix) {
  const auto f = calibration(1.8 * symmetricW());  // a gain ArduPilot would ignore as SCALE
  const auto result = run(f, ExportFormat::ArduPilot);
  int skipped = 0;
  const auto p = loadMissionPlanner(result.bytes, skipped);
  EXPECT_EQ(p.at("COMPASS_SCALE"), 1.0);
  ASSERT_FALSE(result.warnings.empty());
  EXPECT_NE(result.warnings[0].find("COMPASS_SCALE"), std::string::npos);
  for (const auto& raw : rawSamplesUt(f))
    EXPECT_LT(relativeError(arduPilotCorrect(p, "", raw * 10.0) / 10.0, magcalUt(f, raw)),
              kRoundTripTolerance);
}

TEST(ExportArduPilot, SecondCompassUsesItsOwnNames) {
  ExportOptions o;
  o.instance = 2;
  const auto f = calibration(symmetricW());
  int skipped = 0;
  const auto p = loadMissionPlanner(run(f, ExportFormat::ArduPilot, o).bytes, skipped);
  EXPECT_TRUE(p.count("COMPASS_OFS2_X") && p.count("COMPASS_DIA2_Z") && p.count("COMPASS_SCALE2"));
  const auto raw = rawSamplesUt(f)[7];
  EXPECT_LT(relativeError(arduPilotCorrect(p, "2", raw * 10.0) / 10.0, magcalUt(f, raw)),
            kRoundTripTolerance);
  o.instance = 4;
  EXPECT_THROW(run(f, ExportFormat::ArduPilot, o), InputError);
}

TEST(ExportArduPilot, WarnsWhereArmingChecksWouldFail) {
  auto f = calibration(symmetricW());
  f.fit.calibration.hardIron = {150.0, -90.0, 60.0};  // |b| 185 uT = 1850 mGauss > 1800
  f.fit.calibration.fieldStrength = 15.0;             // 150 mGauss < 185
  const auto warnings = run(f, ExportFormat::ArduPilot).warnings;
  std::string all;
  for (const auto& w : warnings) all += w + "\n";
  EXPECT_NE(all.find("Compass offsets too high"), std::string::npos) << all;
  EXPECT_NE(all.find("Check mag field"), std::string::npos) << all;
  EXPECT_EQ(run(calibration(symmetricW()), ExportFormat::ArduPilot).warnings.size(), 0u);
}

TEST(ExportPx4, LoadsInQGroundControlAndMatchesMagcal) {
  ExportOptions o;
  o.systemId = 3;
  const auto f = calibration(symmetricW());
  const auto result = run(f, ExportFormat::Px4, o);
  int malformed = -1;
  const auto rows = loadQgc(result.bytes, malformed);
  EXPECT_EQ(malformed, 0);
  ASSERT_EQ(rows.size(), 9u);
  for (const auto& [name, row] : rows) {
    EXPECT_EQ(row.vehicle, 3) << name;
    EXPECT_EQ(row.component, 1) << name;
    EXPECT_EQ(row.type, 9) << name;  // MAV_PARAM_TYPE_REAL32, the type of every CAL_MAG float
  }
  EXPECT_NEAR(rows.at("CAL_MAG0_XOFF").value, 0.235, 1e-12);     // b in gauss
  EXPECT_NEAR(rows.at("CAL_MAG0_YODIAG").value, -0.013, 1e-12);  // S(0,2)
  EXPECT_NEAR(rows.at("CAL_MAG0_ZODIAG").value, 0.034, 1e-12);   // S(1,2)
  for (const auto& raw : rawSamplesUt(f)) {
    const Eigen::Vector3d px4 = px4Correct(rows, raw * 0.01) * 100.0;  // gauss -> uT
    EXPECT_LT(relativeError(px4, magcalUt(f, raw)), kRoundTripTolerance);
  }
}

TEST(ExportPx4, WarnsOnOffsetsPx4CallsLarge) {
  auto f = calibration(symmetricW());
  f.fit.calibration.hardIron = {140.0, 0.0, 0.0};  // 1.4 gauss > 1.3
  std::string all;
  for (const auto& w : run(f, ExportFormat::Px4).warnings) all += w + "\n";
  EXPECT_NE(all.find("large offsets"), std::string::npos) << all;
}

float leFloat(const std::string& bytes, std::size_t at) {
  std::uint32_t bits = 0;
  for (int i = 0; i < 4; ++i)
    bits |= std::uint32_t(static_cast<std::uint8_t>(bytes[at + i])) << (8 * i);
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

TEST(ExportMotionCal, ReproducesTheWorkedPacketByteForByte) {
  // MotionCal rawdata.c send_calibration; the same bytes the device codec test checks.
  const std::vector<std::uint8_t> worked = {
      0x75, 0x54, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
      0x48, 0x41, 0x00, 0x00, 0x50, 0xC0, 0x00, 0x00, 0x20, 0x42, 0x00, 0x00, 0x42, 0x42,
      0x5C, 0x8F, 0x82, 0x3F, 0x48, 0xE1, 0x7A, 0x3F, 0xD7, 0xA3, 0x80, 0x3F, 0x0A, 0xD7,
      0x23, 0x3C, 0x0A, 0xD7, 0xA3, 0xBC, 0x8F, 0xC2, 0xF5, 0x3C, 0xCC, 0xED};
  MicroteslaCorrection c;
  c.offset = {12.5, -3.25, 40.0};
  c.fieldStrength = 48.5;
  c.matrix << 1.02, 0.01, -0.02, 0.01, 0.98, 0.03, -0.02, 0.03, 1.005;
  const auto image = motionCalEepromImage(c.matrix, c);
  EXPECT_EQ(std::vector<std::uint8_t>(image.begin(), image.end()), worked);
  const std::string check = "123456789";
  EXPECT_EQ(crc16Modbus(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()), 0x4B37);
}

TEST(ExportMotionCal, BoardAppliesTheSameCorrection) {
  const auto f = calibration(symmetricW(), "mG", 0.1);
  const std::string image = run(f, ExportFormat::MotionCalEeprom).bytes;
  ASSERT_EQ(image.size(), 68u);
  // Adafruit_Sensor_Calibration_EEPROM::loadCalibration: CRC over all 68 bytes must be 0.
  EXPECT_EQ(crc16Modbus(reinterpret_cast<const std::uint8_t*>(image.data()), 68), 0);
  EXPECT_EQ(std::uint8_t(image[0]), 0x75);
  EXPECT_EQ(std::uint8_t(image[1]), 0x54);
  float v[16];
  for (int i = 0; i < 16; ++i) v[i] = leFloat(image, 2 + 4 * i);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(v[i], 0.0f);  // accelerometer and gyro offsets
  EXPECT_NEAR(v[9], 48.7, 1e-5);
  const Eigen::Vector3d hard(v[6], v[7], v[8]);
  Eigen::Matrix3d soft;
  soft << v[10], v[13], v[14], v[13], v[11], v[15], v[14], v[15], v[12];
  for (const auto& raw : rawSamplesUt(f, 0.1)) {
    const Eigen::Vector3d rawUt = raw * 0.1;  // the board reads uT
    EXPECT_LT(relativeError(soft * (rawUt - hard), magcalUt(f, raw)), kRoundTripTolerance);
  }
}

Eigen::Matrix3d asymmetricW() {
  return Eigen::AngleAxisd(3.0 * M_PI / 180.0, Eigen::Vector3d(0.2, -0.4, 1.0).normalized())
             .toRotationMatrix() *
         symmetricW();
}

TEST(ExportMatlab, GeneralMatrixRoundTripsAsTranspose) {
  const auto f = calibration(asymmetricW());
  const std::string text = run(f, ExportFormat::Matlab).bytes;
  // MATLAB statements "name = [x y z; ...];", one per line; '%' starts a comment line.
  const std::regex assign(R"(^(\w+) = \[?([^\]]*)\]?;$)");
  std::map<std::string, std::vector<double>> values;
  for (const auto& line : lines(text)) {
    std::smatch m;
    if (line.rfind('%', 0) == 0 || !std::regex_match(line, m, assign)) continue;
    std::string numbers = m[2];
    for (char& c : numbers)
      if (c == ';') c = ' ';
    std::istringstream in(numbers);
    for (double x; in >> x;) values[m[1]].push_back(x);
  }
  ASSERT_EQ(values["A"].size(), 9u);
  ASSERT_EQ(values["b"].size(), 3u);
  ASSERT_EQ(values["expmfs"].size(), 1u);
  EXPECT_NEAR(values["expmfs"][0], 48.7, 1e-12);
  Eigen::Matrix3d a;
  for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = values["A"][i];  // rows as written
  const Eigen::RowVector3d b(values["b"][0], values["b"][1], values["b"][2]);
  for (const auto& raw : rawSamplesUt(f)) {
    const Eigen::RowVector3d c = (raw.transpose() - b) * a;  // MATLAB's C = (D - b) * A
    EXPECT_LT(relativeError(c.transpose(), magcalUt(f, raw)), kRoundTripTolerance);
  }
}

TEST(ExportSymmetricTargets, RefuseANonSymmetricMatrixNamingTheFix) {
  const auto f = calibration(asymmetricW());
  for (auto format : {ExportFormat::ArduPilot, ExportFormat::Px4, ExportFormat::MotionCalEeprom}) {
    try {
      (void)run(f, format);
      ADD_FAILURE() << "accepted a non-symmetric W for " << formatName(format);
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("symmetric"), std::string::npos) << what;
      EXPECT_NE(what.find("--drop-rotation"), std::string::npos) << what;
      EXPECT_NE(what.find("3.000 deg"), std::string::npos) << what;
    }
  }
}

TEST(ExportSymmetricTargets, DropRotationExportsTheSymmetricPartAndSaysSo) {
  const auto f = calibration(asymmetricW());
  ExportOptions o;
  o.asymmetric = AsymmetricMatrix::DropRotation;
  const auto result = run(f, ExportFormat::Px4, o);
  ASSERT_FALSE(result.warnings.empty());
  EXPECT_NE(result.warnings[0].find("3.000 deg"), std::string::npos) << result.warnings[0];
  int malformed = 0;
  const auto rows = loadQgc(result.bytes, malformed);
  const Eigen::Matrix3d rotation =
      Eigen::AngleAxisd(3.0 * M_PI / 180.0, Eigen::Vector3d(0.2, -0.4, 1.0).normalized())
          .toRotationMatrix();
  for (const auto& raw : rawSamplesUt(f)) {
    const Eigen::Vector3d px4 = px4Correct(rows, raw * 0.01) * 100.0;
    // S (raw - b) = R^T W (raw - b): same magnitude, rotated by the dropped R.
    EXPECT_LT(relativeError(rotation * px4, magcalUt(f, raw)), kRoundTripTolerance);
  }
}

TEST(ExportSymmetricTargets, NeedAPhysicalInputUnit) {
  auto f = calibration(symmetricW());
  f.fit.calibration.unit = "unknown";
  try {
    (void)run(f, ExportFormat::ArduPilot);
    ADD_FAILURE() << "accepted raw counts";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("input_unit"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW((void)run(f, ExportFormat::CHeader));  // source code keeps the file's units
}

TEST(ExportFormats, NamesParseAndNumbersAvoidExponents) {
  for (auto name : {"ardupilot", "px4", "motioncal-eeprom", "c-header", "matlab"})
    EXPECT_EQ(formatName(*parseExportFormat(name)), name);
  EXPECT_FALSE(parseExportFormat("mavlink"));
  EXPECT_EQ(decimal(1.5e-7), "0.00000015");
  EXPECT_EQ(decimal(-123.456789012), "-123.456789");
  EXPECT_EQ(decimal(2.0), "2");
  EXPECT_EQ(decimal(-0.0), "0");
}

}  // namespace
