// magcal simulate: reproducible data with its truth, and clean failure.
#include <gtest/gtest.h>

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
  EXPECT_NE(r.err.find("unknown 'spin' (one of planar, tilt30, tumble"), std::string::npos)
      << r.err;
  EXPECT_EQ(runMagcal("simulate --scenario tumble --samples -3" + out).status, 64);
  EXPECT_EQ(runMagcal("simulate --scenario tumble --unit furlong" + out).status, 64);
  EXPECT_EQ(runMagcal("simulate --scenario tumble -o " + q(dir / "d.csv")).status, 64);
  EXPECT_TRUE(fs::is_empty(dir));
  fs::remove_all(dir);
}
