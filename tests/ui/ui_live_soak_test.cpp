// Live mode over a long run (issue 12 item 6): the workstation in demo mode with the simulated
// AHRS at 100 Hz and the simulated reference IMU at 1 kHz, for MAGCAL_SOAK_SECONDS (skipped when
// unset; 20 s is a quick check; the one-hour figure in docs/workstation.md comes from 3600). Every
// kSampleEverySeconds it prints time, resident memory, sample counts and the longest event-loop
// stall so far, and at the end asserts: no stall over kMaxStallMs, memory growth bounded, both
// streams at their rates, no lost or corrupt frames.
#include <unistd.h>
#include <QtTest>
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "proc_stat.h"
#include "stall_sampler.h"
#include "ui/device_session.h"
#include "ui/live_dashboard.h"
#include "ui/main_window.h"
#include "ui/resident_memory.h"
#include "ui_test_support.h"

using namespace magcal::ui;
using magcal::test::ProcStat;
using magcal::test::readProcStat;

namespace {

constexpr double kDefaultSoakSeconds = 20.0;
constexpr double kAhrsRateHz = 100.0;        // the simulated AHRS's rate (SimulatedRigConfig)
constexpr double kReferenceRateHz = 1000.0;  // an MTi's highest output rate
constexpr int kSampleEverySeconds = 5;       // one row of the table
// The goal: a person does not notice a 50 ms hitch in a live view (three 60 Hz frames).
constexpr double kMaxStallMs = 50.0;
// Growth is measured over the second half of the run (from kWarmUpSeconds at least): the
// dashboard's buffers fill first (60 s chart windows, the 100 s error-vs-heading ring, the raw
// samples up to 200 000 = 2000 s at 100 Hz; docs/workstation.md, "Memory in live mode"), which a
// one-hour run's first half covers. In the one-hour run RSS rose 36 MiB in the first 1000 s,
// levelling off (+0.9 MiB from 900 to 1045 s); kMaxGrowthMiB allows the still-filling buffers of
// a short run plus allocator slack, and a leak of ~100 B per sample (1.1 kHz) exceeds it within
// a few minutes.
constexpr double kWarmUpSeconds = 10.0;
constexpr double kMaxGrowthMiB = 24.0;
// Rates within 10 %: the loaded 2-core CI machine delays threads but the simulators pace by the
// clock; the sample counts must match the rate over the whole run within the same tolerance.
constexpr double kRateTolerance = 0.10;
// Decoded but not yet handed to the GUI when the counts are compared (the status is read just
// after a flush): 0.1 s at the stream's rate covers a reader thread preempted on a loaded machine.
constexpr double kPollSlackS = 0.1;

double soakSeconds() {
  bool ok = false;
  const double s = qEnvironmentVariable("MAGCAL_SOAK_SECONDS").toDouble(&ok);
  return ok && s > 0 ? s : kDefaultSoakSeconds;
}

/// Resident set size from /proc/self/statm (second field, in pages).
double rssMiB() {
  FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  long size = 0, resident = 0;
  const int n = std::fscanf(f, "%ld %ld", &size, &resident);
  std::fclose(f);
  return n == 2 ? resident * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1 << 20) : 0;
}

/// Major page faults of every process on the machine (/proc/vmstat pgmajfault): the X server and
/// the compositor stall the GUI too when they take one.
unsigned long long systemMajorFaults() {
  FILE* f = std::fopen("/proc/vmstat", "r");
  if (!f) return 0;
  char name[64];
  unsigned long long value = 0, found = 0;
  while (std::fscanf(f, "%63s %llu", name, &value) == 2)
    if (std::strcmp(name, "pgmajfault") == 0) found = value;
  std::fclose(f);
  return found;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * v.size()))];
}

}  // namespace

class LiveSoakTest : public QObject {
  Q_OBJECT
 private slots:
  void runsLiveWithBoundedMemoryAndNoStall() {
    // On demand only: at 1 kHz the GUI thread needs about a third of a core, and on the shared
    // 2-core machine (load 8-13) its 50 ms stall limit failed every run (docs/workstation.md), so
    // it would fail ctest -j2 by the machine's load, not by a defect. Run it on an idle machine.
    if (qEnvironmentVariableIsEmpty("MAGCAL_SOAK_SECONDS"))
      QSKIP("soak runs only when MAGCAL_SOAK_SECONDS is set (e.g. 20, or 3600 for the hour)");
    const double seconds = soakSeconds();
    MainWindow window(magcal::test::demoOptions(kReferenceRateHz));
    // What reached the GUI thread, against what the readers decoded: a sample dropped between
    // them (a full reader queue) is a lost frame too.
    quint64 delivered[2] = {0, 0};
    connect(window.session(), &DeviceSession::samplesArrived, this,
            [&](DeviceRole role, const std::vector<magcal::Sample>& samples) {
              delivered[role == DeviceRole::Ahrs ? 0 : 1] += samples.size();
            });
    QVERIFY(magcal::test::showAndWaitExposed(window, {1500, 900}));
    // The start-up (window, VTK context, first frames) is not live mode: let it settle.
    magcal::test::runEventLoopFor(1000);

    // MAGCAL_STALL_TRACE=FILE: the call stacks of the GUI thread during each stall over 45 ms.
    std::unique_ptr<magcal::test::StallSampler> sampler;
    if (!qEnvironmentVariableIsEmpty("MAGCAL_STALL_TRACE"))
      sampler =
          std::make_unique<magcal::test::StallSampler>(qEnvironmentVariable("MAGCAL_STALL_TRACE"));
    magcal::test::StallMonitor whole, second;
    whole.start();
    std::vector<double> perSecondStallMs;
    double rssStart = rssMiB(), rssAfterWarmUp = 0, rssMax = rssStart, warmUpEnd = 0;
    QElapsedTimer clock;
    clock.start();
    // CPU use of the whole process and of the GUI thread (the main thread's task entry), so a
    // stall can be told apart: a GUI thread near 100 % is too slow, one far below it waits for a
    // core the machine's other processes hold.
    const QByteArray guiStat =
        QByteArray("/proc/self/task/") + QByteArray::number(getpid()) + "/stat";
    const ProcStat atStart = readProcStat("/proc/self/stat");
    double lastCpu = atStart.cpuSeconds, lastGuiCpu = readProcStat(guiStat.constData()).cpuSeconds;
    double lastWall = 0;
    unsigned long long lastMajor = atStart.majorFaults, majorInRun = 0;
    unsigned long long lastSystemMajor = systemMajorFaults();
    const auto lock = keepTouchedPagesResident();  // the session took it when it connected
    std::printf("memory lock: %s (%s)\n", lock.outcome == ResidentLock::Locked ? "on" : "off",
                lock.detail.c_str());
    std::printf("%8s %9s %12s %12s %10s %8s %10s %8s %8s %6s %7s %7s\n", "time_s", "rss_MiB",
                "ahrs", "reference", "paired", "drawn", "stall_ms", "cpu_%", "gui_%", "load1",
                "majflt", "sys_maj");
    for (int s = 1; s <= static_cast<int>(seconds); ++s) {
      second.start();
      magcal::test::runEventLoopFor(static_cast<int>(s * 1000 - clock.elapsed()));
      second.stop();
      perSecondStallMs.push_back(second.longestStallMs());
      const double rss = rssMiB();
      rssMax = std::max(rssMax, rss);
      if (rssAfterWarmUp == 0 && s >= std::max(kWarmUpSeconds, seconds / 2)) {
        rssAfterWarmUp = rss;
        warmUpEnd = s;
      }
      if (s % kSampleEverySeconds == 0) {
        const auto ahrs = window.session()->status(DeviceRole::Ahrs);
        const auto ref = window.session()->status(DeviceRole::Reference);
        // The whole-run monitor keeps running: it also sees a stall across two seconds.
        const double longest = whole.longestStallMs();
        const double wall = clock.elapsed() / 1000.0;
        const ProcStat process = readProcStat("/proc/self/stat");
        const double cpu = process.cpuSeconds;
        const double guiCpu = readProcStat(guiStat.constData()).cpuSeconds;
        double load1 = 0;
        if (FILE* f = std::fopen("/proc/loadavg", "r")) {
          if (std::fscanf(f, "%lf", &load1) != 1) load1 = 0;
          std::fclose(f);
        }
        const unsigned long long major = process.majorFaults;
        const unsigned long long systemMajor = systemMajorFaults();
        majorInRun += major - lastMajor;
        std::printf("%8d %9.1f %12llu %12llu %10zu %8zu %10.1f %8.0f %8.0f %6.1f %7llu %7llu\n", s,
                    rss, static_cast<unsigned long long>(ahrs.samples),
                    static_cast<unsigned long long>(ref.samples),
                    window.dashboard()->pairedSamples(),
                    window.dashboard()->view()->drawnPointCount(), longest,
                    100 * (cpu - lastCpu) / (wall - lastWall),
                    100 * (guiCpu - lastGuiCpu) / (wall - lastWall), load1, major - lastMajor,
                    systemMajor - lastSystemMajor);
        lastCpu = cpu, lastGuiCpu = guiCpu, lastWall = wall, lastMajor = major;
        lastSystemMajor = systemMajor;
        std::fflush(stdout);
      }
    }
    whole.stop();
    window.session()->flush();  // what the readers decoded so far reaches the GUI thread now
    const double elapsed = clock.elapsed() / 1000.0;
    const auto ahrs = window.session()->status(DeviceRole::Ahrs);
    const auto ref = window.session()->status(DeviceRole::Reference);
    const double rssEnd = rssMiB();
    const double growth = rssEnd - rssAfterWarmUp;
    std::printf(
        "summary: %.0f s, RSS start %.1f MiB, at half-time %.1f, end %.1f, max %.1f (growth "
        "over the second half %.1f MiB = %.1f MiB/h); longest stall %.1f ms, per-second stall p50 "
        "%.1f "
        "p99 %.1f ms; AHRS %.1f Hz %llu samples (%llu lost, %llu bad); reference %.1f Hz %llu "
        "samples (%llu lost, %llu bad); %zu paired; %llu major page faults\n",
        elapsed, rssStart, rssAfterWarmUp, rssEnd, rssMax, growth,
        elapsed > warmUpEnd ? growth * 3600 / (elapsed - warmUpEnd) : 0.0, whole.longestStallMs(),
        percentile(perSecondStallMs, 0.5), percentile(perSecondStallMs, 0.99), ahrs.rateHz,
        static_cast<unsigned long long>(ahrs.samples),
        static_cast<unsigned long long>(ahrs.lostFrames),
        static_cast<unsigned long long>(ahrs.checksumErrors), ref.rateHz,
        static_cast<unsigned long long>(ref.samples),
        static_cast<unsigned long long>(ref.lostFrames),
        static_cast<unsigned long long>(ref.checksumErrors), window.dashboard()->pairedSamples(),
        majorInRun);
    std::fflush(stdout);

    QVERIFY2(whole.longestStallMs() <= kMaxStallMs,
             qPrintable(QStringLiteral("longest stall %1 ms").arg(whole.longestStallMs())));
    QVERIFY2(growth <= kMaxGrowthMiB, qPrintable(QStringLiteral("RSS grew %1 MiB").arg(growth)));
    QCOMPARE(ahrs.lostFrames, 0ull);
    QCOMPARE(ahrs.checksumErrors, 0ull);
    QCOMPARE(ref.lostFrames, 0ull);
    QCOMPARE(ref.checksumErrors, 0ull);
    // Samples decoded after the flush above are not delivered yet: at most a few ms' worth.
    QVERIFY2(ahrs.samples - delivered[0] <= kAhrsRateHz * kPollSlackS,
             qPrintable(QStringLiteral("%1 of %2").arg(delivered[0]).arg(ahrs.samples)));
    QVERIFY2(ref.samples - delivered[1] <= kReferenceRateHz * kPollSlackS,
             qPrintable(QStringLiteral("%1 of %2").arg(delivered[1]).arg(ref.samples)));
    QVERIFY2(std::abs(ahrs.rateHz - kAhrsRateHz) < kRateTolerance * kAhrsRateHz,
             qPrintable(QString::number(ahrs.rateHz)));
    QVERIFY2(std::abs(ref.rateHz - kReferenceRateHz) < kRateTolerance * kReferenceRateHz,
             qPrintable(QString::number(ref.rateHz)));
    // Every sample the devices sent over the run arrived (counts since connect, ~1 s before).
    QVERIFY2(ahrs.samples >= (1 - kRateTolerance) * kAhrsRateHz * elapsed,
             qPrintable(QString::number(ahrs.samples)));
    QVERIFY2(ref.samples >= (1 - kRateTolerance) * kReferenceRateHz * elapsed,
             qPrintable(QString::number(ref.samples)));
  }
};

int main(int argc, char** argv) {
  // QTest stops a test function after 5 min by default; the soak runs for as long as it is told.
  qputenv("QTEST_FUNCTION_TIMEOUT",
          QByteArray::number(static_cast<qint64>((soakSeconds() + 120) * 1000)));
  magcal::ui::prepareOpenGlFormat();
  QApplication app(argc, argv);
  LiveSoakTest test;
  return magcal::test::runTests(&test, argc, argv);
}
#include "ui_live_soak_test.moc"
