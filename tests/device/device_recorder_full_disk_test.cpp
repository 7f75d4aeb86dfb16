// The recorder on a full disk (RLIMIT_FSIZE in a forked child, SIGXFSZ ignored, so write() fails
// with EFBIG the way it fails with ENOSPC): no exception escapes into any thread, the failure
// names the file and the reason once, the file is cut back to its last complete record, and a
// stream keeps decoding after its recording failed (what the GUI's live Record relies on). Also
// the chunk ring between the reader and the decode thread, on its own.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <thread>

#include "device/codecs/decoder.h"
#include "device/recording/recorder.h"
#include "device/recording/recording_reader.h"
#include "device/simulator/simulator.h"
#include "device/stream/chunk_ring.h"
#include "device/stream/stream_reader.h"

using namespace magcal;
using namespace magcal::device;

namespace {

std::string tempPath(const std::string& name) {
  const char* base = std::getenv("MAGCAL_TEST_OUTPUT");
  return std::string(base && *base ? base : "/tmp") + "/" + name + "_" +
         std::to_string(::getpid()) + ".rec";
}

/// Runs `body` in a child whose files may not grow beyond `limit` bytes; its exit status
/// (0 = every check inside passed; otherwise the number of the failed check).
int inLimitedChild(rlim_t limit, const std::function<int()>& body) {
  pid_t child = ::fork();
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit l{limit, limit};
    ::setrlimit(RLIMIT_FSIZE, &l);
    ::_exit(body());
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 100 + WTERMSIG(status);
}

constexpr std::size_t kChunk = 100;

}  // namespace

TEST(RecorderFullDisk, StopsWithANamedFailureAndKeepsEveryCompleteRecord) {
  const std::string path = tempPath("full_disk");
  const rlim_t limit = 16 * 1024;
  const int rc = inLimitedChild(limit, [&] {
    Recorder recorder(path, {{"p", ""}});
    std::atomic<int> calls{0};
    std::string message;
    recorder.setFailureHandler([&](const std::string& m) {
      ++calls;
      message = m;
    });
    std::vector<std::uint8_t> data(kChunk);
    for (int i = 0; i < 1000; ++i) {  // 116 kB: far past the limit; must never throw
      std::fill(data.begin(), data.end(), static_cast<std::uint8_t>(i));
      recorder.chunk(0, i * 0.001, data.data(), data.size());
      if (i % 50 == 0) recorder.flush();
    }
    recorder.flush();
    auto failure = recorder.failure();
    if (!failure) return 1;
    if (failure->find(path) == std::string::npos) return 2;
    if (failure->find("File too large") == std::string::npos) return 3;
    if (calls != 1 || message != *failure) return 4;
    if (recorder.bytesWritten() > limit) return 5;
    return 0;
  });
  ASSERT_EQ(rc, 0);
  RecordingReader reader(path);
  std::size_t n = 0;
  while (auto r = reader.next()) {
    ASSERT_EQ(r->bytes.size(), kChunk);
    EXPECT_EQ(r->bytes.front(), static_cast<std::uint8_t>(n)) << "records in order, none lost";
    EXPECT_EQ(r->bytes.back(), static_cast<std::uint8_t>(n));
    ++n;
  }
  EXPECT_EQ(reader.truncatedTail(), 0u) << "the torn last record was cut off";
  EXPECT_GT(n, 100u);
  EXPECT_LE(std::filesystem::file_size(path), limit);
  ::unlink(path.c_str());
}

TEST(RecorderFullDisk, AStreamKeepsDecodingAfterItsRecordingFailed) {
  const std::string path = tempPath("full_disk_stream");
  const int rc = inLimitedChild(8 * 1024, [&] {
    auto config = sim::defaultRig("mahrs", false, sim::Scenario::Tumble, 500.0, 5);
    config.link = sim::Link::Memory;
    sim::Simulator simulator(config);
    Recorder recorder(path, {{"sim-ahrs", "mahrs"}});
    StreamOptions o;
    o.recorder = &recorder;
    StreamReader stream(simulator.takeAhrsHostEnd(), codec::makeDecoder("mahrs"), o);
    stream.start();
    simulator.start();
    const auto t0 = std::chrono::steady_clock::now();
    while (!recorder.failure() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5))
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (!recorder.failure()) return 1;
    const std::size_t before = stream.samples().takeAll().size();
    std::this_thread::sleep_for(std::chrono::milliseconds(400));
    const std::size_t after = stream.samples().takeAll().size();
    const StreamStats st = stream.stats();
    stream.stop();
    simulator.stop();
    if (before == 0) return 2;
    if (after < 100) return 3;  // 500 Hz for 0.4 s: still decoding
    if (st.state != StreamState::Running) return 4;
    if (st.recordingFailure.find("File too large") == std::string::npos) return 5;
    if (st.counterGaps != 0) return 6;
    return 0;
  });
  EXPECT_EQ(rc, 0);
  RecordingReader reader(path);
  std::size_t n = 0;
  while (reader.next()) ++n;
  EXPECT_GT(n, 5u);
  EXPECT_EQ(reader.truncatedTail(), 0u);
  ::unlink(path.c_str());
}

TEST(ChunkRing, KeepsChunksWholeInOrderAcrossTheWrapAndReportsFull) {
  ChunkRing ring(1000, 4);
  std::uint8_t value = 0;
  std::size_t taken = 0;
  // Chunks of 300 bytes in a 1000-byte ring: the fourth cannot fit before the end and goes to the
  // start, so it is still contiguous.
  for (int round = 0; round < 20; ++round) {
    auto span = ring.writable(300);
    ASSERT_GE(span.size, 300u) << round;
    std::fill(span.data, span.data + 300, value++);
    ring.commit(300, round);
    if (round % 2 == 1) {  // take one of every two: fills up, then must report full
      ChunkRing::Chunk c;
      ASSERT_TRUE(ring.front(c));
      EXPECT_EQ(c.size, 300u);
      EXPECT_EQ(c.data[0], static_cast<std::uint8_t>(taken));
      EXPECT_EQ(c.data[299], static_cast<std::uint8_t>(taken));
      EXPECT_EQ(c.hostTime, static_cast<double>(taken));
      ring.pop();
      ++taken;
    }
    if (ring.bytesQueued() + 300 > 900) break;
  }
  EXPECT_EQ(ring.writable(300).size, 0u) << "full: the reader must wait, not overwrite";
  ChunkRing::Chunk c;
  while (ring.front(c)) {
    EXPECT_EQ(c.data[0], static_cast<std::uint8_t>(taken++));
    ring.pop();
  }
  EXPECT_EQ(taken, value);
  EXPECT_EQ(ring.bytesQueued(), 0u);
  EXPECT_GE(ring.writable(300).size, 300u);
}

TEST(ChunkRing, OneProducerOneConsumerThreadLoseNothing) {
  ChunkRing ring(4096, 64);
  constexpr std::uint32_t kTotal = 200000;
  std::thread producer([&] {
    std::uint32_t next = 0;
    while (next < kTotal) {
      auto span = ring.writable(64);
      if (span.size == 0) {
        std::this_thread::yield();
        continue;
      }
      const std::size_t count =
          std::min<std::size_t>({span.size / 4, 1 + next % 13, std::size_t{kTotal - next}});
      for (std::size_t i = 0; i < count; ++i, ++next) std::memcpy(span.data + 4 * i, &next, 4);
      ring.commit(4 * count, 0.0);
    }
  });
  std::uint32_t expected = 0;
  while (expected < kTotal) {
    ChunkRing::Chunk c;
    if (!ring.front(c)) {
      std::this_thread::yield();
      continue;
    }
    for (std::size_t i = 0; i + 4 <= c.size; i += 4) {
      std::uint32_t v;
      std::memcpy(&v, c.data + i, 4);
      ASSERT_EQ(v, expected++);
    }
    ring.pop();
  }
  producer.join();
}
