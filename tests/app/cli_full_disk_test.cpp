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
#include <fstream>

#include "cli_test_support.h"
#include "device_e2e_support.h"
#include "full_disk_support.h"

namespace fs = std::filesystem;
using magcal::test::contains;
using magcal::test::endsOnARecord;
using magcal::test::filesIn;
using magcal::test::freshDir;
using magcal::test::Limited;
using magcal::test::runLimited;
using magcal::test::slurp;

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
                      small);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, (out / "d.csv").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;

  r = runLimited({"fit", (dir / "d.csv").string(), "-o", (out / "cal.json").string()}, 1024);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, (out / "cal.json").string())) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;

  r = runLimited({"apply", (dir / "cal.json").string(), (dir / "d.csv").string(), "-o",
                  (out / "applied.csv").string()},
                 small);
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
                 RLIM_INFINITY);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, full.string())) << r.err;
  EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
  EXPECT_TRUE(fs::is_symlink(full)) << "the device link was replaced";
  fs::remove(full);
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
                      limit);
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
                        8192);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, (out / "s.csv").string())) << r.err;
    EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
    // Standard output on a full device: ENOSPC, named as such.
    r = runLimited({"stream", "--protocol", "mahrs", "--port", port, "--duration", "20"},
                   RLIM_INFINITY, "/dev/full");
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_TRUE(contains(r.err, "standard output")) << r.err;
    EXPECT_TRUE(contains(r.err, "No space left on device")) << r.err;
    const fs::path full = out / "full.csv";  // a device as --output: written in place
    fs::create_symlink("/dev/full", full);
    r = runLimited({"stream", "--protocol", "mahrs", "--port", port, "--duration", "20", "--output",
                    full.string()},
                   RLIM_INFINITY);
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
      {"replay", (dir / "s.rec").string(), "--fast", "--output", (out / "r.csv").string()}, 8192);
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
                   RLIM_INFINITY);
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

namespace {

/// A 9-axis input for `magcal attitude` (level, still, a constant field): 400 rows, ~25 kB out.
std::string writeAttitudeInput(const fs::path& dir) {
  const fs::path path = dir / "imu.csv";
  std::ofstream f(path);
  f << "t,mag_x,mag_y,mag_z,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n";
  for (int i = 0; i < 400; ++i) f << i * 0.01 << ",20,0,40,0,0,-9.8,0,0,0\n";
  return path.string();
}

/// Every previous file in `dir` still holds its own name as content (a failed write replaced none).
void expectPreviousFilesKept(const fs::path& dir, const std::vector<std::string>& names) {
  EXPECT_EQ(filesIn(dir), names) << "a temporary or new file was left behind";
  for (const auto& name : names) EXPECT_EQ(slurp(dir / name), "previous " + name);
}

/// Simulates a tumble and fits it: dir/cal.json, the input of the export and report cases.
bool writeFittedCalibration(const fs::path& dir) {
  return e2e::run(e2e::bin("magcal") +
                  " simulate --scenario tumble --samples 600 --seed 5 --truth " +
                  (dir / "t.json").string() + " -o " + (dir / "d.csv").string()) == 0 &&
         e2e::run(e2e::bin("magcal") + " fit " + (dir / "d.csv").string() + " -o " +
                  (dir / "cal.json").string()) == 0;
}

}  // namespace

TEST(CliFullDisk, ExportAttitudeAndReportKeepThePreviousFile) {
  const fs::path dir = freshDir("magcal_full_disk_export");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  ASSERT_TRUE(writeFittedCalibration(dir));
  const rlim_t limit = 16;  // below every output (the smallest, the EEPROM image, is 68 bytes)
  std::vector<std::string> previous;
  auto expectFailure = [&](const std::vector<std::string>& args, const std::string& name) {
    std::ofstream(out / name) << "previous " << name;
    previous.push_back(name);
    std::sort(previous.begin(), previous.end());
    const Limited r = runLimited(args, limit);
    EXPECT_EQ(r.status, 1) << name << ": " << r.err;
    EXPECT_TRUE(contains(r.err, (out / name).string())) << r.err;
    EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
    expectPreviousFilesKept(out, previous);
  };
  for (const char* format : {"ardupilot", "px4", "motioncal-eeprom", "c-header", "matlab"}) {
    const std::string name = std::string("cal.") + format;
    expectFailure(
        {"export", (dir / "cal.json").string(), "--format", format, "-o", (out / name).string()},
        name);
  }
  const std::string imu = writeAttitudeInput(dir);
  expectFailure({"attitude", imu, "-o", (out / "attitude.csv").string()}, "attitude.csv");

  fs::remove_all(dir);
}

// `magcal report` exists where the GUI libraries were built (MAGCAL_BUILD_GUI).
TEST(CliFullDisk, ReportKeepsThePreviousFile) {
  const fs::path dir = freshDir("magcal_full_disk_report");
  const fs::path out = dir / "out";
  fs::create_directories(out);
  ASSERT_TRUE(writeFittedCalibration(dir));
  const Limited probe = runLimited(
      {"report", (dir / "cal.json").string(), "-o", (dir / "probe.pdf").string()}, RLIM_INFINITY);
  if (probe.status != 0) {
    fs::remove_all(dir);
    GTEST_SKIP() << "report not built here (no GUI libraries): " << probe.err;
  }
  ASSERT_GT(fs::file_size(dir / "probe.pdf"), 4096u);
  std::vector<std::string> previous;
  for (const char* name : {"r.html", "r.pdf"}) {
    std::ofstream(out / name) << "previous " << name;
    previous.insert(std::upper_bound(previous.begin(), previous.end(), name), name);
    const rlim_t limit = 1024;  // the write starts and fails part way (both are > 4 kB)
    const Limited r =
        runLimited({"report", (dir / "cal.json").string(), "-o", (out / name).string()}, limit);
    EXPECT_EQ(r.status, 1) << name << ": " << r.err;
    EXPECT_TRUE(contains(r.err, (out / name).string())) << r.err;
    EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
    expectPreviousFilesKept(out, previous);
  }
  fs::remove_all(dir);
}

namespace {

/// The records of a history database as `magcal history list --json` shows them (-1: it failed).
long historyCount(const std::string& db) {
  std::string out;
  if (e2e::run(e2e::bin("magcal") + " history --db " + db + " list --json", &out) != 0) return -1;
  const auto json = nlohmann::json::parse(out.substr(out.find('[')), nullptr, false);
  return json.is_array() ? static_cast<long>(json.size()) : -1;
}

}  // namespace

// SQLite (rollback journal, the default DELETE mode) on a full disk: the journal keeps the pages
// the commit would change, the commit's write fails, SQLite plays the journal back. The database
// must open afterwards with every earlier record, and the message name it and the reason.
TEST(CliFullDisk, HistoryFitAndRollbackFailCleanlyAndKeepEarlierRecords) {
  const fs::path dir = freshDir("magcal_full_disk_history");
  const std::string db = (dir / "hist.db").string();
  ASSERT_EQ(
      e2e::run(e2e::bin("magcal") + " simulate --scenario tumble --samples 600 --seed 6 --truth " +
               (dir / "t.json").string() + " -o " + (dir / "d.csv").string()),
      0);
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(e2e::run(e2e::bin("magcal") + " fit " + (dir / "d.csv").string() + " -o " +
                       (dir / "cal.json").string() + " --history " + db +
                       " --device-serial SN-FD --device-model M"),
              0);
  ASSERT_EQ(historyCount(db), 2);
  const auto size = static_cast<rlim_t>(fs::file_size(db));  // the database may not grow
  Limited r = runLimited({"fit", (dir / "d.csv").string(), "-o", (dir / "cal2.json").string(),
                          "--history", db, "--device-serial", "SN-FD"},
                         size);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, db)) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
  EXPECT_TRUE(contains(r.err, "is not in the history")) << r.err;
  EXPECT_EQ(historyCount(db), 2);
  EXPECT_EQ(fs::file_size(db), size);

  std::string flash = (dir / "flash.json").string();
  {
    e2e::Sim sim({"--ahrs", "mahrs", "--reference", "none", "--flash", flash});
    ASSERT_TRUE(sim.info.is_object());
    r = runLimited({"history", "--db", db, "rollback", "1", "--port",
                    sim.info.at("ahrs").get<std::string>(), "--protocol", "mahrs"},
                   size);
  }
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, db)) << r.err;
  EXPECT_TRUE(contains(r.err, "File too large")) << r.err;
  EXPECT_TRUE(contains(r.err, "the device was written and verified")) << r.err;
  EXPECT_EQ(historyCount(db), 2);
  EXPECT_FALSE(fs::exists(db + "-journal")) << "SQLite left a hot journal";

  // A report on standard output (`history list --json > FILE`, `fit --json`) on a full device.
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"history", "--db", db, "list", "--json"},
        std::vector<std::string>{"fit", (dir / "d.csv").string(), "-o",
                                 (dir / "cal3.json").string(), "--json"}}) {
    r = runLimited(args, RLIM_INFINITY, "/dev/full");
    EXPECT_EQ(r.status, 1) << args[0] << ": " << r.err;
    EXPECT_TRUE(contains(r.err, "standard output: cannot write: No space left on device")) << r.err;
  }
  fs::remove_all(dir);
}

namespace {

/// Fills the file system holding `dir` to the last block (a filler file written until ENOSPC).
void fillUp(const fs::path& dir) {
  const int fd = ::open((dir / "filler").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const std::string block(4096, 'x');
  while (::write(fd, block.data(), block.size()) > 0) {
  }
  ::close(fd);
}

}  // namespace

// Real ENOSPC on a small tmpfs (needs the right to mount, skipped elsewhere; RLIMIT_FSIZE above
// covers the same writers): the history database on a full file system keeps its records, an
// export onto it leaves the previous file.
TEST(CliFullDisk, HistoryAndExportOnAFullTmpfs) {
  const fs::path dir = freshDir("magcal_full_tmpfs_history");
  const fs::path small = dir / "small";
  fs::create_directories(small);
  if (::mount("tmpfs", small.c_str(), "tmpfs", 0, "size=256k") != 0) {
    const std::string why = std::strerror(errno);
    fs::remove_all(dir);
    GTEST_SKIP() << "cannot mount a tmpfs here: " << why;
  }
  const std::string db = (small / "hist.db").string();
  const std::string fitArgs = " fit " + (dir / "d.csv").string() + " -o " +
                              (dir / "cal.json").string() + " --history " + db;
  const int simulated =
      e2e::run(e2e::bin("magcal") + " simulate --scenario tumble --samples 600" + " --truth " +
               (dir / "t.json").string() + " -o " + (dir / "d.csv").string());
  const int first = e2e::run(e2e::bin("magcal") + fitArgs);
  std::ofstream(small / "cal.px4") << "previous cal.px4";
  fillUp(small);
  const Limited fit = runLimited(
      {"fit", (dir / "d.csv").string(), "-o", (dir / "cal2.json").string(), "--history", db},
      RLIM_INFINITY);
  const long count = historyCount(db);
  const Limited exported = runLimited({"export", (dir / "cal.json").string(), "--format", "px4",
                                       "-o", (small / "cal.px4").string()},
                                      RLIM_INFINITY);
  const std::string previous = slurp(small / "cal.px4");
  fs::remove(small / "filler");
  const int after = e2e::run(e2e::bin("magcal") + fitArgs);  // room again: records normally
  const long countAfter = historyCount(db);
  const auto left = filesIn(small);
  ::umount(small.c_str());
  fs::remove_all(dir);
  ASSERT_EQ(simulated, 0);
  ASSERT_EQ(first, 0);
  EXPECT_EQ(fit.status, 1) << fit.err;
  EXPECT_TRUE(contains(fit.err, db)) << fit.err;
  EXPECT_TRUE(contains(fit.err, "database or disk is full")) << fit.err;
  EXPECT_EQ(count, 1);
  EXPECT_EQ(exported.status, 1) << exported.err;
  EXPECT_TRUE(contains(exported.err, "No space left on device")) << exported.err;
  EXPECT_EQ(previous, "previous cal.px4");
  EXPECT_EQ(after, 0);
  EXPECT_EQ(countAfter, 2);
  EXPECT_EQ(left, (std::vector<std::string>{"cal.px4", "hist.db"}));
}
