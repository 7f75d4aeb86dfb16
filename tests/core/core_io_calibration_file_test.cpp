// The calibration file: a full round trip, validation messages, atomic writes.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/common/input_error.h"
#include "core/io/atomic_write.h"
#include "core/io/calibration_file.h"
#include "core/io/sha256.h"

using magcal::InputError;
using namespace magcal::io;
namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  const auto dir = fs::temp_directory_path() / ("magcal_io_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

CalibrationFile sample() {
  CalibrationFile f;
  f.fit.model = magcal::FitModel::Full;
  f.fit.calibration.hardIron = {-7.2, -1.0, 58.0};
  f.fit.calibration.softIron << 1.02, 0.01, -0.02, 0.01, 0.98, 0.003, -0.02, 0.003, 1.0;
  f.fit.calibration.fieldStrength = 44.5;
  f.fit.calibration.unit = "uT";
  f.fit.residualRms = 0.61;
  f.fit.coverage.regionCounts.fill(3);
  f.fit.coverage.fraction = 0.87;
  f.fit.coverage.gapsPercent = 13.2;
  f.fit.uncertainty.hardIron = {0.05, 0.06, 0.07};
  f.fit.uncertainty.fieldStrength = 0.02;
  f.fit.uncertainty.covariance(0, 0) = 0.0025;
  f.fit.physical.scale = {1.01, 0.99, 1.0};
  f.fit.physical.alphaDeg = 0.5;
  f.fit.physical.gammaDeg = -0.3;
  f.fit.verdict.pass = false;
  f.fit.verdict.reasons = {"coverage too low: 87 % of regions"};
  f.fit.candidates.push_back({magcal::FitModel::Sphere, 0.8, 0.79, false, "worse"});
  f.fit.candidates.push_back({magcal::FitModel::Full, 0.62, 0.61, true, ""});
  f.outputUnit = "uT";
  f.expectedFieldStrength = 49.8;
  f.provenance = {"trial32.csv",
                  sha256Hex("abc"),
                  1400,
                  "2026-12-14T01:00:00Z",
                  "magcal 0.1.0",
                  std::array<double, 3>{52.5, 13.4, 34.0},
                  std::string("2026-12-14")};
  f.headingModel = nlohmann::json{{"kind", "deviation"}, {"coefficients", {1, 2, 3}}};
  return f;
}

std::string error(const nlohmann::json& j) {
  try {
    calibrationFromJson(j, "cal.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(CalibrationFileTest, Sha256MatchesTheStandardVectors) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(CalibrationFileTest, RoundTripKeepsEverything) {
  const auto dir = tempDir();
  const auto path = (dir / "cal.json").string();
  const auto original = sample();
  writeCalibrationFile(path, original);
  const auto j = nlohmann::json::parse(std::ifstream(path));
  for (const char* key :
       {"version", "hard_iron", "soft_iron", "field_strength", "model", "residual_rms", "coverage",
        "uncertainty", "physical", "verdict", "provenance", "heading_model"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["soft_iron"][0][1], 0.01);  // row-major
  EXPECT_EQ(j["soft_iron"][2][0], -0.02);
  EXPECT_EQ(j["physical"]["nonorthogonality_deg"]["alpha"], 0.5);

  const auto back = readCalibrationFile(path);
  EXPECT_EQ(back.fit.model, magcal::FitModel::Full);
  EXPECT_TRUE(back.fit.calibration.hardIron.isApprox(original.fit.calibration.hardIron));
  EXPECT_TRUE(back.fit.calibration.softIron.isApprox(original.fit.calibration.softIron));
  EXPECT_DOUBLE_EQ(back.fit.calibration.fieldStrength, 44.5);
  EXPECT_DOUBLE_EQ(back.fit.coverage.fraction, 0.87);
  EXPECT_EQ(back.fit.coverage.regionCounts[42], 3);
  EXPECT_DOUBLE_EQ(back.fit.uncertainty.covariance(0, 0), 0.0025);
  EXPECT_EQ(back.fit.verdict.reasons, original.fit.verdict.reasons);
  EXPECT_EQ(back.fit.candidates.size(), 2u);
  EXPECT_TRUE(back.fit.candidates[1].chosen);
  EXPECT_EQ(back.provenance.inputSha256, original.provenance.inputSha256);
  EXPECT_EQ(back.provenance.sampleCount, 1400u);
  ASSERT_TRUE(back.provenance.location);
  EXPECT_DOUBLE_EQ((*back.provenance.location)[1], 13.4);
  ASSERT_TRUE(back.headingModel);
  EXPECT_EQ((*back.headingModel)["kind"], "deviation");
  EXPECT_DOUBLE_EQ(*back.expectedFieldStrength, 49.8);
  fs::remove_all(dir);
}

TEST(CalibrationFileTest, ValidationNamesTheKey) {
  const auto good = toJson(sample());
  auto j = good;
  j.erase("hard_iron");
  EXPECT_EQ(error(j), "cal.json: key 'hard_iron': missing");
  j = good;
  j["soft_iron"][1] = {1, 2};
  EXPECT_EQ(error(j), "cal.json: key 'soft_iron[1]': expected an array of 3 numbers");
  j = good;
  j["soft_iron"] = {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}};
  EXPECT_NE(error(j).find("positive determinant"), std::string::npos);
  j = good;
  j["version"] = 7;
  EXPECT_NE(error(j).find("key 'version': 7 is not supported"), std::string::npos);
  j = good;
  j["coverage"] = 1.5;
  EXPECT_EQ(error(j), "cal.json: key 'coverage': must be 0..1");
  j = good;
  j["verdict"].erase("pass");
  EXPECT_EQ(error(j), "cal.json: key 'verdict.pass': missing");
  j = good;
  j["provenance"]["input_sha256"] = "xyz";
  EXPECT_NE(error(j).find("provenance.input_sha256"), std::string::npos);
  j = good;
  j["model"] = "banana";
  EXPECT_NE(error(j).find("key 'model'"), std::string::npos);
  j = good;
  j["field_strength"] = "50";
  EXPECT_EQ(error(j), "cal.json: key 'field_strength': expected a number");
}

TEST(CalibrationFileTest, SyntaxErrorsNameTheLine) {
  const auto dir = tempDir();
  const auto path = (dir / "broken.json").string();
  std::ofstream(path) << "{\n  \"version\": 1,\n  \"model\": ,\n}\n";
  try {
    readCalibrationFile(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(CalibrationFileTest, FailedWriteLeavesNothingBehind) {
  const auto dir = tempDir();
  const auto path = (dir / "out.csv").string();
  EXPECT_THROW(writeFileAtomically(path,
                                   [](std::ostream& out) {
                                     out << "half,";
                                     throw InputError("in.csv", 7, "bad cell");
                                   }),
               InputError);
  EXPECT_TRUE(fs::is_empty(dir));
  writeFileAtomically(path, "a,b\n");
  EXPECT_EQ(fs::file_size(path), 4u);
  // An existing file survives a failed rewrite unchanged.
  EXPECT_THROW(writeFileAtomically(path, [](std::ostream&) { throw std::runtime_error("x"); }),
               std::runtime_error);
  EXPECT_EQ(fs::file_size(path), 4u);
  EXPECT_THROW(writeFileAtomically((dir / "no/such/dir/x").string(), "x"), std::runtime_error);
  fs::remove_all(dir);
}
