// Magnetometer file formats: detection, units, and bad input that names file, line and problem.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "core/common/input_error.h"
#include "core/io/magnetometer_reader.h"

using magcal::InputError;
using magcal::io::MagFormat;
using magcal::io::parseMagnetometer;
using magcal::io::readMagnetometerFile;

namespace {

const std::string kData = MAGCAL_TEST_DATA_DIR;

// A small sphere of points as text, one line per sample, in the given layout.
std::string sphereText(const std::string& header, const char* format, int n = 40) {
  std::ostringstream out;
  if (!header.empty()) out << header << "\n";
  char line[200];
  for (int i = 0; i < n; ++i) {
    const double t = 0.7 * i, p = 0.31 * i;
    std::snprintf(line, sizeof line, format, 20 + 40 * std::cos(t) * std::cos(p),
                  -5 + 40 * std::sin(t) * std::cos(p), 3 + 40 * std::sin(p));
    out << line << "\n";
  }
  return out.str();
}

std::string errorOf(const std::string& text, const std::string& source = "in.csv") {
  try {
    parseMagnetometer(text, source);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(MagnetometerReaderTest, ReadsTheRealRecordingsWithTheirUnits) {
  const auto broad =
      readMagnetometerFile(kData + "/broad/01_undisturbed_slow_rotation_A_28p57Hz.csv");
  EXPECT_EQ(broad.format, MagFormat::Csv);
  EXPECT_EQ(broad.unit, "uT");  // from the "# units: mag uT" comment
  EXPECT_EQ(broad.mag.size(), 5694u);
  EXPECT_EQ(broad.lines.front(), 4);
  EXPECT_EQ(broad.table.columns.size(), 15u);
  EXPECT_NEAR(broad.mag.front().norm(), 44.1, 4.0);
  ASSERT_EQ(broad.acc.size(), broad.mag.size());
  EXPECT_NEAR(broad.acc.front().norm(), 9.8, 1.5);  // m/s^2 already

  const auto ck = readMagnetometerFile(kData + "/ck-explorer/acc_mag_log.csv");
  EXPECT_EQ(ck.unit, "unknown");  // the file does not say (its README: gauss)
  EXPECT_EQ(ck.mag.size(), 12000u);
  EXPECT_DOUBLE_EQ(ck.mag.front().x(), -0.13622);
  EXPECT_EQ(ck.magColumn[0], 3);
  ASSERT_EQ(ck.acc.size(), 12000u);
  EXPECT_NEAR(ck.acc.front().norm(), 1.04 * 9.80665, 0.3);  // g detected and converted

  const auto xio = readMagnetometerFile(kData + "/xio-fusion/sensor_data.csv");
  EXPECT_EQ(xio.unit, "uT");  // "Magnetometer X (uT)"
  EXPECT_EQ(xio.magColumn[0], 7);
  EXPECT_DOUBLE_EQ(xio.mag.front().z(), -41.06483);
  EXPECT_NEAR(xio.acc.front().norm(), 9.78, 0.2);  // "(g)" in the header
}

TEST(MagnetometerReaderTest, DetectsHeaderNamesAndLayouts) {
  for (const std::string header :
       {"mx,my,mz", "t,mag_x,mag_y,mag_z", "x,y,z", "MagX;MagY;MagZ", "Bx\tBy\tBz",
        "\"Magnetometer X (uT)\",\"Magnetometer Y (uT)\",\"Magnetometer Z (uT)\""}) {
    SCOPED_TRACE(header);
    const char delimiter = header.find(';') != std::string::npos    ? ';'
                           : header.find('\t') != std::string::npos ? '\t'
                                                                    : ',';
    std::string format = std::string("%.4f") + delimiter + "%.4f" + delimiter + "%.4f";
    if (header.rfind("t,", 0) == 0) format = "0.5," + format;
    const auto data = parseMagnetometer(sphereText(header, format.c_str()), "h.csv");
    EXPECT_EQ(data.format, MagFormat::Csv);
    ASSERT_EQ(data.mag.size(), 40u);
    EXPECT_NEAR(data.mag[0].x(), 60.0, 1e-3);
    EXPECT_NEAR(data.mag[0].y(), -5.0, 1e-3);
    EXPECT_NEAR(data.mag[0].z(), 3.0, 1e-3);
  }
  const auto mg =
      parseMagnetometer(sphereText("mag_x (mG),mag_y (mG),mag_z (mG)", "%f,%f,%f"), "a");
  EXPECT_EQ(mg.unit, "mG");
}

TEST(MagnetometerReaderTest, ReadsMagnetoXyzAndMotionCalRaw) {
  const auto xyz =
      parseMagnetometer("# Magneto input\n" + sphereText("", "%.3f %.3f\t%.3f"), "m.txt");
  EXPECT_EQ(xyz.format, MagFormat::Xyz);
  EXPECT_EQ(xyz.mag.size(), 40u);
  EXPECT_EQ(xyz.lines.front(), 2);
  EXPECT_NEAR(xyz.mag[0].x(), 60.0, 1e-3);

  std::string raw = "MotionCal log\nCal1:0,0,0\n";
  for (int i = 0; i < 20; ++i) {
    const double t = 0.9 * i, p = 0.4 * i;
    raw += "Raw:0,0,8192,1,2,3," + std::to_string(int(400 * std::cos(t) * std::cos(p))) + "," +
           std::to_string(int(400 * std::sin(t) * std::cos(p))) + "," +
           std::to_string(int(-100 + 400 * std::sin(p))) + "\r\n";
  }
  const auto mc = parseMagnetometer(raw, "motioncal.log");
  EXPECT_EQ(mc.format, MagFormat::MotionCalRaw);
  EXPECT_EQ(mc.unit, "uT");
  ASSERT_EQ(mc.mag.size(), 20u);
  EXPECT_DOUBLE_EQ(mc.mag[0].x(), 40.0);  // 400 counts of 0.1 uT
  EXPECT_DOUBLE_EQ(mc.mag[0].z(), -10.0);
  EXPECT_EQ(mc.lines[0], 3);
  EXPECT_NEAR(mc.acc[0].z(), 9.80665, 1e-9);  // 8192 counts per g
}

TEST(MagnetometerReaderTest, BadInputNamesFileLineAndProblem) {
  std::string text = sphereText("mx,my,mz", "%f,%f,%f");
  std::string bad = text;
  bad.insert(bad.find('\n', bad.find('\n') + 1) + 1, "1.0,abc,2.0\n");  // becomes line 3
  EXPECT_EQ(errorOf(bad), "in.csv:3: column 'my': 'abc' is not a number");
  bad = text;
  bad.insert(bad.find('\n') + 1, "1.0,nan,2.0\n");
  EXPECT_EQ(errorOf(bad), "in.csv:2: column 'my': 'nan' is not a finite number");
  bad = text;
  bad.insert(bad.find('\n') + 1, "1.0,inf,2.0\n");
  EXPECT_NE(errorOf(bad).find("in.csv:2: column 'my': 'inf' is not a finite number"),
            std::string::npos);
  bad = text;
  bad.insert(bad.find('\n') + 1, "1.0,2.0\n");
  EXPECT_EQ(errorOf(bad), "in.csv:2: expected 3 cells, found 2");
  bad = text;
  bad.insert(bad.find('\n') + 1, "1.0,,2.0\n");
  EXPECT_EQ(errorOf(bad), "in.csv:2: column 'my': empty cell where a number belongs");

  const auto missing = errorOf(sphereText("mx,my,temperature", "%f,%f,%f"));
  EXPECT_NE(missing.find("in.csv:1: missing magnetometer column(s) for axis z"), std::string::npos);
  EXPECT_NE(missing.find("header has: mx, my, temperature"), std::string::npos);

  EXPECT_EQ(errorOf(sphereText("mx,my,mz", "%f,%f,%f", 5)),
            "in.csv:6: too few samples: 5 (need at least 10)");
  EXPECT_EQ(errorOf("# nothing\n\n"), "in.csv: no samples (the file is empty or only comments)");
  EXPECT_NE(errorOf(sphereText("", "%f %f %f 1")).find("in.csv:1: no header, so expected three"),
            std::string::npos);

  std::string same = "mx,my,mz\n";
  for (int i = 0; i < 30; ++i) same += "10,20,30\n";
  EXPECT_EQ(errorOf(same),
            "in.csv: all 30 samples (lines 2-31) are identical: the sensor was not turned");
  std::string line = "x y z\n";
  for (int i = 0; i < 30; ++i) line += std::to_string(i) + " " + std::to_string(2 * i) + " 5\n";
  EXPECT_NE(errorOf(line).find("lie on one line"), std::string::npos);

  EXPECT_THROW(readMagnetometerFile("/nonexistent/file.csv"), InputError);
  EXPECT_NE(errorOf("Raw:1,2,3\n", "log").find("log:1: a Raw: line needs 9"), std::string::npos);
}
