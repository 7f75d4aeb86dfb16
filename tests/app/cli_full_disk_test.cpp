// Every magcal writer on a full disk: the file size limit (RLIMIT_FSIZE, set in the child before
// exec, SIGXFSZ ignored so write() fails with EFBIG as it fails with ENOSPC on a full file system)
// and /dev/full (ENOSPC) for standard output. Each must exit with status 1 and a message naming
// the file and the reason, leave nothing half-written under the name (nor temporary files), and
// a recording must keep every complete record written before and replay to there.
#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <filesystem>

#include "cli_test_support.h"
#include "device_e2e_support.h"

namespace fs = std::filesystem;
using magcal::test::freshDir;
using magcal::test::slurp;

namespace {

struct Limited {
  int status = -1;
  std::string err;
};

/// Runs bin/magcal with `args`, every file it writes limited to `maxFileBytes`.
Limited runLimited(const std::vector<std::string>& args, rlim_t maxFileBytes, const fs::path& dir,
                   const char* stdoutPath = nullptr) {
  const fs::path err = dir / "stderr.txt";
  pid_t child = ::fork();
  if (child == 0) {
    ::signal(SIGXFSZ, SIG_IGN);  // kept across exec: the write fails with EFBIG instead
    const rlimit limit{maxFileBytes, maxFileBytes};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int o = ::open(stdoutPath ? stdoutPath : "/dev/null", O_WRONLY);
    ::dup2(e, 2);
    ::dup2(o, 1);
    std::vector<std::string> copy = args;
    std::string program = e2e::bin("magcal");
    std::vector<char*> argv{program.data()};
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  Limited r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.err = slurp(err);
  fs::remove(err);
  return r;
}

/// Names of the files in `dir` (to show nothing half-written or temporary was left).
std::vector<std::string> filesIn(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// Walks a recording's records (format: device/recording/recording_format.h): how many there are,
/// and whether the last one ends exactly at the end of the file (no torn tail).
bool endsOnARecord(const std::string& path, std::size_t& records) {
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

bool contains(const std::string& text, const std::string& what) {
  return text.find(what) != std::string::npos;
}

}  // namespace

TEST(CliFullDisk, FileWritersFailCleanlyAndLeaveNothingBehind) {
  const fs::path dir = freshDir("magcal_full_disk");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  // Inputs made without a limit.
  ASSERT_EQ(e2e::run(e2e::bin("magcal") + " simulate --scenario tumble --samples 600 --seed 4 -o " +
                     (dir / "d.csv").string() + " --truth " + (dir / "t.json").string()),
            0);
  ASSERT_EQ(e2e::run(e2e::bin("magcal") + " fit " + (dir / "d.csv").string() + " -o " +
                     (dir / "cal.json").string()),
            0);
  const rlim_t small = 2048;  // far below each output (the CSVs are ~50 kB, cal.json ~3 kB)

  auto r = runLimited({"simulate", "--scenario", "tumble", "--samples", "600", "-o",
                       (out / "d.csv").string(), "--truth", (out / "t.json").string()},
                      small, dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, (out / "d.csv").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;

  r = runLimited({"fit", (dir / "d.csv").string(), "-o", (out / "cal.json").string()}, 1024, dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, (out / "cal.json").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;

  r = runLimited({"apply", (dir / "cal.json").string(), (dir / "d.csv").string(), "-o",
                  (out / "applied.csv").string()},
                 small, dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, (out / "applied.csv").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;

  EXPECT_TRUE(filesIn(out).empty()) << "left behind: " << filesIn(out).front();

  // A device as the output (here /dev/full, ENOSPC, through a link in the test's folder, so a
  // writer that wrongly renamed over its target would replace only the link) is written in
  // place: the failure is reported, the device is not replaced by a plain file.
  const fs::path full = out / "full.csv";
  fs::create_symlink("/dev/full", full);
  r = runLimited({"simulate", "--scenario", "tumble", "--samples", "600", "-o", full.string(),
                  "--truth", (out / "t.json").string()},
                 RLIM_INFINITY, dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, full.string())) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
  EXPECT_TRUE(fs::is_symlink(full)) << "the device link was replaced";
  fs::remove(full);
  fs::remove_all(dir);
}

TEST(CliFullDisk, ReportAndExportFailCleanlyAndLeaveNothingBehind) {
  const fs::path dir = freshDir("magcal_full_disk_report");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  ASSERT_EQ(e2e::run(e2e::bin("magcal") + " simulate --scenario tumble --samples 600 --seed 5 -o " +
                     (dir / "d.csv").string() + " --truth " + (dir / "t.json").string()),
            0);
  ASSERT_EQ(e2e::run(e2e::bin("magcal") + " fit " + (dir / "d.csv").string() + " -o " +
                     (dir / "cal.json").string()),
            0);
  // Each limit is below what the writer needs (a PDF report is ~100 kB, the HTML one ~50 kB, an
  // C header export ~1.3 kB) and above zero, so the write fails part-way; and above the ~200 bytes
  // of the error message, which goes to a file under the same limit.
  for (const char* name : {"report.pdf", "report.html"}) {
    const fs::path target = out / name;
    auto r = runLimited({"report", (dir / "cal.json").string(), "-o", target.string()}, 4096, dir);
    if (contains(r.err, "unavailable in this build")) GTEST_SKIP() << r.err;  // no Qt report
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, target.string())) << r.err;
    EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
    // Without a limit the same command writes it (the limit, not the input, made it fail).
    ASSERT_EQ(runLimited({"report", (dir / "cal.json").string(), "-o", (dir / name).string()},
                         RLIM_INFINITY, dir)
                  .status,
              0);
    EXPECT_GT(fs::file_size(dir / name), 4096u);
  }
  const fs::path params = out / "cal.h";
  auto r = runLimited(
      {"export", (dir / "cal.json").string(), "--format", "c-header", "-o", params.string()}, 512,
      dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, params.string())) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
  EXPECT_TRUE(filesIn(out).empty()) << "left behind: " << filesIn(out).front();
  fs::remove_all(dir);
}

TEST(CliFullDisk, RecordStopsWithStatus1AndTheRecordingReplaysToItsLastCompleteRecord) {
  const fs::path dir = freshDir("magcal_full_disk_record");
  e2e::Sim sim({"--ahrs", "mahrs", "--reference", "xsens", "--rate", "500"});
  ASSERT_TRUE(sim.info.is_object());
  const std::string session = (dir / "session.rec").string();
  const rlim_t limit = 64 * 1024;  // ~1 s of both ports at 500 Hz
  auto r = runLimited({"record", "--port", sim.info["ahrs"].get<std::string>(), "--protocol",
                       "mahrs", "--port2", sim.info["reference"].get<std::string>(), "--protocol2",
                       "xsens", "--duration", "20", "-o", session},
                      limit, dir);
  sim.stop();
  EXPECT_EQ(r.status, 1) << r.err;  // not 134 (abort), and long before --duration
  EXPECT_TRUE(contains(r.err, session)) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
  ASSERT_TRUE(fs::exists(session));
  EXPECT_LE(fs::file_size(session), limit);
  EXPECT_GT(fs::file_size(session), limit / 2);
  std::size_t records = 0;
  EXPECT_TRUE(endsOnARecord(session, records)) << "the torn last record was cut off";
  EXPECT_GT(records, 20u);

  for (int port = 0; port < 2; ++port) {
    const std::string csv = (dir / ("replay" + std::to_string(port) + ".csv")).string();
    std::string log;
    ASSERT_EQ(e2e::run(e2e::bin("magcal") + " replay " + session + " --fast --port-index " +
                           std::to_string(port) + " --output " + csv,
                       &log),
              0)
        << log;
    EXPECT_TRUE(contains(log, "counter gaps 0")) << log;
    EXPECT_TRUE(contains(log, "checksum errors 0")) << log;
    EXPECT_GE(e2e::readCsv(csv).rows.size(), 100u) << log;
  }
  fs::remove_all(dir);
}

TEST(CliFullDisk, StreamAndReplayOutputsFailCleanly) {
  const fs::path dir = freshDir("magcal_full_disk_stream");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  {
    e2e::Sim sim({"--ahrs", "mahrs", "--rate", "500"});
    ASSERT_TRUE(sim.info.is_object());
    const std::string port = sim.info["ahrs"].get<std::string>();
    auto r = runLimited({"stream", "--protocol", "mahrs", "--port", port, "--duration", "20",
                         "--output", (out / "s.csv").string()},
                        8192, dir);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, (out / "s.csv").string())) << r.err;
    EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
    // Standard output on a full device: ENOSPC, named as such.
    r = runLimited({"stream", "--protocol", "mahrs", "--port", port, "--duration", "20"},
                   RLIM_INFINITY, dir, "/dev/full");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "standard output")) << r.err;
    EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
    const fs::path full = out / "full.csv";  // a device as --output: written in place
    fs::create_symlink("/dev/full", full);
    r = runLimited({"stream", "--protocol", "mahrs", "--port", port, "--duration", "20", "--output",
                    full.string()},
                   RLIM_INFINITY, dir);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
    EXPECT_TRUE(fs::is_symlink(full)) << "the device link was replaced";
    fs::remove(full);
    // A recording to replay below.
    ASSERT_EQ(e2e::run(e2e::bin("magcal") + " record --port " + port +
                       " --protocol mahrs --duration 1 -o " + (dir / "s.rec").string()),
              0);
  }
  auto r = runLimited(
      {"replay", (dir / "s.rec").string(), "--fast", "--output", (out / "r.csv").string()}, 8192,
      dir);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, (out / "r.csv").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
  EXPECT_TRUE(filesIn(out).empty()) << "left behind: " << filesIn(out).front();
  fs::remove_all(dir);
}

// The same on a file system that is really full (ENOSPC): a 64 KiB tmpfs. Needs the right to
// mount (root in a container that allows it); skipped elsewhere, RLIMIT_FSIZE above covers it.
TEST(CliFullDisk, RecordOnAFullTmpfsStopsWithNoSpaceLeft) {
  const fs::path dir = freshDir("magcal_full_tmpfs");
  const fs::path small = dir / "small";
  fs::create_directories(small);
  if (::mount("tmpfs", small.c_str(), "tmpfs", 0, "size=64k") != 0) {
    const std::string why = std::strerror(errno);
    fs::remove_all(dir);
    GTEST_SKIP() << "cannot mount a tmpfs here: " << why;
  }
  e2e::Sim sim({"--ahrs", "mahrs", "--reference", "xsens", "--rate", "500"});
  const std::string session = (small / "session.rec").string();
  Limited r;
  if (sim.info.is_object())
    r = runLimited({"record", "--port", sim.info["ahrs"].get<std::string>(), "--protocol", "mahrs",
                    "--port2", sim.info["reference"].get<std::string>(), "--protocol2", "xsens",
                    "--duration", "20", "-o", session},
                   RLIM_INFINITY, dir);
  sim.stop();
  std::size_t records = 0;
  const bool whole = endsOnARecord(session, records);
  std::string log;
  const int replay = e2e::run(
      e2e::bin("magcal") + " replay " + session + " --fast --output " + (dir / "r.csv").string(),
      &log);
  ::umount(small.c_str());
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, session)) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
  EXPECT_TRUE(whole);
  EXPECT_GT(records, 20u);
  EXPECT_EQ(replay, 0) << log;
  EXPECT_TRUE(contains(log, "counter gaps 0")) << log;
  fs::remove_all(dir);
}
