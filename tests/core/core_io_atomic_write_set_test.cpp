// io::writeFilesAtomically: a set of files is written all or none. A failure of any one leaves
// no file of the set and no temporary, and files already under those names unchanged; on
// success every file holds its whole content. The failure is real: RLIMIT_FSIZE in a forked
// child (SIGXFSZ ignored, so write(2) fails with EFBIG as on a full disk) and a missing folder.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/io/atomic_write.h"

namespace fs = std::filesystem;
using magcal::io::FileContent;
using magcal::io::writeFilesAtomically;

namespace {

fs::path freshDir(const char* name) {
  const fs::path dir = fs::temp_directory_path() / (std::string(name) + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> namesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(AtomicWriteSetTest, WritesEveryFileWhole) {
  const fs::path dir = freshDir("atomic_set_ok");
  writeFilesAtomically(
      {{(dir / "a.json").string(), "{}\n"}, {(dir / "b.pdf").string(), std::string(100000, 'x')}});
  EXPECT_EQ(readAll(dir / "a.json"), "{}\n");
  EXPECT_EQ(fs::file_size(dir / "b.pdf"), 100000u);
  EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"a.json", "b.pdf"}));
  fs::remove_all(dir);
}

TEST(AtomicWriteSetTest, AFileThatCannotBeCreatedLeavesNoneOfTheSet) {
  const fs::path dir = freshDir("atomic_set_missing");
  { std::ofstream(dir / "a.json") << "before\n"; }
  try {
    writeFilesAtomically(
        {{(dir / "a.json").string(), "new\n"}, {(dir / "no" / "such" / "b.json").string(), "x"}});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "no" / "such" / "b.json").string()),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(readAll(dir / "a.json"), "before\n");
  EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"a.json"}));
  fs::remove_all(dir);
}

// The second file is cut short part way by a file-size limit after the first was written whole:
// the first's temporary goes too, the earlier files under both names stay.
TEST(AtomicWriteSetTest, AFullDiskPartWayLeavesNoneOfTheSet) {
  const fs::path dir = freshDir("atomic_set_full");
  { std::ofstream(dir / "a.json") << "a before\n"; }
  { std::ofstream(dir / "b.pdf") << "b before\n"; }
  constexpr rlim_t kLimit = 4096;
  int pipeFd[2];
  ASSERT_EQ(::pipe(pipeFd), 0);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::close(pipeFd[0]);
    signal(SIGXFSZ, SIG_IGN);
    rlimit limit{kLimit, kLimit};
    setrlimit(RLIMIT_FSIZE, &limit);
    std::string message = "no error";
    try {
      writeFilesAtomically({{(dir / "a.json").string(), std::string(1000, 'a')},
                            {(dir / "b.pdf").string(), std::string(3 * kLimit, 'b')}});
    } catch (const std::exception& e) {
      message = e.what();
    }
    (void)!::write(pipeFd[1], message.data(), message.size());
    ::_exit(0);
  }
  ::close(pipeFd[1]);
  std::string message;
  char buffer[512];
  for (ssize_t n; (n = ::read(pipeFd[0], buffer, sizeof buffer)) > 0;) message.append(buffer, n);
  ::close(pipeFd[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_NE(message.find((dir / "b.pdf").string() + ": cannot write: " + std::strerror(EFBIG)),
            std::string::npos)
      << message;
  EXPECT_EQ(readAll(dir / "a.json"), "a before\n");
  EXPECT_EQ(readAll(dir / "b.pdf"), "b before\n");
  EXPECT_EQ(namesIn(dir), (std::vector<std::string>{"a.json", "b.pdf"}));
  fs::remove_all(dir);
}
