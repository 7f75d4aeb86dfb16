// Live mode keeps the pages it touches in RAM where the process may lock them
// (ui/resident_memory.h): the lock must cover pages touched after it, must not read in or allocate
// pages nobody touched, and must leave the process as it was where a lock could make later
// allocations fail.
#include <sys/mman.h>
#include <sys/resource.h>

#include <QtTest>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "ui/resident_memory.h"

using magcal::ui::keepTouchedPagesResident;
using magcal::ui::ResidentLock;

namespace {

constexpr std::size_t kMiB = 1 << 20;
constexpr long kPage = 4096;

// "Rss:" or "Locked:" (KiB) of the mapping that starts at `start`, from /proc/self/smaps.
long mappingKiB(const void* start, const char* field) {
  char prefix[32];
  std::snprintf(prefix, sizeof prefix, "%lx-", reinterpret_cast<unsigned long>(start));
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    if (line.find('-') != std::string::npos && line.find(' ') > line.find('-') &&
        std::isxdigit(static_cast<unsigned char>(line[0])))
      inside = line.rfind(prefix, 0) == 0;  // a mapping's header line: "start-end perms ..."
    else if (inside && line.rfind(field, 0) == 0)
      return std::strtol(line.c_str() + std::strlen(field), nullptr, 10);
  }
  return -1;
}

// What the test expects, worked out from /proc and getrlimit on its own.
bool lockPermitted() {
  std::ifstream status("/proc/self/status");
  std::string line;
  unsigned long long caps = 0;
  while (std::getline(status, line))
    if (line.rfind("CapEff:", 0) == 0) caps = std::strtoull(line.c_str() + 7, nullptr, 16);
  rlimit limit{};
  getrlimit(RLIMIT_MEMLOCK, &limit);
  return ((caps >> 14) & 1ULL) || limit.rlim_cur == RLIM_INFINITY;
}

}  // namespace

class ResidentMemoryTest : public QObject {
  Q_OBJECT
 private slots:
  void locksPagesAsTheyAreTouchedWherePermitted() {
    const auto result = keepTouchedPagesResident();
    qInfo("outcome %d: %s", static_cast<int>(result.outcome), result.detail.c_str());
    if (!lockPermitted() || magcal::ui::memoryLockTurnedOff()) {
      QCOMPARE(result.outcome, ResidentLock::NotPermitted);
      QVERIFY(!result.detail.empty());
      return;
    }
    QCOMPARE(result.outcome, ResidentLock::Locked);
    // A mapping made after the call is locked only as far as it is touched (MCL_FUTURE |
    // MCL_ONFAULT): nothing read in or allocated ahead, every touched page held in RAM.
    constexpr std::size_t kSize = 64 * kMiB;
    void* map = mmap(nullptr, kSize, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    QVERIFY(map != MAP_FAILED);
    const long lockedBefore = mappingKiB(map, "Locked:");
    auto* bytes = static_cast<char*>(map);
    for (std::size_t i = 0; i < kSize / 4; i += kPage) bytes[i] = 1;  // a quarter of it
    const long rss = mappingKiB(map, "Rss:"), locked = mappingKiB(map, "Locked:");
    munmap(map, kSize);
    const long quarterKiB = static_cast<long>(kSize / 4 / 1024);
    QCOMPARE(lockedBefore, 0L);
    QVERIFY2(rss >= quarterKiB && rss < 2 * quarterKiB, qPrintable(QString::number(rss)));
    QCOMPARE(locked, rss);
  }

  void aSecondCallKeepsTheFirstOutcome() {
    const auto first = keepTouchedPagesResident();
    const auto second = keepTouchedPagesResident();
    QCOMPARE(second.outcome, first.outcome);
    QCOMPARE(QString::fromStdString(second.detail), QString::fromStdString(first.detail));
  }
};

QTEST_APPLESS_MAIN(ResidentMemoryTest)
#include "ui_resident_memory_test.moc"
