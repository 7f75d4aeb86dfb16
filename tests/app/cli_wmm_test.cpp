// magcal wmm: NOAA's values through the command line, and its usage errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"

using namespace magcal::test;

TEST(CliWmmTest, PrintsNoaaTestValuesAsJson) {
  const auto r = runMagcal("wmm --location 80,0 --date 2025-01-01 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["x_uT"].get<double>(), 6.5216, 0.00006);
  EXPECT_NEAR(j["y_uT"].get<double>(), 0.1459, 0.00006);
  EXPECT_NEAR(j["z_uT"].get<double>(), 54.7915, 0.00006);
  EXPECT_NEAR(j["declination_deg"].get<double>(), 1.28, 0.006);
  // 100 km altitude, southern point (NOAA: 5907.6, 14780.3, -49540.7 nT).
  const auto high = runMagcal("wmm --location=-80,240,100000 --date 2025-01-01 --json");
  ASSERT_EQ(high.status, 0) << high.err;
  EXPECT_NEAR(nlohmann::json::parse(high.out)["z_uT"].get<double>(), -49.5407, 0.00006);
}

TEST(CliWmmTest, ReadableOutputNamesTheElements) {
  const auto r = runMagcal("wmm --location 52.52,13.40,34 --date 2026-12-14");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("inclination"), std::string::npos);
  EXPECT_NE(r.out.find("declination"), std::string::npos);
  EXPECT_NE(r.out.find("total F"), std::string::npos);
}

TEST(CliWmmTest, BadArgumentsAreUsageErrors) {
  auto r = runMagcal("wmm --location 95,0 --date 2025-01-01");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("latitude"), std::string::npos) << r.err;
  r = runMagcal("wmm --location 10,abc");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("'abc' is not a number"), std::string::npos) << r.err;
  r = runMagcal("wmm --location 10,20 --date 2025-13-01");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("2025-13-01"), std::string::npos) << r.err;
  EXPECT_EQ(runMagcal("wmm --date 2025-01-01").status, 64);
  r = runMagcal("wmm --location 10,20 --date 2031-06-01");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.err.find("outside WMM2025"), std::string::npos);
}

TEST(CliWmmTest, CoefficientFileLookup) {
  // A MAGCAL_RESOURCES without the file is an error naming the path, not a silent fallback.
  const auto dir = freshDir("magcal_wmm_env");
  auto r = runMagcal("wmm --location 10,20 --date 2025-06-01", "MAGCAL_RESOURCES=" + q(dir));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find((dir / "wmm/WMM2025.COF").string()), std::string::npos) << r.err;
  r = runMagcal("wmm --location 10,20 --date 2025-06-01 --wmm-file " + q(dir / "none.cof"));
  EXPECT_EQ(r.status, 2);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(runMagcal("wmm --location 10,20 --date 2025-06-01 --wmm-file '" +
                      std::string(MAGCAL_RESOURCES_DIR) + "/wmm/WMM2025.COF'")
                .status,
            0);
}
