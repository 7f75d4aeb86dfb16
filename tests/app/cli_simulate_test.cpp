// magcal simulate: reproducible data with its truth, and clean failure.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"

using namespace magcal::test;
namespace fs = std::filesystem;

TEST(CliSimulateTest, WritesDataAndTruthReproducibly) {
  const auto dir = freshDir("magcal_cli_simulate");
  const std::string common = "simulate --scenario tumble --samples 300 --noise 0.5 ";
  ASSERT_EQ(runMagcal(common + "--seed 4 -o " + q(dir / "a.csv") + " --truth " + q(dir / "a.json"))
                .status,
            0);
  ASSERT_EQ(runMagcal(common + "--seed 4 -o " + q(dir / "b.csv") + " --truth " + q(dir / "b.json"))
                .status,
            0);
  ASSERT_EQ(runMagcal(common + "--seed 5 -o " + q(dir / "c.csv") + " --truth " + q(dir / "c.json"))
                .status,
            0);
  const std::string a = slurp(dir / "a.csv");
  EXPECT_EQ(a, slurp(dir / "b.csv"));
  EXPECT_NE(a, slurp(dir / "c.csv"));
  EXPECT_EQ(std::count(a.begin(), a.end(), '\n'), 301);
  EXPECT_EQ(a.substr(0, a.find('\n')),
            "sample,mx (uT),my (uT),mz (uT),acc_x (m/s^2),acc_y (m/s^2),acc_z (m/s^2),"
            "heading_deg,outlier");
  const auto truth = nlohmann::json::parse(slurp(dir / "a.json"));
  EXPECT_EQ(truth["scenario"], "tumble");
  EXPECT_EQ(truth["calibration"]["hard_iron"].size(), 3u);
  EXPECT_EQ(truth["calibration"]["soft_iron"].size(), 3u);
  EXPECT_DOUBLE_EQ(truth["calibration"]["field_strength"].get<double>(), 50.0);
  fs::remove_all(dir);
}

TEST(CliSimulateTest, UnitsAndScenarios) {
  const auto dir = freshDir("magcal_cli_simulate_units");
  ASSERT_EQ(runMagcal("simulate --scenario planar --samples 50 --unit mG -o " + q(dir / "p.csv") +
                      " --truth " + q(dir / "p.json"))
                .status,
            0);
  EXPECT_EQ(slurp(dir / "p.csv").rfind("sample,mx (mG)", 0), 0u);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "p.json"))["units_per_uT"].get<double>(), 10.0);
  fs::remove_all(dir);
}

TEST(CliSimulateTest, BadOptionsLeaveNoFiles) {
  const auto dir = freshDir("magcal_cli_simulate_bad");
  const std::string out = " -o " + q(dir / "d.csv") + " --truth " + q(dir / "t.json");
  auto r = runMagcal("simulate --scenario spin" + out);
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("unknown 'spin' (one of "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("planar, tilt30, tumble"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("family-vehicle"), std::string::npos) << r.err;
  EXPECT_EQ(runMagcal("simulate --scenario tumble --samples -3" + out).status, 64);
  EXPECT_EQ(runMagcal("simulate --scenario tumble --unit furlong" + out).status, 64);
  EXPECT_EQ(runMagcal("simulate --scenario tumble -o " + q(dir / "d.csv")).status, 64);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}

// A member of the motion family: one row per 20 ms, the seed's draw in the truth, and a lag that
// is not a whole number of samples.
TEST(CliSimulateTest, FamilyMemberWritesItsDrawAndTruth) {
  const auto dir = freshDir("magcal_cli_simulate_family");
  ASSERT_EQ(runMagcal("simulate --scenario family-walk-turns --duration 30 --seed 7 -o " +
                      q(dir / "f.csv") + " --truth " + q(dir / "f.json"))
                .status,
            0);
  const std::string data = slurp(dir / "f.csv");
  EXPECT_EQ(std::count(data.begin(), data.end(), '\n'), 1501);
  EXPECT_EQ(
      data.rfind("t,mag_x,mag_y,mag_z,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z,ref_heading_deg", 0), 0u);
  const auto truth = nlohmann::json::parse(slurp(dir / "f.json"));
  EXPECT_EQ(truth["settings"]["member"], "walk-turns");
  const double speed = truth["settings"]["speed_mps"].get<double>();
  EXPECT_GE(speed, 1.0);
  EXPECT_LE(speed, 1.6);
  const double lagSamples = truth["reference_lag_s"].get<double>() * 50.0;
  EXPECT_GT(std::abs(lagSamples - std::round(lagSamples)), 0.1);
  EXPECT_EQ(runMagcal("simulate --scenario family-jogging -o " + q(dir / "g.csv") + " --truth " +
                      q(dir / "g.json"))
                .status,
            64);
  EXPECT_FALSE(fs::exists(dir / "g.csv"));
  fs::remove_all(dir);
}
