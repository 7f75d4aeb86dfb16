// libFuzzer target: heading CSV (AHRS samples with a reference heading, `magcal train/evaluate`).
#include "core/evaluation/heading_csv.h"
#include "core/fuzz/fuzz_parser.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace magcal;
  fuzz::parseOrRefuse(data, size, [](const std::string& text) {
    const evaluation::HeadingRecording r = evaluation::parseHeadingCsv(text, "fuzz.csv");
    fuzz::check(r.mag.size() == r.t.size());
  });
  return 0;
}
