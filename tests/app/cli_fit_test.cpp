// magcal fit end to end: simulated truth recovered through files, real recordings, bad input.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "core/simulation/calibration_scenario.h"

using namespace magcal::test;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const std::string kData = MAGCAL_TEST_DATA_DIR;

Eigen::Vector3d vec(const json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}
Eigen::Matrix3d mat(const json& j) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = j[r][c].get<double>();
  return m;
}

class CliFitTest : public testing::Test {
 protected:
  void SetUp() override { dir = freshDir("magcal_cli_fit"); }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
  // Writes `text` to dir/name and checks that fitting it fails with exit 2, the message, and
  // no calibration file.
  void expectBadInput(const std::string& name, const std::string& text,
                      const std::string& message) {
    std::ofstream(dir / name) << text;
    const auto r = runMagcal("fit " + q(dir / name) + " -o " + q(dir / "cal.json"));
    EXPECT_EQ(r.status, 2) << name << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << name << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir / "cal.json")) << name;
  }
};

std::string sphereCsv(int n) {
  std::string s = "mx,my,mz\n";
  for (int i = 0; i < n; ++i) {
    const double t = 0.7 * i, p = 0.31 * i;
    s += std::to_string(20 + 40 * std::cos(t) * std::cos(p)) + "," +
         std::to_string(-5 + 40 * std::sin(t) * std::cos(p)) + "," +
         std::to_string(3 + 40 * std::sin(p)) + "\n";
  }
  return s;
}

}  // namespace

TEST_F(CliFitTest, RecoversTheSimulatedTruthThroughFiles) {
  ASSERT_EQ(runMagcal("simulate --scenario tumble --samples 1000 --seed 3 -o " + q(dir / "d.csv") +
                      " --truth " + q(dir / "t.json"))
                .status,
            0);
  const auto r = runMagcal("fit " + q(dir / "d.csv") + " --model full -o " + q(dir / "cal.json"));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("wrote"), std::string::npos);
  const auto cal = json::parse(slurp(dir / "cal.json"));
  const auto truth = json::parse(slurp(dir / "t.json"))["calibration"];
  for (const char* key :
       {"version", "hard_iron", "soft_iron", "field_strength", "model", "residual_rms", "coverage",
        "uncertainty", "physical", "verdict", "provenance"})
    EXPECT_TRUE(cal.contains(key)) << key;
  EXPECT_EQ(cal["model"], "full");
  EXPECT_EQ(cal["output_unit"], "uT");
  EXPECT_TRUE(cal["verdict"]["pass"].get<bool>());
  EXPECT_GT(cal["coverage"].get<double>(), 0.95);
  EXPECT_EQ(cal["provenance"]["sample_count"], 1000);
  EXPECT_EQ(cal["provenance"]["input_sha256"].get<std::string>().size(), 64u);
  const Eigen::Vector3d b = vec(cal["hard_iron"]), bTrue = vec(truth["hard_iron"]);
  const Eigen::Vector3d sigma = vec(cal["uncertainty"]["hard_iron"]);
  for (int a = 0; a < 3; ++a) {
    EXPECT_GT(sigma[a], 0.0);
    EXPECT_LT(std::abs(b[a] - bTrue[a]), 4.0 * sigma[a] + 1e-9) << "axis " << a;
  }
  // W and R are fixed only together (W (m - b) on a sphere of radius R): compare W / R.
  const double R = cal["field_strength"].get<double>();
  const double rTrue = truth["field_strength"].get<double>();
  EXPECT_LT((mat(cal["soft_iron"]) / R - mat(truth["soft_iron"]) / rTrue).norm() * rTrue, 0.02);
  // --json prints the same file on stdout.
  const auto j =
      runMagcal("fit " + q(dir / "d.csv") + " --model full --json -o " + q(dir / "cal2.json"));
  ASSERT_EQ(j.status, 0) << j.err;
  EXPECT_EQ(json::parse(j.out)["hard_iron"], json::parse(slurp(dir / "cal2.json"))["hard_iron"]);
}

TEST_F(CliFitTest, RobustOptionSurvivesOutliers) {
  ASSERT_EQ(runMagcal("simulate --scenario tumble --samples 1000 --seed 8 --outliers 0.05 -o " +
                      q(dir / "d.csv") + " --truth " + q(dir / "t.json"))
                .status,
            0);
  const auto r =
      runMagcal("fit " + q(dir / "d.csv") + " --robust --model full -o " + q(dir / "cal.json"));
  ASSERT_LE(r.status, 1) << r.err;
  const auto cal = json::parse(slurp(dir / "cal.json"));
  EXPECT_TRUE(cal["robust"].get<bool>());
  EXPECT_GT(cal["solver"]["outliers_downweighted"].get<int>(), 20);
  const Eigen::Vector3d bTrue = vec(json::parse(slurp(dir / "t.json"))["calibration"]["hard_iron"]);
  EXPECT_LT((vec(cal["hard_iron"]) - bTrue).norm(), 0.3);  // 30 uT outliers on 5 % of samples
}

TEST_F(CliFitTest, InputUnitsAndFormats) {
  // Magneto "x y z" text and a MotionCal Raw: log of the same simulated session in mG.
  magcal::sim::ScenarioOptions s;
  s.samples = 600;
  s.seed = 9;
  s.unit = "mG";
  s.unitsPerMicrotesla = 10.0;
  const auto data = magcal::sim::simulate(s);
  std::ofstream xyz(dir / "magneto.txt"), raw(dir / "motioncal.log"), mg(dir / "mg.csv");
  mg << "mag_x (mG),mag_y (mG),mag_z (mG)\n";
  raw << "MotionCal capture\n";
  for (const auto& m : data.mag) {
    xyz << m.x() << ' ' << m.y() << '\t' << m.z() << '\n';
    mg << m.x() << ',' << m.y() << ',' << m.z() << '\n';
    // MotionCal counts are 0.1 uT = 1 mG.
    raw << "Raw:0,0,8192,0,0,0," << std::lround(m.x()) << ',' << std::lround(m.y()) << ','
        << std::lround(m.z()) << "\r\n";
  }
  xyz.close(), raw.close(), mg.close();
  const Eigen::Vector3d bTrue = data.truth.hardIron;  // mG

  auto r = runMagcal("fit " + q(dir / "mg.csv") + " -o " + q(dir / "mg.json"));
  ASSERT_LE(r.status, 1) << r.err;
  auto cal = json::parse(slurp(dir / "mg.json"));
  EXPECT_EQ(cal["input_unit"], "mG");
  EXPECT_EQ(cal["output_unit"], "uT");
  // Output in uT; R differs from 50 by the model's overall scale (W is pinned, not R).
  EXPECT_NEAR(cal["field_strength"].get<double>(), 50.0, 3.0);
  EXPECT_LT((vec(cal["hard_iron"]) - bTrue).norm(), 5.0);  // raw units, mG

  r = runMagcal("fit " + q(dir / "motioncal.log") + " -o " + q(dir / "mc.json"));
  ASSERT_LE(r.status, 1) << r.err;
  cal = json::parse(slurp(dir / "mc.json"));
  EXPECT_EQ(cal["input_unit"], "uT");
  EXPECT_LT((vec(cal["hard_iron"]) - bTrue / 10.0).norm(), 0.5);

  // Unknown unit: with a location the WMM field scales the output to uT.
  r = runMagcal("fit " + q(dir / "magneto.txt") + " --location 52.52,13.4 --date 2026-12-14 -o " +
                q(dir / "xyz.json"));
  ASSERT_LE(r.status, 1) << r.err;
  cal = json::parse(slurp(dir / "xyz.json"));
  EXPECT_EQ(cal["input_unit"], "unknown");
  EXPECT_EQ(cal["output_unit"], "uT");
  const double wmm = cal["expected_field"]["field_strength_uT"].get<double>();
  EXPECT_NEAR(wmm, 50.0, 1.5);
  EXPECT_NEAR(cal["field_strength"].get<double>(), wmm, 1e-6 * wmm);
  EXPECT_LT((vec(cal["hard_iron"]) - bTrue).norm(), 5.0);
  EXPECT_NE(r.out.find("looks like mG"), std::string::npos) << r.out;
}

TEST_F(CliFitTest, RealRecordings) {
  // CK-Explorer: raw gauss, no unit in the file; ellipsoid axis ratio about 1.09.
  auto r = runMagcal("fit '" + kData + "/ck-explorer/acc_mag_log.csv' --model full -o " +
                     q(dir / "ck.json"));
  ASSERT_LE(r.status, 1) << r.err;
  auto cal = json::parse(slurp(dir / "ck.json"));
  EXPECT_EQ(cal["output_unit"], "unknown");
  EXPECT_NEAR(cal["field_strength"].get<double>(), 0.309, 0.02);
  EXPECT_LT((vec(cal["hard_iron"]) - Eigen::Vector3d(0.150, 0.387, -0.058)).norm(), 0.02);
  const auto ev =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(mat(cal["soft_iron"])).eigenvalues();
  EXPECT_NEAR(ev.maxCoeff() / ev.minCoeff(), 1.09, 0.04);
  // x-io Fusion: never turned over, so the coverage is partial and the fit says so.
  r = runMagcal("fit '" + kData + "/xio-fusion/sensor_data.csv' -o " + q(dir / "xio.json"));
  ASSERT_LE(r.status, 1) << r.err;
  cal = json::parse(slurp(dir / "xio.json"));
  EXPECT_LT(cal["coverage"].get<double>(), 0.7);
  std::string said = cal["verdict"]["reasons"].dump() + cal["verdict"]["warnings"].dump();
  std::transform(said.begin(), said.end(), said.begin(), ::tolower);
  EXPECT_NE(said.find("coverage"), std::string::npos) << said;
  // BROAD trial 01: already calibrated, uT from the file's comment.
  r = runMagcal("fit '" + kData + "/broad/01_undisturbed_slow_rotation_A_28p57Hz.csv' -o " +
                q(dir / "broad.json"));
  ASSERT_LE(r.status, 1) << r.err;
  cal = json::parse(slurp(dir / "broad.json"));
  EXPECT_EQ(cal["input_unit"], "uT");
  EXPECT_NEAR(cal["field_strength"].get<double>(), 44.1, 1.5);
}

TEST_F(CliFitTest, BadInputNamesFileLineAndProblemAndWritesNothing) {
  const std::string good = sphereCsv(40);
  std::string text = good;
  text.insert(text.find('\n', text.find('\n') + 1) + 1, "1.0,abc,2.0\n");
  expectBadInput("cell.csv", text, "cell.csv:3: column 'my': 'abc' is not a number");
  text = good;
  text.insert(text.find('\n') + 1, "1.0,NaN,2.0\n");
  expectBadInput("nan.csv", text, "nan.csv:2: column 'my': 'NaN' is not a finite number");
  expectBadInput("column.csv", "mx,my,temp\n1,2,3\n", "column.csv:1: missing magnetometer column");
  expectBadInput("few.csv", sphereCsv(4), "few.csv:5: too few samples: 4");
  std::string same = "mx,my,mz\n";
  for (int i = 0; i < 40; ++i) same += "1,2,3\n";
  expectBadInput("same.csv", same, "same.csv: all 40 samples (lines 2-41) are identical");
  std::string line = "mx,my,mz\n";
  for (int i = 0; i < 40; ++i) line += std::to_string(i) + ",1," + std::to_string(2 * i) + "\n";
  expectBadInput("line.csv", line, "lie on one line");
  auto r = runMagcal("fit " + q(dir / "missing.csv") + " -o " + q(dir / "cal.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.csv: cannot open file"), std::string::npos) << r.err;
  // Usage errors.
  std::ofstream(dir / "good.csv") << good;
  EXPECT_EQ(runMagcal("fit " + q(dir / "good.csv")).status, 64);
  EXPECT_EQ(runMagcal("fit " + q(dir / "good.csv") + " --model banana -o x.json").status, 64);
  EXPECT_EQ(runMagcal("fit " + q(dir / "good.csv") + " --location 91,0 -o x.json").status, 64);
  EXPECT_FALSE(fs::exists(dir / "cal.json"));
  EXPECT_FALSE(fs::exists("x.json"));
}
