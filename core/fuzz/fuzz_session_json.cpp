// libFuzzer target: the workstation's session file (File > Open session, `magcal report`). What
// is accepted must survive a write and a read unchanged in what a technician continues from.
#include "core/fuzz/fuzz_parser.h"
#include "core/io/json_text.h"
#include "core/io/session_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace magcal;
  fuzz::parseOrRefuse(data, size, [](const std::string& text) {
    const io::SessionFile s =
        io::sessionFromJson(io::parseJsonText(text, "fuzz.json"), "fuzz.json");
    const io::SessionFile again = io::sessionFromJson(io::toJson(s), "rewritten.json");
    fuzz::check(again.raw.size() == s.raw.size() && again.acc.size() == s.acc.size());
    fuzz::check(again.recording.t.size() == s.recording.t.size());
    fuzz::check(again.calibration.has_value() == s.calibration.has_value());
    fuzz::check(again.ahrs == s.ahrs && again.reference == s.reference);
    if (s.calibration)
      fuzz::check(again.calibration->fit.calibration.hardIron ==
                  s.calibration->fit.calibration.hardIron);
  });
  return 0;
}
