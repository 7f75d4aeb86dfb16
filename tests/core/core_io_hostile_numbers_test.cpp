// Numbers in user files that used to be converted unchecked (found by the file-parser fuzzers and
// UBSan): counts like 1e300 or 2^32 + 1, network layer sizes of 1e9, Fourier orders of 1e300. Each
// must be an InputError naming the key, never undefined behaviour or a huge allocation.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/input_error.h"
#include "core/evaluation/heading_comparison.h"
#include "core/io/calibration_file.h"
#include "core/io/json_text.h"

using magcal::InputError;
using nlohmann::json;

namespace {

// The fuzzers' seeds: complete, valid files.
json seed(const std::string& name) {
  std::ifstream in(std::string(MAGCAL_TEST_DATA_DIR) + "/../../core/fuzz/seeds/" + name);
  std::stringstream text;
  text << in.rdbuf();
  return json::parse(text.str());
}

std::string refusal(const json& calibration) {
  try {
    (void)magcal::io::calibrationFromJson(calibration, "cal.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

std::string modelRefusal(const json& model) {
  try {
    (void)magcal::evaluation::headingModelsFromJson(model, "model.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

}  // namespace

TEST(HostileNumbers, CalibrationCountsOutsideTheirRangeNameTheKey) {
  const json good = seed("calibration_json/full_with_alignment.json");
  ASSERT_EQ(refusal(good), "accepted");
  const std::vector<std::pair<json::json_pointer, json>> cases = {
      {json::json_pointer("/provenance/sample_count"), 1e300},
      {json::json_pointer("/provenance/sample_count"), -1},
      {json::json_pointer("/provenance/sample_count"), 2.5},
      {json::json_pointer("/solver/iterations"), 1e300},
      {json::json_pointer("/solver/iterations"), 3e9},
      {json::json_pointer("/solver/outliers_downweighted"), 1e20},
      {json::json_pointer("/accelerometer_alignment/downweighted"), 1e300},
      {json::json_pointer("/coverage_detail/region_counts/0"), 3000000000LL},
      {json::json_pointer("/version"), 4294967297LL},
      {json::json_pointer("/version"), 18446744073709551615ULL},
  };
  for (const auto& [where, value] : cases) {
    json bad = good;
    bad[where] = value;
    const std::string why = refusal(bad);
    std::string key = where.to_string().substr(1);
    std::replace(key.begin(), key.end(), '/', '.');
    if (key.rfind("coverage_detail.region_counts", 0) == 0) key = "coverage_detail.region_counts";
    EXPECT_NE(why.find("key '" + key + "'"), std::string::npos)
        << where.to_string() << " = " << value.dump() << ": " << why;
  }
}

TEST(HostileNumbers, ModelSizesAreRefusedBeforeAnythingIsAllocated) {
  const json good = seed("heading_model/network_4_3_1.json").at("heading_model");
  ASSERT_EQ(modelRefusal(good), "accepted");
  const std::vector<std::pair<json::json_pointer, json>> cases = {
      {json::json_pointer("/network/network/sizes"), json{4, 1000000000, 1}},
      {json::json_pointer("/network/network/sizes"), json{4, 1e300, 1}},
      {json::json_pointer("/network/network/sizes"), json{4, 4096, 4096, 4096, 4096, 1}},
      {json::json_pointer("/network/network/sizes"), json{4, -3, 1}},
      {json::json_pointer("/network/network/activations"), "tanh"},
      {json::json_pointer("/network/network/parameters/0"),
       std::numeric_limits<double>::infinity()},
      {json::json_pointer("/network/input_std/2"), 0.0},
      {json::json_pointer("/fourier/order"), 1e300},
      {json::json_pointer("/fourier/order"), 2147483647},
      {json::json_pointer("/deviation_table/order"), "two"},
  };
  for (const auto& [where, value] : cases) {
    json bad = good;
    bad[where] = value;
    const std::string why = modelRefusal(bad);
    EXPECT_EQ(why.rfind("model.json: heading_model: ", 0), 0u)
        << where.to_string() << " = " << value.dump() << ": " << why;
  }
}

TEST(HostileNumbers, ANumberBeyondEveryDoubleIsInvalidJsonOnItsLine) {
  // nlohmann throws out_of_range, not parse_error, for it (found by fuzz_heading_model).
  try {
    (void)magcal::io::parseJsonText("{\"version\": 1,\n \"hard_iron\": [1E4426900707, 0, 0]}",
                                    "cal.json");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("not valid JSON"), std::string::npos) << e.what();
  }
}
