// magcal fit with gyroscope and time columns: BROAD trial 32's hard-iron segment (40-89 s) gets
// its centre from rotation as well; deg/s columns are converted; without time it says why.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cli_test_support.h"

using namespace magcal::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kTrial32 =
    std::string(MAGCAL_TEST_DATA_DIR) + "/broad/32_disturbed_attached_magnet_1cm_28p57Hz.csv";

// The 40-89 s rows of trial 32 with the header `header`; gyro columns (7..9) times `gyroScale`.
std::string segment(const std::string& header, double gyroScale = 1.0) {
  std::ifstream in(kTrial32);
  std::string line, out = header + "\n";
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 't') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    const double t = std::stod(cells[0]);
    if (t < 40 || t > 89) continue;
    for (int k = 7; k < 10; ++k) cells[k] = std::to_string(std::stod(cells[k]) * gyroScale);
    for (std::size_t k = 0; k < 10; ++k) out += cells[k] + (k + 1 < 10 ? "," : "\n");
  }
  return out;
}

Eigen::Vector3d hardIronOf(const fs::path& cal) {
  const auto j = json::parse(slurp(cal))["hard_iron"];
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

class CliFitGyroTest : public testing::Test {
 protected:
  void SetUp() override { dir = freshDir("magcal_cli_fit_gyro"); }
  void TearDown() override { fs::remove_all(dir); }
  RunResult fit(const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return runMagcal("fit " + q(dir / name) + " -o " + q(dir / (name + ".json")));
  }
  fs::path dir;
};

const std::string kHeader = "t_s,mag_x,mag_y,mag_z,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z";

TEST_F(CliFitGyroTest, Trial32SegmentTakesTheCentreFromRotation) {
  const auto with = fit("with.csv", segment(kHeader));
  ASSERT_EQ(with.status, 0) << with.out << with.err;
  EXPECT_NE(with.out.find("hard iron prior from the gyroscope"), std::string::npos) << with.out;
  const auto without = fit("without.csv", segment("t_s,mag_x,mag_y,mag_z,acc_x,acc_y,acc_z,p,q,r"));
  ASSERT_EQ(without.status, 0) << without.out << without.err;
  EXPECT_EQ(without.out.find("gyroscope"), std::string::npos) << without.out;
  // The oracle centre (tests/core DISABLED_BroadTrial32Floor) is (-6.49, -1.25, 58.22); the
  // sphere alone finds (-7.07, -0.93, 58.01).
  const Eigen::Vector3d oracle(-6.49, -1.25, 58.22);
  const Eigen::Vector3d b = hardIronOf(dir / "with.csv.json");
  const Eigen::Vector3d sphere = hardIronOf(dir / "without.csv.json");
  EXPECT_LT((b - oracle).norm(), 0.5);
  EXPECT_LT((b - oracle).norm(), (sphere - oracle).norm() - 0.2);
}

TEST_F(CliFitGyroTest, DegreesPerSecondColumnsAreConverted) {
  ASSERT_EQ(fit("rad.csv", segment(kHeader)).status, 0);
  const auto deg =
      fit("deg.csv", segment("Time (s),mag_x,mag_y,mag_z,acc_x,acc_y,acc_z,Gyroscope X (deg/s),"
                             "Gyroscope Y (deg/s),Gyroscope Z (deg/s)",
                             180.0 / M_PI));
  ASSERT_EQ(deg.status, 0) << deg.out << deg.err;
  EXPECT_LT((hardIronOf(dir / "deg.csv.json") - hardIronOf(dir / "rad.csv.json")).norm(), 0.01);
}

TEST_F(CliFitGyroTest, GyroscopeWithoutTimeIsNotUsedAndSaysWhy) {
  const auto r =
      fit("notime.csv", segment("n,mag_x,mag_y,mag_z,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("no time column"), std::string::npos) << r.out;
  EXPECT_LT((hardIronOf(dir / "notime.csv.json") - Eigen::Vector3d(-7.07, -0.93, 58.01)).norm(),
            0.05);
}

}  // namespace
