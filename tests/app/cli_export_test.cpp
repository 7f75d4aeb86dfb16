// magcal export: every format from a real fit; the C header compiled by the system C compiler
// and run gives magcal's W (raw - b); refusals leave no file behind.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "cli_test_support.h"
#include "core/io/calibration_file.h"

using namespace magcal::test;
namespace fs = std::filesystem;

namespace {

/// A calibration fitted by `magcal fit` on a simulated tumble (input unit uT).
fs::path fittedCalibration(const fs::path& dir) {
  EXPECT_EQ(runMagcal("simulate --scenario tumble --samples 600 --seed 5 -o " + q(dir / "d.csv") +
                      " --truth " + q(dir / "t.json"))
                .status,
            0);
  const auto fit = runMagcal("fit " + q(dir / "d.csv") + " -o " + q(dir / "cal.json"));
  EXPECT_LE(fit.status, 1) << fit.err;  // the file is written whatever the verdict
  return dir / "cal.json";
}

int shell(const std::string& command) {
  const int raw = std::system(command.c_str());
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace

TEST(CliExportTest, CHeaderCompilesAndAppliesTheCalibration) {
  if (shell("command -v cc >/dev/null 2>&1") != 0) GTEST_SKIP() << "no C compiler (cc)";
  const auto dir = freshDir("magcal_cli_export_c");
  const auto cal = fittedCalibration(dir);
  const auto r =
      runMagcal("export " + q(cal) + " --format c-header --name imu -o " + q(dir / "imu_cal.h"));
  ASSERT_EQ(r.status, 0) << r.err;
  const magcal::Calibration c = magcal::io::readCalibrationFile(cal.string()).fit.calibration;
  const std::vector<Eigen::Vector3d> raw = {
      {12.5, -40.25, 33.0}, {-51.0, 7.75, 2.5}, {30.0, 30.0, -30.0}, {0.5, 61.0, -12.0}};
  std::ostringstream program;
  program << std::fixed << std::setprecision(4);  // C float literals need a decimal point
  program << "#include <stdio.h>\n#include \"imu_cal.h\"\nint main(void) {\n"
          << "  static const float raw[][3] = {";
  for (const auto& m : raw) program << "{" << m.x() << "f, " << m.y() << "f, " << m.z() << "f},";
  program << "};\n  for (int i = 0; i < " << raw.size() << "; ++i) {\n"
          << "    float out[3];\n    imu_apply(raw[i], out);\n"
          << "    printf(\"%.9g %.9g %.9g\\n\", out[0], out[1], out[2]);\n  }\n"
          << "  printf(\"%.9g\\n\", IMU_FIELD_STRENGTH);\n  return 0;\n}\n";
  { std::ofstream(dir / "main.c") << program.str(); }
  ASSERT_EQ(
      shell("cd " + q(dir) + " && cc -std=c99 -Wall -Wextra -Werror -pedantic main.c -o prog"), 0);
  ASSERT_EQ(shell("cd " + q(dir) + " && ./prog > out.txt"), 0);
  std::istringstream out(slurp(dir / "out.txt"));
  for (const auto& m : raw) {
    Eigen::Vector3d got;
    out >> got.x() >> got.y() >> got.z();
    const Eigen::Vector3d want = c.apply(m);
    // float32 arithmetic in the header: a few ulp of |raw| ~ 60 uT, well inside 1e-6 of |W(m-b)|.
    EXPECT_LT((got - want).norm() / want.norm(), 1e-6)
        << got.transpose() << " vs " << want.transpose();
  }
  double field = 0;
  out >> field;
  EXPECT_NEAR(field, c.fieldStrength, 1e-5 * c.fieldStrength);
  fs::remove_all(dir);
}

TEST(CliExportTest, EveryFormatIsWritten) {
  const auto dir = freshDir("magcal_cli_export_all");
  const auto cal = fittedCalibration(dir);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"ardupilot", "COMPASS_DIA_X,"},
      {"px4", "\tCAL_MAG0_XODIAG\t"},
      {"c-header", "magcal_soft_iron[3][3]"},
      {"matlab", "expmfs = "}};
  for (const auto& [format, marker] : expected) {
    const auto r =
        runMagcal("export " + q(cal) + " --format " + format + " -o " + q(dir / ("out." + format)));
    ASSERT_EQ(r.status, 0) << format << ": " << r.err;
    EXPECT_NE(slurp(dir / ("out." + format)).find(marker), std::string::npos) << format;
  }
  const auto r =
      runMagcal("export " + q(cal) + " --format motioncal-eeprom -o " + q(dir / "eeprom.bin"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(fs::file_size(dir / "eeprom.bin"), 68u);
  fs::remove_all(dir);
}

TEST(CliExportTest, UsageAndRefusals) {
  const auto dir = freshDir("magcal_cli_export_bad");
  const auto cal = fittedCalibration(dir);
  const auto badFormat = runMagcal("export " + q(cal) + " --format mavlink -o " + q(dir / "x"));
  EXPECT_EQ(badFormat.status, 64);
  EXPECT_NE(badFormat.err.find("ardupilot|px4|motioncal-eeprom|c-header|matlab"), std::string::npos)
      << badFormat.err;
  EXPECT_EQ(runMagcal("export " + q(cal) + " --format px4").status, 64);  // no -o
  const auto stray =
      runMagcal("export " + q(cal) + " --format matlab --sysid 2 -o " + q(dir / "x"));
  EXPECT_EQ(stray.status, 64);
  EXPECT_NE(stray.err.find("--sysid does not apply"), std::string::npos) << stray.err;

  // A calibration whose W holds a 5 deg rotation: symmetric-only targets refuse it.
  auto file = magcal::io::readCalibrationFile(cal.string());
  file.fit.calibration.softIron =
      Eigen::AngleAxisd(5.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
      file.fit.calibration.softIron;
  magcal::io::writeCalibrationFile((dir / "rotated.json").string(), file);
  const auto refused = runMagcal("export " + q(dir / "rotated.json") + " --format ardupilot -o " +
                                 q(dir / "ap.param"));
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("--drop-rotation"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "ap.param"));
  const auto dropped = runMagcal("export " + q(dir / "rotated.json") +
                                 " --format ardupilot --drop-rotation -o " + q(dir / "ap.param"));
  EXPECT_EQ(dropped.status, 0) << dropped.err;
  EXPECT_NE(dropped.err.find("5.000 deg"), std::string::npos) << dropped.err;
  EXPECT_TRUE(fs::exists(dir / "ap.param"));
  fs::remove_all(dir);
}
