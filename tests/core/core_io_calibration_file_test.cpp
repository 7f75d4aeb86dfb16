// The calibration file: a full round trip, validation messages, atomic writes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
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

// The joint dip fit's accelerometer alignment travels in an optional block; a file without it
// (written before it existed) still reads, with the alignment unused.
TEST(CalibrationFileTest, AccelerometerAlignmentRoundTripsAndIsOptional) {
  auto original = sample();
  EXPECT_FALSE(toJson(original).contains("accelerometer_alignment"));  // not used: not written
  const auto old = calibrationFromJson(toJson(original), "old.json");
  EXPECT_FALSE(old.fit.accelerometerAlignment.used);

  auto& a = original.fit.accelerometerAlignment;
  a.used = true;
  const Eigen::Vector3d r(0.01, -0.105, 0.04);  // rad
  a.rotation = Eigen::AngleAxisd(r.norm(), r.normalized()).toRotationMatrix();
  a.rotationDeg = r * 57.29577951308232;
  a.rotationSigmaDeg = {1.84, 1.29, 2.57};
  a.dipDeg = 68.98;
  a.dipSigmaDeg = 0.70;
  a.verticalComponent = -41.2;
  a.gravity = 0.998;
  a.downweighted = 711;
  a.verticalSigma = 0.83;
  a.horizontalSigma = 0.65;
  a.verticalCorrelation = 836.3;
  a.horizontalCorrelation = 261.6;
  const auto dir = tempDir();
  const auto path = (dir / "dip.json").string();
  writeCalibrationFile(path, original);
  const auto j = nlohmann::json::parse(std::ifstream(path));
  ASSERT_TRUE(j.contains("accelerometer_alignment"));
  EXPECT_EQ(j["accelerometer_alignment"]["dip_deg"], 68.98);
  EXPECT_EQ(j["accelerometer_alignment"]["residual_sigma"]["horizontal"], 0.65);
  const auto back = readCalibrationFile(path);
  const auto& b = back.fit.accelerometerAlignment;
  EXPECT_TRUE(b.used);
  EXPECT_LT((b.rotation - a.rotation).norm(), 1e-15);
  EXPECT_LT((b.rotationDeg - a.rotationDeg).norm(), 1e-12);
  EXPECT_LT((b.rotationSigmaDeg - a.rotationSigmaDeg).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(b.dipDeg, 68.98);
  EXPECT_DOUBLE_EQ(b.dipSigmaDeg, 0.70);
  EXPECT_DOUBLE_EQ(b.verticalComponent, -41.2);
  EXPECT_DOUBLE_EQ(b.gravity, 0.998);
  EXPECT_EQ(b.downweighted, 711u);
  EXPECT_DOUBLE_EQ(b.verticalSigma, 0.83);
  EXPECT_DOUBLE_EQ(b.horizontalSigma, 0.65);
  EXPECT_DOUBLE_EQ(b.verticalCorrelation, 836.3);
  EXPECT_DOUBLE_EQ(b.horizontalCorrelation, 261.6);
  fs::remove_all(dir);

  // Validation names the key inside the block.
  const auto good = toJson(original);
  auto bad = good;
  bad["accelerometer_alignment"]["rotation"][0][0] = 2.0;
  EXPECT_NE(error(bad).find("key 'accelerometer_alignment.rotation': expected a rotation matrix"),
            std::string::npos)
      << error(bad);
  bad = good;
  bad["accelerometer_alignment"].erase("dip_deg");
  EXPECT_EQ(error(bad), "cal.json: key 'accelerometer_alignment.dip_deg': missing");
  bad = good;
  bad["accelerometer_alignment"]["dip_deg"] = 120;
  EXPECT_EQ(error(bad), "cal.json: key 'accelerometer_alignment.dip_deg': must be 0..90");
  bad = good;
  bad["accelerometer_alignment"]["residual_sigma"]["vertical"] = -1;
  EXPECT_NE(error(bad).find("non-negative"), std::string::npos) << error(bad);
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

TEST(CalibrationFileTest, KeepRejectionAndHeadingPartsRoundTrip) {
  const auto dir = tempDir();
  const auto path = (dir / "keep.json").string();
  auto original = sample();
  original.fit.model = magcal::FitModel::Keep;
  original.fit.verdict.pass = true;
  original.fit.verdict.reasons.clear();
  original.fit.verdict.summary = "PASS: no recalibration needed (keep the current calibration)";
  original.fit.heading = {0.1, 0.2, 0.3, 0.374};
  original.fit.predictedHeadingErrorDeg = 0.374;
  auto& x = original.fit.rejection;
  x.robust = true;
  x.count = 30;
  x.fraction = 0.03;
  x.rangesInSeconds = true;
  x.ranges = {{30.0, 32.9, 30}};
  original.fit.candidates[0].headingChangeDeg = 1.5;
  original.fit.candidates[0].gyroHeadingRmsDeg = 4.43;
  original.fit.candidates[0].gyroHeadingT = -2.6;
  writeCalibrationFile(path, original);
  const auto back = readCalibrationFile(path);
  EXPECT_EQ(back.fit.model, magcal::FitModel::Keep);
  EXPECT_EQ(back.fit.verdict.summary, original.fit.verdict.summary);
  EXPECT_DOUBLE_EQ(back.fit.heading.coverageDeg, 0.2);
  EXPECT_DOUBLE_EQ(back.fit.rejection.fraction, 0.03);
  EXPECT_DOUBLE_EQ(back.fit.rejection.failAbove, 0.175);  // the limits travel with the file
  ASSERT_EQ(back.fit.rejection.ranges.size(), 1u);
  EXPECT_DOUBLE_EQ(back.fit.rejection.ranges[0].end, 32.9);
  EXPECT_TRUE(back.fit.rejection.rangesInSeconds);
  EXPECT_DOUBLE_EQ(back.fit.candidates[0].headingChangeDeg, 1.5);
  EXPECT_EQ(back.fit.candidates[0].gyroHeadingRmsDeg, 4.43);
  EXPECT_EQ(back.fit.candidates[0].gyroHeadingT, -2.6);
  EXPECT_FALSE(back.fit.candidates[1].gyroHeadingRmsDeg);  // no gyroscope: no key, none read

  // A broken limit is refused with the key named.
  auto j = nlohmann::json::parse(std::ifstream(path));
  j["rejection"]["warn_above"] = 0.5;
  { std::ofstream(path) << j.dump(); }
  try {
    readCalibrationFile(path);
    ADD_FAILURE() << "accepted warn_above > fail_above";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rejection"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
