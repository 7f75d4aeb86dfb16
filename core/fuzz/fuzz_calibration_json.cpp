// libFuzzer target: calibration JSON (magcal apply / write-cal / the workstation read it). What
// is accepted must survive a write and a read unchanged in its key figures.
#include "core/fuzz/fuzz_parser.h"
#include "core/io/calibration_file.h"
#include "core/io/json_text.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace magcal;
  fuzz::parseOrRefuse(data, size, [](const std::string& text) {
    const io::CalibrationFile f =
        io::calibrationFromJson(io::parseJsonText(text, "fuzz.json"), "fuzz.json");
    const io::CalibrationFile again = io::calibrationFromJson(io::toJson(f), "rewritten.json");
    fuzz::check(again.fit.calibration.hardIron == f.fit.calibration.hardIron);
    fuzz::check(again.fit.calibration.softIron == f.fit.calibration.softIron);
    fuzz::check(again.provenance.sampleCount == f.provenance.sampleCount);
  });
  return 0;
}
