// magcal attitude end to end: on BROAD trial 04 (optical reference in the file) the written
// quaternions give the same heading accuracy as the filter in the library, the flags and bias
// columns are there, and bad input exits 2 leaving no output.
#include <gtest/gtest.h>

#include "../core/core_heading_broad_trial.h"
#include "cli_test_support.h"
#include "core/io/table.h"

using namespace magcal::test;
namespace fs = std::filesystem;

namespace {

const char* kTrial = "04_undisturbed_slow_rotation_with_breaks_A_28p57Hz.csv";

// Body-to-NED (FRD) quaternions from OUT.csv, written in FLU -> ENU.
std::vector<Eigen::Quaterniond> readFluEnuAttitudes(const magcal::io::Table& out) {
  using namespace magcal::heading;
  const int qw = out.column("qw");
  std::vector<Eigen::Quaterniond> q;
  for (const auto& row : out.rows) {
    const Eigen::Quaterniond fluEnu(std::stod(row.cells[qw]), std::stod(row.cells[qw + 1]),
                                    std::stod(row.cells[qw + 2]), std::stod(row.cells[qw + 3]));
    q.push_back(toFrdNed(fluEnu, WorldFrame::kEnu, BodyFrame::kFlu));
  }
  return q;
}

}  // namespace

TEST(CliAttitudeTest, WritesOneAttitudePerRowAsAccurateAsTheLibrary) {
  const auto dir = freshDir("magcal_cli_attitude");
  const std::string input = std::string(MAGCAL_TEST_DATA_DIR) + "/broad/" + kTrial;
  const BroadTrial trial = readBroadTrial(kTrial);
  for (const bool offline : {false, true}) {
    const fs::path out = dir / (offline ? "offline.csv" : "realtime.csv");
    const auto r = runMagcal("attitude " + q(input) + " --frame flu --world enu -o " + q(out) +
                             (offline ? " --offline" : ""));
    ASSERT_EQ(r.status, 0) << r.err;
    const auto table = magcal::io::parseTable(slurp(out), out.string(), true);
    ASSERT_EQ(table.rows.size(), trial.samples.size());
    for (const char* c : {"t", "roll_deg", "pitch_deg", "heading_deg", "gyr_bias_x", "gyr_bias_z",
                          "at_rest", "acc_rejected", "mag_rejected", "converged"})
      EXPECT_GE(table.column(c), 0) << c;
    const HeadingError fromFile = broadHeadingError(trial, readFluEnuAttitudes(table));
    const auto library = offline ? magcal::heading::estimateAttitudeOffline(trial.samples)
                                 : magcal::heading::estimateAttitude(trial.samples);
    const HeadingError direct = broadHeadingError(trial, attitudesOf(library));
    EXPECT_NEAR(fromFile.rmseDeg, direct.rmseDeg, 1e-4);
    EXPECT_LE(fromFile.rmseDeg, offline ? 1.10 : 1.33);  // VQF's figures for trial 04
    // Trial 04 has five rests: the rest flag must be seen.
    int rests = 0;
    for (const auto& row : table.rows) rests += row.cells[table.column("at_rest")] == "1";
    EXPECT_GT(rests, 100);
  }
}

TEST(CliAttitudeTest, BadInputExitsTwoAndWritesNothing) {
  const auto dir = freshDir("magcal_cli_attitude_bad");
  const fs::path bad = dir / "bad.csv", out = dir / "out.csv";
  {
    std::ofstream f(bad);
    f << "t,mag_x,mag_y,mag_z,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n"
      << "0,20,0,40,0,0,-9.8,0,0,0\n"
      << "0.01,20,0,40,0,0,-9.8,0,zero,0\n";
  }
  auto r = runMagcal("attitude " + q(bad) + " -o " + q(out));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.csv:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gyr_y"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  {
    std::ofstream f(bad);
    f << "t,mag_x,mag_y,mag_z,acc_x,acc_y,acc_z\n0,20,0,40,0,0,-9.8\n";
  }
  r = runMagcal("attitude " + q(bad) + " -o " + q(out));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("gyr_x"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = runMagcal("attitude " + q(bad) + " -o " + q(out) + " --frame xyz");
  EXPECT_EQ(r.status, 64);
}
