// WMM2025 against NOAA's published test values, and how the coefficient file is found.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/common/input_error.h"
#include "core/geomag/wmm.h"

using magcal::InputError;
using magcal::geomag::WorldMagneticModel;

namespace {

const std::string kCof = std::string(MAGCAL_RESOURCES_DIR) + "/wmm/WMM2025.COF";

struct NoaaValue {
  double year, heightKm, lat, lon, x, y, z, decl;  // nT, degrees
};

std::vector<NoaaValue> noaaValues() {
  std::ifstream in(std::string(MAGCAL_RESOURCES_DIR) + "/wmm/test-values.csv");
  std::vector<NoaaValue> values;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'd') continue;
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream fields(line);
    NoaaValue v{};
    if (fields >> v.year >> v.heightKm >> v.lat >> v.lon >> v.x >> v.y >> v.z >> v.decl)
      values.push_back(v);
  }
  return values;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST(WmmTest, ReproducesEveryNoaaTestValueToItsRounding) {
  const auto values = noaaValues();
  ASSERT_EQ(values.size(), 12u);
  const auto model = WorldMagneticModel::fromFile(kCof);
  for (const auto& v : values) {
    const auto f = model.field(v.lat, v.lon, v.heightKm * 1000.0, v.year);
    SCOPED_TRACE(testing::Message()
                 << v.year << " h=" << v.heightKm << " " << v.lat << "," << v.lon);
    // Published to 0.1 nT and 0.01 deg: agree to half the last digit.
    EXPECT_NEAR(f.x * 1000.0, v.x, 0.05 + 1e-9);
    EXPECT_NEAR(f.y * 1000.0, v.y, 0.05 + 1e-9);
    EXPECT_NEAR(f.z * 1000.0, v.z, 0.05 + 1e-9);
    EXPECT_NEAR(f.declinationDeg, v.decl, 0.005 + 1e-9);
    EXPECT_NEAR(f.total, std::sqrt(f.x * f.x + f.y * f.y + f.z * f.z), 1e-12);
    EXPECT_NEAR(std::tan(f.inclinationDeg * M_PI / 180.0), f.z / f.horizontal, 1e-9);
  }
}

TEST(WmmTest, EmbeddedCoefficientsEqualTheFile) {
  const auto fromFile = WorldMagneticModel::fromFile(kCof);
  const auto& embedded = WorldMagneticModel::embedded();
  EXPECT_EQ(embedded.epoch(), 2025.0);
  EXPECT_EQ(embedded.name(), "WMM-2025");
  const auto a = fromFile.field(52.5, 13.4, 34.0, 2026.9);
  const auto b = embedded.field(52.5, 13.4, 34.0, 2026.9);
  EXPECT_DOUBLE_EQ(a.x, b.x);
  EXPECT_DOUBLE_EQ(a.z, b.z);
  // Berlin, late 2026: |B| about 50 uT, dip about 68 deg, declination about +5 deg.
  EXPECT_NEAR(a.total, 50.0, 1.5);
  EXPECT_NEAR(a.inclinationDeg, 68.0, 1.5);
  EXPECT_NEAR(a.declinationDeg, 5.0, 1.5);
}

TEST(WmmTest, EnvironmentOverrideIsUsedAndAMissingNamedFileIsAnError) {
  const auto dir = std::filesystem::temp_directory_path() / "magcal_wmm_env_test";
  std::filesystem::create_directories(dir / "wmm");
  // A model whose main dipole is halved proves the override file was read.
  std::string text = readFile(kCof);
  const auto pos = text.find("-29351.8");
  ASSERT_NE(pos, std::string::npos);
  text.replace(pos, 8, "-14675.9");
  std::ofstream(dir / "wmm" / "WMM2025.COF") << text;
  setenv("MAGCAL_RESOURCES", dir.c_str(), 1);
  const auto overridden = WorldMagneticModel::load();
  const auto normal = WorldMagneticModel::fromFile(kCof);
  EXPECT_LT(overridden.field(0, 0, 0, 2025).total, 0.8 * normal.field(0, 0, 0, 2025).total);
  std::filesystem::remove_all(dir);
  EXPECT_THROW(WorldMagneticModel::load(), InputError);
  unsetenv("MAGCAL_RESOURCES");
  EXPECT_NO_THROW(WorldMagneticModel::load());
  EXPECT_THROW(WorldMagneticModel::load(std::string("/nonexistent/WMM.COF")), InputError);
}

TEST(WmmTest, BadCoefficientFilesNameTheLine) {
  const std::string good = readFile(kCof);
  std::string bad = good;
  bad.replace(bad.find("-1410.8"), 7, "abc");
  try {
    WorldMagneticModel::fromText(bad, "bad.cof");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("bad.cof:3"), std::string::npos);
  }
  std::string truncated = good.substr(0, good.find(" 12 12"));
  try {
    WorldMagneticModel::fromText(truncated, "short.cof");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing coefficient n=12 m=12"), std::string::npos);
  }
  EXPECT_THROW(WorldMagneticModel::fromText("", "empty.cof"), InputError);
}

TEST(WmmTest, DecimalYearFromDate) {
  using magcal::geomag::decimalYearFromDate;
  EXPECT_DOUBLE_EQ(decimalYearFromDate("2025-01-01"), 2025.0);
  EXPECT_NEAR(decimalYearFromDate("2027-07-02"), 2027.5, 0.002);
  EXPECT_NEAR(decimalYearFromDate("2028-12-31"), 2028.0 + 365.0 / 366.0, 1e-12);
  EXPECT_THROW(decimalYearFromDate("2025-02-30"), InputError);
  EXPECT_THROW(decimalYearFromDate("2025/01/01"), InputError);
  EXPECT_THROW(decimalYearFromDate("2025-01-01x"), InputError);
}
