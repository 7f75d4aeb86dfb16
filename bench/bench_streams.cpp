// Soak of the whole device path: the simulated AHRS (mahrs) and Xsens reference at 1 kHz each,
// through real pseudo-terminals, into two reader threads with their codecs. Reports lost frames
// (sent minus decoded, counted from the first frame: readers attach before streaming starts) and
// the host-side latency from "frame built in the simulator" to "chunk stamped by the reader"
// (reader latency) and to "sample decoded" (end-to-end, through the chunk ring and the decode
// thread). Frames the simulator itself dropped (its outbox full because the host did not read)
// are counted apart from frames lost after they were sent.
// Default 5 s so `./magcal.sh bench` stays short; MAGCAL_SOAK_SECONDS=600 for the 10-minute soak.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "device/simulator/simulator.h"
#include "device/stream/host_clock.h"
#include "device/stream/stream_reader.h"
#include "device/transport/open_transport.h"

namespace {

using namespace magcal;

struct Track {
  std::vector<double> sentAt;  // host time each frame was built, by frame index
  std::vector<double> latency, decodeLatency;
  std::uint64_t received = 0, outOfOrder = 0;
  std::uint64_t lastCounter = 0, wraps = 0;
  bool first = true;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::size_t i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<long>(i), v.end());
  return v[i];
}

void BM_TwoStreams1kHzThroughPtys(benchmark::State& state) {
  const double seconds =
      std::getenv("MAGCAL_SOAK_SECONDS") ? std::atof(std::getenv("MAGCAL_SOAK_SECONDS")) : 5.0;
  const double rate = 1000.0;
  for (auto _ : state) {
    Track ahrs, ref;
    const std::size_t capacity = static_cast<std::size_t>(seconds * rate * 1.2) + 1000;
    ahrs.sentAt.assign(capacity, 0.0);
    ref.sentAt.assign(capacity, 0.0);
    std::size_t ahrsSent = 0, refSent = 0;
    auto config = sim::defaultRig("mahrs", true, sim::Scenario::Tumble, rate, 7);
    config.ahrsTruth = [&](const Sample&) {
      if (ahrsSent < capacity) ahrs.sentAt[ahrsSent] = device::hostNow();
      ++ahrsSent;
    };
    config.referenceTruth = [&](const Sample&) {
      if (refSent < capacity) ref.sentAt[refSent] = device::hostNow();
      ++refSent;
    };
    sim::Simulator simulator(config);
    auto onSample = [](Track& track, std::uint64_t modulus) {
      return [&track, modulus](const Sample& s) {
        std::uint64_t c = s.counter.value_or(0);
        if (!track.first && c < track.lastCounter) ++track.wraps;
        if (!track.first && c == track.lastCounter) ++track.outOfOrder;
        track.first = false;
        track.lastCounter = c;
        std::uint64_t index = c + track.wraps * modulus;
        ++track.received;
        if (index < track.sentAt.size() && track.sentAt[index] > 0) {
          track.latency.push_back(s.hostTime - track.sentAt[index]);
          track.decodeLatency.push_back(device::hostNow() - track.sentAt[index]);
        }
      };
    };
    device::StreamOptions ahrsOptions, refOptions;
    ahrsOptions.onSample = onSample(ahrs, std::uint64_t(1) << 32);
    refOptions.onSample = onSample(ref, 65536);
    device::StreamReader ahrsStream(device::openTransport(simulator.ahrsAddress()),
                                    codec::makeDecoder("mahrs"), ahrsOptions);
    device::StreamReader refStream(device::openTransport(simulator.referenceAddress()),
                                   codec::makeDecoder("xsens"), refOptions);
    ahrsStream.start();
    refStream.start();
    simulator.start();
    std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
    simulator.stop();
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // let the last bytes arrive
    ahrsStream.stop();
    refStream.stop();
    auto a = ahrsStream.stats(), r = refStream.stats();
    std::vector<double> all = ahrs.latency;
    all.insert(all.end(), ref.latency.begin(), ref.latency.end());
    std::vector<double> decoded = ahrs.decodeLatency;
    decoded.insert(decoded.end(), ref.decodeLatency.begin(), ref.decodeLatency.end());
    const auto simDropped = simulator.ahrsRunner()->framesDroppedInOutbox() +
                            simulator.referenceRunner()->framesDroppedInOutbox();
    state.counters["seconds"] = seconds;
    state.counters["ahrs_sent"] = static_cast<double>(ahrsSent);
    state.counters["ahrs_decoded"] = static_cast<double>(ahrs.received);
    state.counters["ref_sent"] = static_cast<double>(refSent);
    state.counters["ref_decoded"] = static_cast<double>(ref.received);
    state.counters["lost_total"] =
        static_cast<double>((ahrsSent - ahrs.received) + (refSent - ref.received));
    state.counters["counter_gaps"] = static_cast<double>(a.counterGaps + r.counterGaps);
    state.counters["crc_errors"] = static_cast<double>(a.checksumErrors + r.checksumErrors);
    state.counters["latency_p50_us"] = percentile(all, 0.50) * 1e6;
    state.counters["latency_p99_us"] = percentile(all, 0.99) * 1e6;
    state.counters["decoded_p99_us"] = percentile(decoded, 0.99) * 1e6;
    state.counters["sim_outbox_dropped"] = static_cast<double>(simDropped);
    state.counters["ring_high_water"] =
        static_cast<double>(std::max(a.ringHighWater, r.ringHighWater));
    std::printf(
        "soak %.0f s: ahrs sent %zu decoded %llu, reference sent %zu decoded %llu, lost %lld, "
        "counter gaps %llu, checksum errors %llu, latency p50 %.1f us p99 %.1f us max %.1f us\n",
        seconds, ahrsSent, static_cast<unsigned long long>(ahrs.received), refSent,
        static_cast<unsigned long long>(ref.received),
        static_cast<long long>(ahrsSent - ahrs.received) +
            static_cast<long long>(refSent - ref.received),
        static_cast<unsigned long long>(a.counterGaps + r.counterGaps),
        static_cast<unsigned long long>(a.checksumErrors + r.checksumErrors),
        percentile(all, 0.5) * 1e6, percentile(all, 0.99) * 1e6,
        all.empty() ? 0.0 : *std::max_element(all.begin(), all.end()) * 1e6);
    std::printf(
        "  of the lost: %llu dropped by the simulator's outbox (host not reading), %lld after "
        "sending; decoded latency p50 %.1f us p99 %.1f us max %.1f us; ring high water %llu "
        "bytes; reader priority %s, simulator priority %s\n",
        static_cast<unsigned long long>(simDropped),
        static_cast<long long>(ahrsSent - ahrs.received) +
            static_cast<long long>(refSent - ref.received) - static_cast<long long>(simDropped),
        percentile(decoded, 0.5) * 1e6, percentile(decoded, 0.99) * 1e6,
        decoded.empty() ? 0.0 : *std::max_element(decoded.begin(), decoded.end()) * 1e6,
        static_cast<unsigned long long>(std::max(a.ringHighWater, r.ringHighWater)),
        a.readerPriority.c_str(), simulator.ahrsRunner()->priority().c_str());
    state.counters["latency_max_us"] =
        all.empty() ? 0 : *std::max_element(all.begin(), all.end()) * 1e6;
  }
}
BENCHMARK(BM_TwoStreams1kHzThroughPtys)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace
