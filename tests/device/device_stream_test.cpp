// Reader threads end to end in-process: decoded samples equal what the simulator sent, faults are
// counted and never let a damaged sample through, a vanished device is reported within a second
// with the data kept, and raw recordings survive a killed recorder and replay at either speed.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>

#include "core/common/input_error.h"
#include "device/recording/recorder.h"
#include "device/recording/recording_reader.h"
#include "device/simulator/simulator.h"
#include "device/stream/stream_reader.h"
#include "device/transport/open_transport.h"
#include "device/transport/replay_transport.h"

using namespace magcal;
using namespace magcal::device;

namespace {

struct Truth {
  std::mutex mutex;
  std::map<std::uint32_t, Sample> byCounter;
  void add(const Sample& s) {
    std::lock_guard<std::mutex> lock(mutex);
    byCounter[*s.counter] = s;
  }
};

sim::SimulatorConfig memoryRig(double rate, const std::string& faults = "") {
  auto config = sim::defaultRig("mahrs", false, sim::Scenario::Tumble, rate, 11);
  config.link = sim::Link::Memory;
  if (!faults.empty()) config.faults = sim::parseFaults(faults);
  return config;
}

std::size_t expectSamplesMatchTruth(const std::vector<Sample>& got, Truth& truth) {
  std::lock_guard<std::mutex> lock(truth.mutex);
  std::size_t mismatches = 0;
  for (const auto& s : got) {
    auto it = truth.byCounter.find(*s.counter);
    if (it == truth.byCounter.end() || *s.mag != *it->second.mag || *s.acc != *it->second.acc ||
        *s.gyr != *it->second.gyr || s.deviceTime != it->second.deviceTime) {
      if (mismatches == 0 && it != truth.byCounter.end())
        std::printf("counter %u: got mag %.9g dt %.9g, sent mag %.9g dt %.9g\n", *s.counter,
                    (*s.mag)[0], s.deviceTime, (*it->second.mag)[0], it->second.deviceTime);
      ++mismatches;
    }
  }
  return mismatches;
}

// Streams the simulated mahrs AHRS through a memory link into a reader for `runMs`, recording
// what was sent in `truth`; `drainMs` lets the reader empty the link after the simulator stops.
struct RigRun {
  std::vector<Sample> samples;
  StreamStats stats;
};
RigRun runMahrsRig(double rate, const std::string& faults, Truth& truth, int runMs,
                   int drainMs = 0) {
  auto config = memoryRig(rate, faults);
  config.ahrsTruth = [&](const Sample& s) { truth.add(s); };
  sim::Simulator simulator(config);
  StreamReader stream(simulator.takeAhrsHostEnd(), codec::makeDecoder("mahrs"));
  stream.start();
  simulator.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(runMs));
  simulator.stop();
  if (drainMs > 0) std::this_thread::sleep_for(std::chrono::milliseconds(drainMs));
  stream.stop();
  return {stream.samples().takeAll(), stream.stats()};
}

std::string tempPath(const char* stem) {
  char path[128];
  std::snprintf(path, sizeof path, "/tmp/magcal-%s-%d-XXXXXX", stem, static_cast<int>(::getpid()));
  int fd = ::mkstemp(path);
  ::close(fd);
  ::unlink(path);
  return path;
}

}  // namespace

TEST(DeviceStream, DecodedSamplesEqualWhatWasSent) {
  Truth truth;
  const auto [got, st] = runMahrsRig(200, "", truth, 1300, 100);
  ASSERT_GE(got.size(), 150u);
  EXPECT_EQ(expectSamplesMatchTruth(got, truth), 0u);
  EXPECT_EQ(st.samples, got.size());
  EXPECT_EQ(st.checksumErrors, 0u);
  EXPECT_EQ(st.counterGaps, 0u);
  EXPECT_GT(st.bytes, got.size() * 40);
  EXPECT_NEAR(st.rateHz, 200.0, 30.0);
  for (std::size_t i = 1; i < got.size(); ++i) EXPECT_GE(got[i].hostTime, got[i - 1].hostTime);
}

TEST(DeviceStream, FaultsAreCountedAndNoDamagedSampleGetsThrough) {
  Truth truth;
  const auto [got, st] = runMahrsRig(500, "flip=2e-3,drop=1e-3,dup=1e-3,garbage=20", truth, 1500);
  EXPECT_GT(st.checksumErrors + st.resyncs, 0u);
  EXPECT_GT(st.counterGaps, 0u);
  EXPECT_GT(got.size(), 300u);  // most frames survive
  EXPECT_EQ(expectSamplesMatchTruth(got, truth), 0u);
}

TEST(DeviceStream, VanishedDeviceIsReportedWithinASecondAndDataKept) {
  auto config = memoryRig(100, "disconnect=0.5");
  sim::Simulator simulator(config);
  StreamReader stream(simulator.takeAhrsHostEnd(), codec::makeDecoder("mahrs"));
  stream.start();
  simulator.start();
  auto t0 = std::chrono::steady_clock::now();
  while (stream.running() && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(3))
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  auto st = stream.stats();
  ASSERT_EQ(st.state, StreamState::Vanished);
  EXPECT_LT(st.vanishedAt - st.lastDataTime, 1.0);
  EXPECT_FALSE(st.disconnectReason.empty());
  EXPECT_GE(stream.samples().takeAll().size(), 40u);
  EXPECT_NE(summary(st).find("vanished"), std::string::npos);
  simulator.stop();
}

TEST(DeviceStream, RecordingSurvivesAKilledRecorderAndReplays) {
  const std::string path = tempPath("rec");
  pid_t child = ::fork();
  if (child == 0) {  // the recorder process, killed without any chance to clean up
    auto config = memoryRig(200);
    sim::Simulator simulator(config);
    Recorder recorder(path, {{"sim-ahrs", "mahrs"}});
    StreamOptions o;
    o.recorder = &recorder;
    StreamReader stream(simulator.takeAhrsHostEnd(), codec::makeDecoder("mahrs"), o);
    stream.start();
    simulator.start();
    std::this_thread::sleep_for(std::chrono::milliseconds(700));
    ::kill(::getpid(), SIGKILL);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  {
    std::FILE* f = std::fopen(path.c_str(), "ab");  // and a record torn mid-write
    const unsigned char partial[] = {'C', 0, 0, 0, 100, 0, 0, 0, 1, 2, 3};
    std::fwrite(partial, 1, sizeof partial, f);
    std::fclose(f);
  }
  RecordingReader reader(path);
  ASSERT_EQ(reader.ports().size(), 1u);
  EXPECT_EQ(reader.ports()[0].protocol, "mahrs");
  std::size_t records = 0;
  double lastTime = -1;
  while (auto r = reader.next()) {
    ++records;
    EXPECT_GE(r->hostTime, lastTime);
    lastTime = r->hostTime;
  }
  EXPECT_GT(records, 10u);
  EXPECT_EQ(reader.truncatedTail(), sizeof(unsigned char[11]));
  EXPECT_GT(lastTime, 0.4);

  // Replay as fast as possible: every frame decodes, counters without gaps.
  auto t0 = std::chrono::steady_clock::now();
  StreamReader fast(std::make_unique<ReplayTransport>(path, 0, 0.0), codec::makeDecoder("mahrs"));
  fast.start();
  while (fast.running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  double fastSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  auto samples = fast.samples().takeAll();
  ASSERT_GT(samples.size(), 100u);
  for (std::size_t i = 1; i < samples.size(); ++i)
    ASSERT_EQ(*samples[i].counter, *samples[i - 1].counter + 1);
  EXPECT_EQ(fast.stats().counterGaps, 0u);
  EXPECT_LT(fastSeconds, lastTime);

  // At original timing it takes about as long as it was recorded.
  t0 = std::chrono::steady_clock::now();
  StreamReader timed(std::make_unique<ReplayTransport>(path, 0, 1.0), codec::makeDecoder("mahrs"));
  timed.start();
  while (timed.running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  double timedSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GT(timedSeconds, 0.8 * lastTime);
  EXPECT_LT(timedSeconds, lastTime + 1.0);
  EXPECT_EQ(timed.samples().takeAll().size(), samples.size());

  // The same through openTransport's replay: spec, as the GUI and `magcal stream` open it.
  StreamReader viaSpec(openTransport("replay:" + path + "#0@0"), codec::makeDecoder("mahrs"));
  viaSpec.start();
  while (viaSpec.running()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(viaSpec.samples().takeAll().size(), samples.size());
  EXPECT_THROW(openTransport("replay:" + path + "#3"), TransportError);
  ::unlink(path.c_str());
}

TEST(DeviceStream, RecorderRefusesToOverwriteAndReaderNamesBadFiles) {
  const std::string path = tempPath("rec2");
  { Recorder r(path, {{"a", ""}}); }
  EXPECT_THROW(Recorder(path, {{"a", ""}}), TransportError);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs("not a recording\n", f);
  std::fclose(f);
  try {
    RecordingReader reader(path);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("MAGCALREC"), std::string::npos);
  }
  ::unlink(path.c_str());
}

TEST(DeviceStream, FullQueueDropsTheOldestAndCountsThem) {
  SampleQueue queue(10);
  for (std::uint32_t i = 0; i < 15; ++i) {
    Sample s;
    s.counter = i;
    queue.push(s);
  }
  EXPECT_EQ(queue.overflowed(), 5u);
  auto got = queue.takeAll();
  ASSERT_EQ(got.size(), 10u);
  EXPECT_EQ(*got.front().counter, 5u);
  EXPECT_EQ(*got.back().counter, 14u);
  EXPECT_TRUE(queue.takeAll().empty());
}

TEST(DeviceStream, StallsShowAsCounterGapsWithoutDamage) {
  Truth truth;
  const auto [got, st] = runMahrsRig(200, "stall=3,stall-seconds=0.1", truth, 1500);
  EXPECT_GT(st.counterGaps, 0u);
  EXPECT_GE(st.lostFrames, 10 * st.counterGaps);  // each stall swallows ~20 samples
  EXPECT_EQ(st.checksumErrors, 0u);
  EXPECT_EQ(expectSamplesMatchTruth(got, truth), 0u);
}
