#pragma once
// Runs build/bin/magcal as a user would and captures exit status, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace magcal::test {

struct RunResult {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh directory below $MAGCAL_TEST_OUTPUT (or the system temp dir), removed by the caller.
inline std::filesystem::path freshDir(const std::string& name) {
  const char* base = std::getenv("MAGCAL_TEST_OUTPUT");
  const auto dir =
      std::filesystem::path(base && *base ? base : std::filesystem::temp_directory_path().c_str()) /
      (name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs "magcal ARGS" (ARGS already shell-quoted as needed) with optional environment prefix.
inline RunResult runMagcal(const std::string& args, const std::string& envPrefix = "") {
  const auto dir = freshDir("magcal_run");
  const std::string cmd = envPrefix + " '" + std::string(MAGCAL_BIN_DIR) + "/magcal' " + args +
                          " >'" + (dir / "out").string() + "' 2>'" + (dir / "err").string() + "'";
  const int raw = std::system(cmd.c_str());
  RunResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  std::filesystem::remove_all(dir);
  return r;
}

inline std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

}  // namespace magcal::test
