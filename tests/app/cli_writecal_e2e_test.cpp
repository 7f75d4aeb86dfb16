// End to end through pseudo-terminals: `magcal write-cal` into magcal-sim (mahrs and MotionCal),
// verified by read-back; the written calibration survives a simulator restart (--flash); an
// unvalidated file is refused; a power loss in the middle of the commit leaves the old one.
#include <gtest/gtest.h>

#include "core/io/calibration_file.h"
#include "device_e2e_support.h"

namespace {

std::string writeCalFile(const std::string& dir, const std::string& name, double hardX, bool pass) {
  magcal::io::CalibrationFile file;
  file.fit.calibration.hardIron = Eigen::Vector3d(hardX, -3.25, 40.0);
  file.fit.calibration.softIron << 1.02, 0.01, -0.02, 0.01, 0.98, 0.03, -0.02, 0.03, 1.005;
  file.fit.calibration.fieldStrength = 48.5;
  file.fit.calibration.unit = "uT";
  file.outputUnit = "uT";
  file.fit.verdict.pass = pass;
  if (!pass) file.fit.verdict.reasons.push_back("coverage too low (test)");
  file.fit.sampleCount = 500;
  file.provenance.createdUtc = "2026-12-14T00:00:00Z";
  file.provenance.software = "test";
  file.provenance.inputFile = "sim.csv";
  file.provenance.inputSha256 = std::string(64, 'a');
  std::string path = dir + "/" + name;
  magcal::io::writeCalibrationFile(path, file);
  return path;
}

std::string writeCal(const e2e::Sim& sim, const std::string& protocol, const std::string& cal,
                     int* rc) {
  std::string log;
  *rc = e2e::run(e2e::bin("magcal") + " write-cal --protocol " + protocol + " --port " +
                     sim.info.at("ahrs").get<std::string>() + " --calibration " + cal,
                 &log);
  return log;
}

}  // namespace

TEST(CliWriteCalE2e, MahrsWriteIsVerifiedAndSurvivesRestart) {
  const std::string dir = e2e::tempDir(), flash = dir + "/flash.json";
  const std::string cal = writeCalFile(dir, "cal.json", 12.5, true);
  {
    e2e::Sim sim({"--ahrs", "mahrs", "--reference", "none", "--flash", flash});
    ASSERT_TRUE(sim.info.is_object());
    EXPECT_EQ(sim.info["active_generation"], 0);
    int rc = 0;
    std::string log = writeCal(sim, "mahrs", cal, &rc);
    EXPECT_EQ(rc, 0) << log;
    EXPECT_NE(log.find("verified by read-back"), std::string::npos) << log;
    EXPECT_NE(log.find("active generation 1"), std::string::npos) << log;
  }
  e2e::Sim restarted({"--ahrs", "mahrs", "--reference", "none", "--flash", flash});
  ASSERT_TRUE(restarted.info.is_object());
  EXPECT_EQ(restarted.info["active_generation"], 1);
  EXPECT_DOUBLE_EQ(restarted.info["active_calibration"]["hard_iron"][0].get<double>(), 12.5);
  EXPECT_DOUBLE_EQ(restarted.info["active_calibration"]["field_ut"].get<double>(), 48.5);
}

TEST(CliWriteCalE2e, PowerLossMidCommitLeavesTheOldCalibration) {
  const std::string dir = e2e::tempDir(), flash = dir + "/flash.json";
  const std::string oldCal = writeCalFile(dir, "old.json", 12.5, true);
  const std::string newCal = writeCalFile(dir, "new.json", -77.0, true);
  {
    e2e::Sim sim({"--ahrs", "mahrs", "--reference", "none", "--flash", flash});
    int rc = 0;
    std::string log = writeCal(sim, "mahrs", oldCal, &rc);
    ASSERT_EQ(rc, 0) << log;
  }
  {
    e2e::Sim sim({"--ahrs", "mahrs", "--reference", "none", "--flash", flash, "--faults",
                  "powerloss-commit"});
    ASSERT_TRUE(sim.info.is_object());
    int rc = 0;
    std::string log = writeCal(sim, "mahrs", newCal, &rc);
    EXPECT_EQ(rc, 1) << log;
    EXPECT_NE(log.find("commit"), std::string::npos) << log;
    EXPECT_NE(sim.nextLine().find("power loss"), std::string::npos);
  }
  e2e::Sim rebooted({"--ahrs", "mahrs", "--reference", "none", "--flash", flash});
  ASSERT_TRUE(rebooted.info.is_object());
  EXPECT_EQ(rebooted.info["active_generation"], 1);
  EXPECT_DOUBLE_EQ(rebooted.info["active_calibration"]["hard_iron"][0].get<double>(), 12.5);
}

TEST(CliWriteCalE2e, MotionCalPacketIsEchoedAndStored) {
  const std::string dir = e2e::tempDir(), flash = dir + "/flash.json";
  const std::string cal = writeCalFile(dir, "cal.json", 12.5, true);
  {
    e2e::Sim sim({"--ahrs", "motioncal", "--reference", "none", "--flash", flash});
    int rc = 0;
    std::string log = writeCal(sim, "motioncal", cal, &rc);
    EXPECT_EQ(rc, 0) << log;
    EXPECT_NE(log.find("echo matches"), std::string::npos) << log;
  }
  e2e::Sim restarted({"--ahrs", "motioncal", "--reference", "none", "--flash", flash});
  EXPECT_NEAR(restarted.info["motioncal_calibration"]["hard_iron"][0].get<double>(), 12.5, 1e-6);
}

TEST(CliWriteCalE2e, UnvalidatedCalibrationIsRefused) {
  const std::string dir = e2e::tempDir(), flash = dir + "/flash.json";
  const std::string cal = writeCalFile(dir, "bad.json", 12.5, false);
  {
    e2e::Sim sim({"--ahrs", "mahrs", "--reference", "none", "--flash", flash});
    int rc = 0;
    std::string log = writeCal(sim, "mahrs", cal, &rc);
    EXPECT_EQ(rc, 1) << log;
    EXPECT_NE(log.find("did not pass validation"), std::string::npos) << log;
  }
  e2e::Sim restarted({"--ahrs", "mahrs", "--reference", "none", "--flash", flash});
  EXPECT_EQ(restarted.info["active_generation"], 0);
}

TEST(CliWriteCalE2e, SilentPortFailsWithNoAnswer) {
  const std::string dir = e2e::tempDir();
  const std::string cal = writeCalFile(dir, "cal.json", 12.5, true);
  // The reference speaks Xsens: a mahrs request gets no mahrs answer.
  e2e::Sim sim({"--ahrs", "none", "--reference", "xsens"});
  std::string log;
  int rc = e2e::run(e2e::bin("magcal") + " write-cal --protocol mahrs --timeout-ms 300 --port " +
                        sim.info.at("reference").get<std::string>() + " --calibration " + cal,
                    &log);
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("no answer"), std::string::npos) << log;
}
