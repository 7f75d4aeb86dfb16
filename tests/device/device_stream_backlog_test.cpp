// Connecting to a device that has been streaming for a while: its buffered backlog arrives first,
// then a frame whose counter is far ahead. The frames in between were sent before anybody
// listened and are not lost frames; frames lost while we listen still are.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "device/simulator/simulator.h"
#include "device/stream/pre_connect_gaps.h"
#include "device/stream/stream_reader.h"
#include "device/transport/open_transport.h"
#include "tests/support/under_sanitizer.h"

using namespace magcal;
using namespace magcal::device;

namespace {

Sample frame(std::uint32_t counter, double deviceTime, double hostTime) {
  Sample s;
  s.counter = counter;
  s.deviceTime = deviceTime;
  s.hostTime = hostTime;
  return s;
}

// Feeds the filter as a decoder would: lost and gaps are the decoder's running totals.
struct Feed {
  PreConnectGapFilter filter;
  std::uint64_t lost = 0, gaps = 0;
  std::optional<std::uint32_t> last;
  void operator()(const Sample& s) {
    if (last && *s.counter > *last + 1) {
      lost += *s.counter - *last - 1;
      ++gaps;
    }
    last = s.counter;
    filter.observe(s, lost, gaps);
  }
  [[nodiscard]] std::uint64_t counted() const { return lost - filter.excludedFrames(); }
};

}  // namespace

TEST(DeviceStreamBacklog, GapAfterTheConnectBacklogIsHistory) {
  Feed feed;
  // 40 frames of a 100 Hz device, sent 30 s ago, arrive in one burst at host time 1000.
  for (std::uint32_t c = 100; c < 140; ++c) feed(frame(c, c * 0.01, 1000.0));
  // The first fresh frame: 3004 counter values later, 30 ms later on the host clock.
  for (std::uint32_t c = 3144; c < 3344; ++c) feed(frame(c, c * 0.01, 1000.03 + (c - 3144) * 0.01));
  EXPECT_EQ(feed.filter.excludedFrames(), 3004u);
  EXPECT_EQ(feed.filter.excludedGaps(), 1u);
  EXPECT_EQ(feed.counted(), 0u);
  // Later, 5 frames lost in transit: both clocks move by the same 60 ms. They count.
  feed(frame(3349, 33.49, 1000.03 + 205 * 0.01));
  EXPECT_EQ(feed.counted(), 5u);
}

TEST(DeviceStreamBacklog, LossesWhileListeningCountEvenRightAfterConnecting) {
  Feed feed;
  for (std::uint32_t c = 0; c < 20; ++c) feed(frame(c, 5.0 + c * 0.01, 1000.0 + c * 0.01));
  // 10 frames lost 0.2 s after connecting: host and device clocks agree, so it is real loss.
  feed(frame(30, 5.30, 1000.30));
  EXPECT_EQ(feed.counted(), 10u);
  EXPECT_EQ(feed.filter.excludedFrames(), 0u);
  // A device-clock jump after the connect window is loss too (e.g. a host stall overflowed).
  feed(frame(31, 5.31, 1003.0));
  feed(frame(500, 10.0, 1003.01));
  EXPECT_EQ(feed.counted(), 10u + 468u);
}

TEST(DeviceStreamBacklog, WithoutDeviceClockTheWindowDecides) {
  Feed feed;
  feed(frame(7, std::nan(""), 50.0));
  feed(frame(900, std::nan(""), 50.1));  // within the window: history
  feed(frame(901, std::nan(""), 53.0));
  feed(frame(950, std::nan(""), 53.5));  // after it: lost
  EXPECT_EQ(feed.filter.excludedFrames(), 892u);
  EXPECT_EQ(feed.counted(), 48u);
}

TEST(DeviceStreamBacklog, FilterOffCountsEverything) {
  PreConnectGapOptions off;
  off.windowS = 0;
  Feed feed;
  feed.filter = PreConnectGapFilter(off);
  feed(frame(1, 0.01, 10.0));
  feed(frame(3001, 30.01, 10.01));
  EXPECT_EQ(feed.counted(), 2999u);
}

// End to end on a real pseudo-terminal: the simulated AHRS streams 1 kHz mahrs frames for 2.5 s
// with nobody reading, so its 64 KiB outbox fills and later frames are dropped; then the host opens
// the port. The counters received jump, and the reader counts no lost frame.
TEST(DeviceStreamBacklog, ConnectingToAStreamingPtyDeviceCountsNoLoss) {
  auto config = sim::defaultRig("mahrs", false, sim::Scenario::Tumble, 1000.0, 5);
  config.link = sim::Link::Pty;
  sim::Simulator simulator(config);
  simulator.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  const std::uint64_t droppedBeforeOpen = simulator.ahrsRunner()->bytesDropped();
  ASSERT_GT(droppedBeforeOpen, 0u) << "the device must have dropped frames before the host came";

  StreamReader stream(openTransport(simulator.ahrsAddress(), 115200), codec::makeDecoder("mahrs"));
  stream.start();
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  stream.stop();
  simulator.stop();
  const auto samples = stream.samples().takeAll();
  const StreamStats st = stream.stats();
  ASSERT_GT(samples.size(), 500u);
  // Where the counter jumped, and how long after the first byte the first fresh frame came
  // (the figure behind PreConnectGapOptions::windowS).
  std::uint64_t jump = 0, missing = 0;
  double freshAfter = 0;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const std::uint64_t step = *samples[i].counter - *samples[i - 1].counter;
    missing += step - 1;
    if (step > jump) {
      jump = step;
      freshAfter = samples[i].hostTime - samples.front().hostTime;
    }
  }
  std::printf("backlog: counter jump %llu, first fresh frame %.3f s after the first byte; %s\n",
              static_cast<unsigned long long>(jump), freshAfter, summary(st).c_str());
  EXPECT_GT(jump, 200u);  // frames were dropped before the connection...
  // Every missing frame is counted once, as history or as lost. Under a sanitizer's slowdown on a
  // loaded machine the 1 kHz device can overflow again after the connect (real loss: TSan saw a
  // second gap of 67 frames, and one of 352 inside the connect window, which counts as history).
  EXPECT_EQ(st.preConnectFrames + st.lostFrames, missing);
  if (!magcal::test::kUnderSanitizer) {  // elsewhere the reader keeps up: one gap, the backlog
    EXPECT_EQ(st.preConnectFrames, jump - 1);  // ...counted as history, not as lost
    EXPECT_EQ(st.lostFrames, 0u);
    EXPECT_EQ(st.counterGaps, 0u);
  }
  EXPECT_LT(freshAfter, PreConnectGapOptions{}.windowS);
}
