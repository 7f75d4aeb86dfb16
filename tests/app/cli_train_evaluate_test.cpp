// magcal train / evaluate end to end: simulate a walk, train on it, evaluate a second walk with the
// stored model (--json shape of the issue), and bad reference columns exit 2 with nothing written.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test_support.h"
#include "core/io/calibration_file.h"

using namespace magcal::test;
namespace fs = std::filesystem;

namespace {

// The calibration `magcal fit` would write for the simulated unit (its truth, from TRUTH.json).
void writeTruthCalibration(const fs::path& truthJson, const fs::path& calJson) {
  const auto truth = nlohmann::json::parse(slurp(truthJson));
  magcal::io::CalibrationFile file;
  auto& cal = file.fit.calibration;
  for (int i = 0; i < 3; ++i) {
    cal.hardIron[i] = truth["calibration"]["hard_iron"][i].get<double>();
    for (int j = 0; j < 3; ++j)
      cal.softIron(i, j) = truth["calibration"]["soft_iron"][i][j].get<double>();
  }
  cal.fieldStrength = truth["calibration"]["field_strength"].get<double>();
  file.outputUnit = "uT";
  file.provenance.inputFile = truthJson.string();
  file.provenance.inputSha256 = std::string(64, '0');
  file.provenance.createdUtc = magcal::io::utcNowIso8601();
  file.provenance.software = "cli_train_evaluate_test";
  magcal::io::writeCalibrationFile(calJson.string(), file);
}

std::string simulate(const fs::path& dir, const std::string& name, const std::string& more) {
  const auto r = runMagcal("simulate --scenario " + more + " -o " + q(dir / (name + ".csv")) +
                           " --truth " + q(dir / (name + ".json")));
  EXPECT_EQ(r.status, 0) << r.err;
  return (dir / (name + ".csv")).string();
}

}  // namespace

TEST(CliTrainTest, TrainsOnAWalkAndEvaluatesAnotherWithTheStoredModel) {
  const auto dir = freshDir("magcal_cli_train");
  const std::string walk = simulate(dir, "walk", "walk --duration 400 --seed 3");
  writeTruthCalibration(dir / "walk.json", dir / "cal.json");
  const auto train =
      runMagcal("train " + q(walk) + " --calibration " + q(dir / "cal.json") +
                " --hidden 10 --trainer lm --seed 2 --json -o " + q(dir / "model.json"));
  ASSERT_EQ(train.status, 0) << train.err;
  const auto held = nlohmann::json::parse(train.out);
  for (const char* m : {"none", "deviation_table", "fourier", "network"}) {
    ASSERT_TRUE(held["methods"].contains(m)) << m;
    for (const char* k : {"rms_deg", "max_abs_deg", "p95_deg", "table"})
      EXPECT_TRUE(held["methods"][m].contains(k)) << m << " " << k;
  }
  EXPECT_EQ(held["methods"]["network"]["table"].size(), 13u);
  EXPECT_NEAR(held["time_offset_s"].get<double>(), 0.27, 0.02);
  EXPECT_LT(held["methods"]["network"]["rms_deg"].get<double>(),
            0.5 * held["methods"]["deviation_table"]["rms_deg"].get<double>());
  const auto model = nlohmann::json::parse(slurp(dir / "model.json"));
  EXPECT_TRUE(model["heading_model"].contains("network"));
  EXPECT_TRUE(model["heading_model"].contains("device_array"));
  EXPECT_TRUE(model.contains("metrics"));

  // A second walk of the same unit, never seen in training: every sample is held out.
  const std::string other = simulate(dir, "other", "walk --duration 120 --seed 9 --lag 0.4");
  const auto eval = runMagcal("evaluate " + q(other) + " --calibration " + q(dir / "cal.json") +
                              " --model " + q(dir / "model.json") + " --json");
  ASSERT_EQ(eval.status, 0) << eval.err;
  const auto e = nlohmann::json::parse(eval.out);
  EXPECT_NEAR(e["time_offset_s"].get<double>(), 0.4, 0.02);
  EXPECT_LT(e["methods"]["network"]["rms_deg"].get<double>(),
            e["methods"]["deviation_table"]["rms_deg"].get<double>());
  EXPECT_LT(e["methods"]["deviation_table"]["rms_deg"].get<double>(),
            e["methods"]["none"]["rms_deg"].get<double>());
  const auto text = runMagcal("evaluate " + q(other) + " --calibration " + q(dir / "cal.json") +
                              " --model " + q(dir / "model.json"));
  EXPECT_EQ(text.status, 0);
  EXPECT_NE(text.out.find("reference"), std::string::npos);
  fs::remove_all(dir);
}

TEST(CliTrainTest, BadReferenceColumnsExitTwoAndWriteNothing) {
  const auto dir = freshDir("magcal_cli_train_bad");
  const std::string walk = simulate(dir, "walk", "walk --duration 30");
  writeTruthCalibration(dir / "walk.json", dir / "cal.json");
  const std::string text = slurp(walk);
  // Same file with the reference column constant, or named differently.
  std::istringstream in(text);
  std::ostringstream constant;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (!header) {
      // ref_heading_deg is the 11th column.
      std::size_t pos = 0;
      for (int c = 0; c < 10; ++c) pos = line.find(',', pos) + 1;
      const std::size_t end = line.find(',', pos);
      line = line.substr(0, pos) + "42" + line.substr(end);
    }
    header = false;
    constant << line << "\n";
  }
  std::ofstream(dir / "constant.csv") << constant.str();
  const std::string cal = " --calibration " + q(dir / "cal.json") + " -o " + q(dir / "m.json");
  auto r = runMagcal("train " + q(dir / "constant.csv") + cal);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'ref_heading_deg' is constant"), std::string::npos) << r.err;
  r = runMagcal("train " + q(walk) + " --reference-column xsens_heading" + cal);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing reference column 'xsens_heading'"), std::string::npos) << r.err;
  r = runMagcal("train " + q(walk) + " --trainer sgd" + cal);
  EXPECT_EQ(r.status, 64);
  r = runMagcal("evaluate " + q(walk) + " --calibration " + q(dir / "cal.json") + " --model " +
                q(dir / "cal.json"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("heading_model"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "m.json"));
  fs::remove_all(dir);
}
