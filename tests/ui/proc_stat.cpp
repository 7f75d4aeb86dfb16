#include "proc_stat.h"

#include <unistd.h>

#include <cstdio>
#include <cstring>

namespace magcal::test {

ProcStat readProcStat(const char* statPath) {
  std::FILE* f = std::fopen(statPath, "r");
  if (!f) return {};
  char line[1024] = {};
  const bool read = std::fgets(line, sizeof line, f) != nullptr;
  std::fclose(f);
  const char* rest = read ? std::strrchr(line, ')') : nullptr;  // the name may hold spaces
  if (!rest || rest[1] != ' ') return {};
  ProcStat s;
  unsigned long long utime = 0, stime = 0;
  if (std::sscanf(rest + 2, "%c %*d %*d %*d %*d %*d %*u %*u %*u %llu %*u %llu %llu", &s.state,
                  &s.majorFaults, &utime, &stime) != 4)
    return {};
  s.valid = true;
  s.cpuSeconds = static_cast<double>(utime + stime) / static_cast<double>(sysconf(_SC_CLK_TCK));
  return s;
}

}  // namespace magcal::test
