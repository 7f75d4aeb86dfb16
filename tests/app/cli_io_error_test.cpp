// Every magcal writer under an I/O error (EIO, as a failing disk or a lost network share gives),
// made by a test-only LD_PRELOAD shim (tests/support/fail_io_preload.c) that fails the writes to
// chosen files after a byte budget, or their fsync. Each writer must exit with status 1 and a
// message naming the file and "Input/output error", leave nothing half-written under the name
// (a previous file stays as it was), a recording must keep its complete records, and a history
// database must open afterwards with every earlier record.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_test_support.h"
#include "device_e2e_support.h"
#include "full_disk_support.h"
#include "tests/support/under_sanitizer.h"

namespace fs = std::filesystem;
using magcal::test::contains;
using magcal::test::endsOnARecord;
using magcal::test::filesIn;
using magcal::test::freshDir;
using magcal::test::q;
using magcal::test::runMagcal;
using magcal::test::RunResult;
using magcal::test::slurp;

namespace {

// The shim cannot go before a sanitizer's runtime (ASan insists on being first in the library
// list, TSan intercepts write itself): these cases run in the ordinary tree only.
using magcal::test::kUnderSanitizer;

/// The environment prefix that makes writes to paths containing `pattern` fail with EIO once
/// `budget` bytes went to them (`fsync`: their fsync fails instead, every write succeeding).
std::string failingIo(const std::string& pattern, long long budget, bool fsync = false) {
  return std::string("LD_PRELOAD='") + MAGCAL_FAIL_IO_PRELOAD + "' MAGCAL_FAIL_IO_PATH='" +
         pattern + "' MAGCAL_FAIL_IO_AFTER=" + std::to_string(budget) +
         " MAGCAL_FAIL_IO_ERRNO=EIO" + (fsync ? " MAGCAL_FAIL_IO_FSYNC=1" : "");
}

class CliIoError : public ::testing::Test {
 protected:
  void SetUp() override {
    if (kUnderSanitizer) GTEST_SKIP() << "LD_PRELOAD shim conflicts with the sanitizer runtime";
    dir_ = freshDir("magcal_io_error");
    out_ = dir_ / "out";
    fs::create_directories(out_);
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  /// Runs `args` with writes under out/ failing after `budget` bytes; `name` (in out/) must keep
  /// the content "previous NAME" it is given here, and out/ hold nothing else.
  RunResult expectFailure(const std::string& args, const std::string& name, long long budget,
                          bool fsync = false) {
    std::ofstream(out_ / name) << "previous " << name;
    previous_.insert(std::upper_bound(previous_.begin(), previous_.end(), name), name);
    RunResult r = runMagcal(args, failingIo(out_.string() + "/", budget, fsync));
    EXPECT_EQ(r.status, 1) << name << ": " << r.err;
    EXPECT_TRUE(contains(r.err, (out_ / name).string())) << r.err;
    EXPECT_TRUE(contains(r.err, "Input/output error")) << r.err;
    EXPECT_EQ(filesIn(out_), previous_) << "a temporary or new file was left behind";
    for (const auto& kept : previous_) EXPECT_EQ(slurp(out_ / kept), "previous " + kept);
    return r;
  }

  void makeInputs() {
    ASSERT_EQ(runMagcal("simulate --scenario tumble --samples 600 --seed 7 -o " +
                        q(dir_ / "d.csv") + " --truth " + q(dir_ / "t.json"))
                  .status,
              0);
    ASSERT_EQ(runMagcal("fit " + q(dir_ / "d.csv") + " -o " + q(dir_ / "cal.json")).status, 0);
  }

  fs::path dir_, out_;
  std::vector<std::string> previous_;
};

}  // namespace

TEST_F(CliIoError, TheShimFailsOnlyTheChosenFiles) {
  // Without the pattern matching, the same run succeeds: the failures below are the shim's.
  RunResult r = runMagcal("simulate --scenario tumble --samples 100 -o " + q(out_ / "d.csv") +
                              " --truth " + q(out_ / "t.json"),
                          failingIo("/no/such/folder/", 0));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_GT(fs::file_size(out_ / "d.csv"), 1000u);
}

TEST_F(CliIoError, FileWritersFailCleanlyAndKeepThePreviousFile) {
  makeInputs();
  // A budget part way into the file: the write starts, then the disk fails.
  expectFailure("simulate --scenario tumble --samples 600 -o " + q(out_ / "sim.csv") + " --truth " +
                    q(dir_ / "t2.json"),
                "sim.csv", 4000);
  expectFailure("fit " + q(dir_ / "d.csv") + " -o " + q(out_ / "cal.json"), "cal.json", 1000);
  // Every write succeeds, the fsync before the rename reports the error (a write-back cache).
  expectFailure("fit " + q(dir_ / "d.csv") + " -o " + q(out_ / "cal-fsync.json"), "cal-fsync.json",
                1 << 30, true);
  expectFailure(
      "apply " + q(dir_ / "cal.json") + " " + q(dir_ / "d.csv") + " -o " + q(out_ / "applied.csv"),
      "applied.csv", 4000);
  for (const char* format : {"ardupilot", "px4", "motioncal-eeprom", "c-header", "matlab"}) {
    const std::string name = std::string("cal.") + format;
    expectFailure(
        "export " + q(dir_ / "cal.json") + " --format " + format + " -o " + q(out_ / name), name,
        0);
  }
  {
    std::ofstream imu(dir_ / "imu.csv");
    imu << "t,mag_x,mag_y,mag_z,acc_x,acc_y,acc_z,gyr_x,gyr_y,gyr_z\n";
    for (int i = 0; i < 400; ++i) imu << i * 0.01 << ",20,0,40,0,0,-9.8,0,0,0\n";
  }
  expectFailure("attitude " + q(dir_ / "imu.csv") + " -o " + q(out_ / "attitude.csv"),
                "attitude.csv", 2000);
}

TEST_F(CliIoError, ReportKeepsThePreviousFile) {
  makeInputs();
  const RunResult probe = runMagcal("report " + q(dir_ / "cal.json") + " -o " + q(dir_ / "p.pdf"));
  if (probe.status != 0) GTEST_SKIP() << "report not built here (no GUI libraries): " << probe.err;
  expectFailure("report " + q(dir_ / "cal.json") + " -o " + q(out_ / "r.pdf"), "r.pdf", 1024);
  expectFailure("report " + q(dir_ / "cal.json") + " -o " + q(out_ / "r.html"), "r.html", 1024);
}

TEST_F(CliIoError, RecordStopsWithStatus1AndKeepsItsCompleteRecords) {
  e2e::Sim sim({"--ahrs", "mahrs", "--reference", "xsens", "--rate", "500"});
  ASSERT_TRUE(sim.info.is_object());
  const std::string session = (out_ / "session.rec").string();
  const long long budget = 48 * 1024;  // under a second of both ports at 500 Hz
  const RunResult r =
      runMagcal("record --port " + sim.info["ahrs"].get<std::string>() +
                    " --protocol mahrs --port2 " + sim.info["reference"].get<std::string>() +
                    " --protocol2 xsens --duration 20 -o " + q(session),
                failingIo(session, budget));
  sim.stop();
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, session)) << r.err;
  EXPECT_TRUE(contains(r.err, "Input/output error")) << r.err;
  ASSERT_TRUE(fs::exists(session));
  EXPECT_LE(fs::file_size(session), static_cast<std::uintmax_t>(budget));
  std::size_t records = 0;
  EXPECT_TRUE(endsOnARecord(session, records)) << "the torn last record was cut off";
  EXPECT_GT(records, 20u);
  const RunResult replay =
      runMagcal("replay " + q(session) + " --fast --output " + q(dir_ / "replay.csv"));
  EXPECT_EQ(replay.status, 0) << replay.err;
  EXPECT_TRUE(contains(replay.err + replay.out, "counter gaps 0")) << replay.err << replay.out;
}

// The database file's own writes fail, its journal's succeed (the pattern ends with '$'): the
// commit fails part way, the journal restores the pages, the database keeps its records.
TEST_F(CliIoError, HistoryKeepsEveryEarlierRecord) {
  makeInputs();
  const std::string db = (dir_ / "hist.db").string();
  ASSERT_EQ(runMagcal("fit " + q(dir_ / "d.csv") + " -o " + q(dir_ / "c1.json") + " --history " +
                      q(db) + " --device-serial SN-IO")
                .status,
            0);
  const RunResult r = runMagcal("fit " + q(dir_ / "d.csv") + " -o " + q(dir_ / "c2.json") +
                                    " --history " + q(db) + " --device-serial SN-IO",
                                failingIo(db + "$", 0));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, db)) << r.err;
  EXPECT_TRUE(contains(r.err, "Input/output error")) << r.err;
  EXPECT_TRUE(contains(r.err, "is not in the history")) << r.err;
  const RunResult list = runMagcal("history --db " + q(db) + " list --json");
  ASSERT_EQ(list.status, 0) << list.err;
  const auto records = nlohmann::json::parse(list.out, nullptr, false);
  ASSERT_TRUE(records.is_array()) << list.out;
  EXPECT_EQ(records.size(), 1u);
  // And the next fit records normally.
  EXPECT_EQ(runMagcal("fit " + q(dir_ / "d.csv") + " -o " + q(dir_ / "c3.json") + " --history " +
                      q(db) + " --device-serial SN-IO")
                .status,
            0);
  EXPECT_EQ(nlohmann::json::parse(runMagcal("history --db " + q(db) + " list --json").out).size(),
            2u);
}
