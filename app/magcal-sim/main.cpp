// magcal-sim: runs the simulated rig (micro-AHRS speaking mahrs or MotionCal, Xsens MTi-G-700
// reference) on pseudo-terminals or TCP ports, prints where to connect as one JSON line, and
// streams until SIGINT/SIGTERM, --duration, or until every device has unplugged itself.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "app/magcal/arguments.h"
#include "core/common/input_error.h"
#include "device/simulator/simulator.h"
#include "device/stream/sample_csv.h"

namespace {

const char* kUsage =
    "usage: magcal-sim --ahrs mahrs|motioncal|none --reference xsens|none --scenario NAME\n"
    "                  [--rate HZ] [--seed S] [--flash FILE] [--tcp PORT] [--faults LIST]\n"
    "                  [--duration S] [--truth-ahrs FILE.csv] [--truth-reference FILE.csv]\n\n"
    "Opens one pseudo-terminal per device (or TCP ports PORT and PORT+1 on 127.0.0.1) and prints\n"
    "{\"ahrs\":\"/dev/pts/N\",\"reference\":\"/dev/pts/M\",...} on one line, then streams.\n"
    "Scenarios: tumble, limited-tilt, walk, turntable, static-soft-iron.\n"
    "Faults: flip=P,drop=P,dup=P (per byte), garbage=R,stall=R (per second), stall-seconds=S,\n"
    "        disconnect=S (after S seconds), powerloss-commit (power cut mid calibration commit),\n"
    "        refuse=MID[+MID..] (the reference answers these Xsens requests with Error 4).\n"
    "--flash keeps written calibrations across restarts; --truth-* write every sample as sent.";

volatile std::sig_atomic_t stopRequested = 0;
void onSignal(int) { stopRequested = 1; }

int run(const std::vector<std::string>& args) {
  using magcal::cli::Arguments;
  Arguments a(args,
              {"--ahrs", "--reference", "--scenario", "--rate", "--seed", "--flash", "--tcp",
               "--faults", "--duration", "--truth-ahrs", "--truth-reference"},
              {"--help"});
  if (a.flag("--help")) {
    std::cout << kUsage << "\n";
    return 0;
  }
  a.requirePositional(0, "arguments");
  std::string ahrs = a.value("--ahrs", "mahrs");
  std::string reference = a.value("--reference", "xsens");
  if (reference != "xsens" && reference != "none")
    throw magcal::cli::UsageError("--reference must be xsens or none, not '" + reference + "'");
  double rate = a.number("--rate", 100.0);
  if (!(rate > 0 && rate <= 10000)) throw magcal::cli::UsageError("--rate must be in (0, 10000]");
  long seed = a.integer("--seed", 1);
  auto scenario = magcal::sim::parseScenario(a.value("--scenario", "tumble"));
  auto config = magcal::sim::defaultRig(ahrs, reference == "xsens", scenario, rate,
                                        static_cast<unsigned>(seed));
  if (!config.ahrs && !config.reference)
    throw magcal::cli::UsageError("nothing to simulate: --ahrs none and --reference none");
  if (config.ahrs) config.ahrs->flashPath = a.value("--flash", "");
  if (auto f = a.value("--faults")) config.faults = magcal::sim::parseFaults(*f);
  if (auto port = a.value("--tcp")) {
    config.link = magcal::sim::Link::Tcp;
    config.tcpPort = static_cast<int>(a.integer("--tcp", 0));
    if (config.tcpPort < 0 || config.tcpPort > 65534)
      throw magcal::cli::UsageError("--tcp must be a port number in 0..65534");
  }
  std::unique_ptr<magcal::device::SampleCsvWriter> ahrsTruth, referenceTruth;
  // The truth writers run on the device threads: a failed write (full disk) must not throw
  // there; the first failure is kept and ends the run with status 1.
  std::mutex truthMutex;
  std::optional<std::string> truthFailure;
  auto writeTruth = [&](magcal::device::SampleCsvWriter& writer, const magcal::Sample& s) {
    std::lock_guard<std::mutex> lock(truthMutex);
    if (truthFailure) return;
    try {
      writer.write(s);
    } catch (const std::exception& e) {
      truthFailure = e.what();
    }
  };
  if (auto path = a.value("--truth-ahrs")) {
    ahrsTruth = std::make_unique<magcal::device::SampleCsvWriter>(*path);
    config.ahrsTruth = [&](const magcal::Sample& s) { writeTruth(*ahrsTruth, s); };
  }
  if (auto path = a.value("--truth-reference")) {
    referenceTruth = std::make_unique<magcal::device::SampleCsvWriter>(*path);
    config.referenceTruth = [&](const magcal::Sample& s) { writeTruth(*referenceTruth, s); };
  }
  auto truthFailed = [&] {
    std::lock_guard<std::mutex> lock(truthMutex);
    return truthFailure;
  };
  config.onEvent = [](const std::string& device, const std::string& event) {
    std::printf("{\"event\":\"%s\",\"device\":\"%s\"}\n", event.c_str(), device.c_str());
    std::fflush(stdout);
  };
  double duration = a.number("--duration", 0.0);

  std::signal(SIGINT, onSignal);
  std::signal(SIGTERM, onSignal);
  std::signal(SIGPIPE, SIG_IGN);
  magcal::sim::Simulator simulator(std::move(config));
  std::printf("%s\n", simulator.describeJson().c_str());
  std::fflush(stdout);
  simulator.start();
  auto t0 = std::chrono::steady_clock::now();
  while (!stopRequested && simulator.running() && !truthFailed()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (duration > 0 &&
        std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(duration))
      break;
  }
  simulator.stop();
  if (auto failure = truthFailed()) throw std::runtime_error(*failure);
  if (ahrsTruth) ahrsTruth->close();
  if (referenceTruth) referenceTruth->close();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const magcal::cli::UsageError& e) {
    std::cerr << "magcal-sim: " << e.what() << "\n\n" << kUsage << "\n";
    return 64;
  } catch (const magcal::InputError& e) {
    std::cerr << "magcal-sim: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "magcal-sim: " << e.what() << "\n";
    return 1;
  }
}
