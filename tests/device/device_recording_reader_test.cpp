// The recording reader refuses records whose host time replay could not wait for (NaN, negative,
// beyond a year): converting such a time to a clock duration would be undefined behaviour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/common/input_error.h"
#include "device/recording/recording_reader.h"

using namespace magcal::device;
namespace fs = std::filesystem;

namespace {

std::string recordingWithTime(double hostTime) {
  const auto path =
      fs::temp_directory_path() / ("magcal_recording_time_" + std::to_string(::getpid()));
  std::ofstream out(path, std::ios::binary);
  out << kRecordingMagic << R"({"started_utc":"2026-12-17T00:00:00Z","ports":[{"name":"a"}]})"
      << "\n";
  std::uint8_t head[kRecordHeaderSize] = {'C', 0, 0, 0, 3, 0, 0, 0};
  std::memcpy(head + 8, &hostTime, sizeof hostTime);  // little-endian host, as the recorder
  out.write(reinterpret_cast<const char*>(head), sizeof head);
  out << "abc";
  return path.string();
}

std::string firstRecord(double hostTime) {
  const std::string path = recordingWithTime(hostTime);
  try {
    RecordingReader reader(path);
    const auto r = reader.next();
    fs::remove(path);
    return r ? "read " + std::to_string(r->hostTime) : "none";
  } catch (const magcal::InputError& e) {
    fs::remove(path);
    return e.what();
  }
}

}  // namespace

TEST(RecordingReader, ReadsAPlausibleHostTime) { EXPECT_EQ(firstRecord(1.5), "read 1.500000"); }

// Older recorders could stamp a second port's record ~1 ms before the origin: it plays there.
TEST(RecordingReader, PlaysARecordStampedJustBeforeTheOriginAtTheOrigin) {
  EXPECT_EQ(firstRecord(-0.0012), "read 0.000000");
}

TEST(RecordingReader, RefusesHostTimesReplayCannotWaitFor) {
  for (double t : {std::nan(""), -1.0, 1e300, std::numeric_limits<double>::infinity()}) {
    const std::string why = firstRecord(t);
    EXPECT_NE(why.find("record at byte"), std::string::npos) << t << ": " << why;
    EXPECT_NE(why.find("host time"), std::string::npos) << t << ": " << why;
  }
}
