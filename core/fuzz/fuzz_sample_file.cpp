// libFuzzer target: sample files users fit from (CSV with a header, Magneto "x y z" text,
// MotionCal Raw: logs), through the table reader and the magnetometer reader.
#include "core/fuzz/fuzz_parser.h"
#include "core/io/magnetometer_reader.h"
#include "core/io/table.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace magcal;
  fuzz::parseOrRefuse(data, size, [](const std::string& text) {
    const io::Table t = io::parseTable(text, "fuzz.csv", true);
    for (const auto& row : t.rows) fuzz::check(row.cells.size() == t.columns.size());
  });
  fuzz::parseOrRefuse(
      data, size, [](const std::string& text) { (void)io::parseTable(text, "fuzz.txt", false); });
  fuzz::parseOrRefuse(data, size, [](const std::string& text) {
    const io::MagnetometerData d = io::parseMagnetometer(text, "fuzz.csv");
    fuzz::check(d.mag.size() == d.lines.size() && d.mag.size() >= 10);
    fuzz::check(d.acc.empty() || d.acc.size() == d.mag.size());
    for (const auto& m : d.mag) fuzz::check(m.allFinite());
  });
  // As `magcal apply` reads: any count, no geometry check.
  fuzz::parseOrRefuse(data, size, [](const std::string& text) {
    io::ReadOptions lenient;
    lenient.minSamples = 1;
    lenient.checkGeometry = false;
    (void)io::parseMagnetometer(text, "fuzz.csv", lenient);
  });
  return 0;
}
