// magcal apply: every input column kept, calibrated columns added, nothing written on failure.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_test_support.h"

using namespace magcal::test;
namespace fs = std::filesystem;

namespace {

std::vector<std::vector<double>> readNumbers(const std::string& csv, std::string& header) {
  std::istringstream in(csv);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

TEST(CliApplyTest, CalibratedSamplesLieOnTheSphere) {
  const auto dir = freshDir("magcal_cli_apply");
  ASSERT_EQ(runMagcal("simulate --scenario tumble --samples 800 --seed 2 -o " + q(dir / "d.csv") +
                      " --truth " + q(dir / "t.json"))
                .status,
            0);
  ASSERT_EQ(runMagcal("fit " + q(dir / "d.csv") + " -o " + q(dir / "cal.json")).status, 0);
  const auto r = runMagcal("apply " + q(dir / "cal.json") + " " + q(dir / "d.csv") + " -o " +
                           q(dir / "out.csv"));
  ASSERT_EQ(r.status, 0) << r.err;
  std::string header, inputHeader;
  const auto rows = readNumbers(slurp(dir / "out.csv"), header);
  const auto input = readNumbers(slurp(dir / "d.csv"), inputHeader);
  EXPECT_EQ(header, inputHeader + ",mx_cal,my_cal,mz_cal");
  ASSERT_EQ(rows.size(), 800u);
  const double R = nlohmann::json::parse(slurp(dir / "cal.json"))["field_strength"].get<double>();
  double sumSq = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), input[i].size() + 3);
    EXPECT_DOUBLE_EQ(rows[i][1], input[i][1]);  // input columns unchanged
    const double norm =
        std::sqrt(rows[i][9] * rows[i][9] + rows[i][10] * rows[i][10] + rows[i][11] * rows[i][11]);
    sumSq += (norm - R) * (norm - R);
  }
  EXPECT_LT(std::sqrt(sumSq / rows.size()), 0.6);  // noise 0.5 uT per axis
  EXPECT_NEAR(R, 50.0, 1.5);
  fs::remove_all(dir);
}

TEST(CliApplyTest, ConvertsAKnownInputUnit) {
  const auto dir = freshDir("magcal_cli_apply_units");
  ASSERT_EQ(runMagcal("simulate --scenario tumble --samples 500 --seed 6 -o " + q(dir / "d.csv") +
                      " --truth " + q(dir / "t.json"))
                .status,
            0);
  ASSERT_EQ(runMagcal("fit " + q(dir / "d.csv") + " -o " + q(dir / "cal.json")).status, 0);
  // The same readings in gauss: apply converts them to the calibration's uT first.
  std::string header;
  const auto input = readNumbers(slurp(dir / "d.csv"), header);
  std::ofstream gauss(dir / "g.csv");
  gauss << "mx (G),my (G),mz (G)\n";
  for (const auto& row : input)
    gauss << row[1] / 100 << ',' << row[2] / 100 << ',' << row[3] / 100 << '\n';
  gauss.close();
  ASSERT_EQ(runMagcal("apply " + q(dir / "cal.json") + " " + q(dir / "g.csv") + " -o " +
                      q(dir / "out.csv"))
                .status,
            0);
  const auto rows = readNumbers(slurp(dir / "out.csv"), header);
  ASSERT_EQ(rows.size(), 500u);
  const double norm =
      std::sqrt(rows[0][3] * rows[0][3] + rows[0][4] * rows[0][4] + rows[0][5] * rows[0][5]);
  EXPECT_NEAR(norm, 50.0, 2.5);
  fs::remove_all(dir);
}

TEST(CliApplyTest, FailuresLeaveNoOutput) {
  const auto dir = freshDir("magcal_cli_apply_bad");
  ASSERT_EQ(runMagcal("simulate --scenario tumble --samples 200 -o " + q(dir / "d.csv") +
                      " --truth " + q(dir / "t.json"))
                .status,
            0);
  ASSERT_EQ(runMagcal("fit " + q(dir / "d.csv") + " -o " + q(dir / "cal.json")).status, 0);
  // A bad cell on the last line: found only after most rows would have been written.
  std::string data = slurp(dir / "d.csv");
  std::ofstream(dir / "bad.csv") << data << "200,1,2,x,0,0,0,0,0\n";
  auto r = runMagcal("apply " + q(dir / "cal.json") + " " + q(dir / "bad.csv") + " -o " +
                     q(dir / "out.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.csv:202: column 'mz (uT)': 'x' is not a number"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
  // A calibration file with a broken key.
  auto cal = nlohmann::json::parse(slurp(dir / "cal.json"));
  cal["soft_iron"] = {{1, 0}, {0, 1}};
  std::ofstream(dir / "broken.json") << cal.dump();
  r = runMagcal("apply " + q(dir / "broken.json") + " " + q(dir / "d.csv") + " -o " +
                q(dir / "out.csv"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("broken.json: key 'soft_iron': expected 3 rows of 3 numbers"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.csv"));
  EXPECT_EQ(runMagcal("apply " + q(dir / "cal.json") + " -o " + q(dir / "out.csv")).status, 64);
  fs::remove_all(dir);
}
