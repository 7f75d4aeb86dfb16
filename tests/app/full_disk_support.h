#pragma once
// Helpers of the full-disk and I/O-error tests (cli_full_disk_test, cli_io_error_test): run magcal
// with a file size limit, list what a writer left behind, check a recording has no torn tail.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_test_support.h"
#include "device_e2e_support.h"

namespace magcal::test {

struct Limited {
  int status = -1;
  std::string err;
};

/// Runs bin/magcal with `args`, every regular file it writes limited to `maxFileBytes`
/// (RLIMIT_FSIZE; SIGXFSZ ignored, kept across exec, so the write fails with EFBIG as it fails
/// with ENOSPC on a full file system). Standard error comes back through a pipe, which the limit
/// does not cut short.
inline Limited runLimited(const std::vector<std::string>& args, rlim_t maxFileBytes,
                          const char* stdoutPath = nullptr) {
  int pipeFds[2];
  if (::pipe(pipeFds) != 0) return {};
  const pid_t child = ::fork();
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{maxFileBytes, maxFileBytes};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const int o = ::open(stdoutPath ? stdoutPath : "/dev/null", O_WRONLY);
    ::dup2(pipeFds[1], 2);
    ::dup2(o, 1);
    ::close(pipeFds[0]);
    std::vector<std::string> copy = args;
    std::string program = e2e::bin("magcal");
    std::vector<char*> argv{program.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(pipeFds[1]);
  Limited r;
  char buffer[4096];
  ssize_t n = 0;
  while ((n = ::read(pipeFds[0], buffer, sizeof buffer)) > 0)
    r.err.append(buffer, static_cast<std::size_t>(n));
  ::close(pipeFds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return r;
}

/// Names of the files in `dir` (to show nothing half-written or temporary was left).
inline std::vector<std::string> filesIn(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// Walks a recording's records (format: device/recording/recording_format.h): how many there are,
/// and whether the last one ends exactly at the end of the file (no torn tail).
inline bool endsOnARecord(const std::string& path, std::size_t& records) {
  const std::string bytes = slurp(path);
  std::size_t pos = bytes.find('\n');
  pos = bytes.find('\n', pos + 1) + 1;  // magic line, JSON line
  records = 0;
  while (pos + 16 <= bytes.size()) {
    std::uint32_t length = 0;
    for (int i = 0; i < 4; ++i)
      length |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[pos + 4 + i]))
                << (8 * i);
    if (pos + 16 + length > bytes.size()) return false;
    pos += 16 + length;
    ++records;
  }
  return pos == bytes.size();
}

inline bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

}  // namespace magcal::test
