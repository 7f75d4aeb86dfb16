#pragma once
// Helpers for the end-to-end tests that run magcal-sim and magcal as separate processes over
// pseudo-terminals: start the simulator and read its address line, run a command, read CSVs.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace e2e {

inline std::string bin(const std::string& name) { return std::string(MAGCAL_BIN_DIR) + "/" + name; }

inline std::string tempDir() {
  const char* base = std::getenv("MAGCAL_TEST_OUTPUT");
  std::string pattern = std::string(base && *base ? base : "/tmp") + "/magcal-e2e-XXXXXX";
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  return ::mkdtemp(buf.data()) ? std::string(buf.data()) : std::string("/tmp");
}

/// A running magcal-sim; the destructor stops it with SIGTERM.
struct Sim {
  pid_t pid = -1;
  nlohmann::json info;
  std::FILE* out = nullptr;
  explicit Sim(const std::vector<std::string>& args) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid = ::fork();
    if (pid == 0) {
      ::dup2(fds[1], 1);
      ::close(fds[0]);
      std::vector<char*> argv;
      std::string program = bin("magcal-sim");
      argv.push_back(program.data());
      std::vector<std::string> copy = args;
      for (auto& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(program.c_str(), argv.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out = ::fdopen(fds[0], "r");
    char line[4096];
    if (std::fgets(line, sizeof line, out)) info = nlohmann::json::parse(line, nullptr, false);
  }
  /// Next line the simulator prints (events), or "" at its end.
  std::string nextLine() {
    char line[4096];
    return std::fgets(line, sizeof line, out) ? std::string(line) : std::string();
  }
  int stop() {
    int status = 0;
    if (pid > 0) {
      ::kill(pid, SIGTERM);
      ::waitpid(pid, &status, 0);
      pid = -1;
    }
    if (out) std::fclose(out);
    out = nullptr;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~Sim() { stop(); }
};

/// Runs a shell command line; returns its exit status, stderr (and stdout) in `output`.
inline int run(const std::string& command, std::string* output = nullptr) {
  std::string full = command + " 2>&1";
  std::FILE* p = ::popen(full.c_str(), "r");
  std::string text;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p)) text.append(buf, n);
  int status = ::pclose(p);
  if (output) *output = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  [[nodiscard]] int column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    return -1;
  }
};

inline Csv readCsv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return csv;
  std::stringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) csv.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream r(line);
    for (std::string cell; std::getline(r, cell, ',');)
      row.push_back(cell.empty() ? std::nan("") : std::stod(cell));
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace e2e
