// libFuzzer target: the heading-model JSON (`magcal train` writes it, `magcal evaluate --model`
// and the calibration file's "heading_model" object carry it). A model that loads must evaluate.
#include <cmath>

#include "core/evaluation/heading_comparison.h"
#include "core/fuzz/fuzz_parser.h"
#include "core/io/json_text.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace magcal;
  fuzz::parseOrRefuse(data, size, [](const std::string& text) {
    nlohmann::json j = io::parseJsonText(text, "fuzz.json");
    // A model file wraps the object, as `magcal train` writes it; a bare object is read too.
    if (j.is_object() && j.contains("heading_model")) j = j.at("heading_model");
    if (!j.is_object()) return;
    const evaluation::HeadingModels m = evaluation::headingModelsFromJson(j, "fuzz.json");
    neural::HeadingInput in;
    in.magneticHeadingDeg = 123.0;
    if (!m.network.empty()) (void)m.network.correctionDeg(in);
    (void)m.fourier.correctionDeg(123.0);
    (void)m.deviationTable.correctionDeg(123.0);
  });
  return 0;
}
