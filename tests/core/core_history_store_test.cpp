// Calibration history: migrations, records, list/diff/drift, transactions, two processes writing
// at once, and clear errors. Every TEST_P runs on SQLite and, with MAGCAL_TEST_PG, on PostgreSQL.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <set>

#include "core/history/history_store.h"
#include "core/history/migrations.h"
#include "tests/core/core_history_test_support.h"

namespace magcal::history {
namespace {

using test::sampleCalibration;

HistoryRecord recordFor(const std::string& serial, double hardX, const std::string& when) {
  HistoryRecord r;
  r.recordedUtc = when;
  r.kind = "fit";
  r.station = "bench-2";
  r.operatorName = "Ada";
  r.device = {"mAHRS-1", serial, "1.4.2", "mahrs"};
  r.calibration = sampleCalibration(hardX);
  r.validation = validationOf(r.calibration.fit);
  r.report = "/reports/" + serial + ".pdf";
  return r;
}

class HistoryStoreTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    MAGCAL_REQUIRE_BACKEND(GetParam());
    db_ = std::make_unique<test::TestDatabase>(
        GetParam(), ::testing::UnitTest::GetInstance()->current_test_info()->name());
  }
  [[nodiscard]] const std::string& target() const { return db_->target(); }
  std::unique_ptr<test::TestDatabase> db_;
};

TEST_P(HistoryStoreTest, FreshDatabaseIsMigratedToTheLastVersionOnce) {
  const int latest = historyMigrations().back().version;
  {
    auto store = HistoryStore::open(target());
    EXPECT_EQ(store.schemaVersion(), latest);
  }
  auto store = HistoryStore::open(target());  // reopening applies nothing twice
  const auto rows = store.connection().query("SELECT version FROM schema_version ORDER BY version");
  ASSERT_EQ(rows.size(), historyMigrations().size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    EXPECT_EQ(rows[i].integer(0), historyMigrations()[i].version);
}

TEST_P(HistoryStoreTest, OlderSchemaIsUpgradedKeepingItsRecords) {
  {
    auto connection = openSqlConnection(target(), true);
    const std::vector<Migration> first(historyMigrations().begin(),
                                       historyMigrations().begin() + 1);
    ASSERT_EQ(applyMigrations(*connection, first), 1);
    // A record written by a version-1 magcal (no rollback_of column yet).
    connection->query(
        "INSERT INTO calibration_session (recorded_utc, kind, station, operator_name, "
        "device_model, device_serial, device_firmware, device_protocol, calibration_json, unit, "
        "hard_iron_x, hard_iron_y, hard_iron_z, field_strength, verdict, verdict_reasons, report, "
        "write_back, write_back_trace) VALUES (?, 'fit', 's', 'o', 'm', 'SN-OLD', 'f', 'mahrs', ?, "
        "'uT', 7.5, -3.25, 40.0, 48.5, 'pass', '', '', 'not attempted', '')",
        {std::string("2026-01-01T00:00:00Z"), io::toJson(sampleCalibration(7.5)).dump()});
  }
  auto store = HistoryStore::open(target());
  EXPECT_EQ(store.schemaVersion(), historyMigrations().back().version);
  const auto old = store.list("SN-OLD");
  ASSERT_EQ(old.size(), 1u);
  EXPECT_DOUBLE_EQ(old[0].calibration.fit.calibration.hardIron.x(), 7.5);
  EXPECT_FALSE(old[0].rollbackOf.has_value());
  HistoryRecord rollback = recordFor("SN-OLD", 7.5, "2026-02-01T00:00:00Z");
  rollback.rollbackOf = old[0].id;
  const auto id = store.add(rollback);
  EXPECT_EQ(store.find(id)->rollbackOf, old[0].id);
}

TEST_P(HistoryStoreTest, NewerSchemaIsRefusedNamingTheVersion) {
  {
    auto store = HistoryStore::open(target());
    store.connection().query(
        "INSERT INTO schema_version (version, applied_utc, description) VALUES (99, 'x', "
        "'future')");
  }
  try {
    (void)HistoryStore::open(target());
    FAIL() << "a schema newer than this build was accepted";
  } catch (const SqlError& e) {
    EXPECT_EQ(e.kind(), SqlFailure::Schema);
    EXPECT_NE(std::string(e.what()).find("schema version 99 is newer"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("history database '"), std::string::npos) << e.what();
  }
}

TEST_P(HistoryStoreTest, RecordRoundTripsEveryField) {
  auto store = HistoryStore::open(target());
  HistoryRecord r = recordFor("SN-1", 12.345678901234567, "2026-12-14T10:00:00Z");
  r.kind = "wizard";
  r.validation.headingRmsDeg = 0.61;
  r.validation.headingMaxDeg = 1.9;
  r.validation.pass = false;
  r.validation.reasons = {"heading RMS above 0.5 deg", "coverage 0.80 below 0.85"};
  r.writeBack = "verified";
  r.writeBackTrace = "device info\nCalBegin\nCalCommit";
  const auto id = store.add(r);
  const auto back = store.find(id);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->id, id);
  EXPECT_EQ(back->recordedUtc, r.recordedUtc);
  EXPECT_EQ(back->kind, "wizard");
  EXPECT_EQ(back->station, "bench-2");
  EXPECT_EQ(back->operatorName, "Ada");
  EXPECT_EQ(back->device.model, "mAHRS-1");
  EXPECT_EQ(back->device.serial, "SN-1");
  EXPECT_EQ(back->device.firmware, "1.4.2");
  EXPECT_EQ(back->device.protocol, "mahrs");
  // Doubles survive both back ends bit for bit (PostgreSQL gets them as %.17g text).
  EXPECT_EQ(back->calibration.fit.calibration.hardIron, r.calibration.fit.calibration.hardIron);
  EXPECT_EQ(back->calibration.fit.calibration.softIron, r.calibration.fit.calibration.softIron);
  EXPECT_EQ(back->calibration.fit.calibration.fieldStrength, 48.5);
  EXPECT_EQ(back->validation.residualRms, 0.21);
  EXPECT_EQ(back->validation.coverageFraction, 0.92);
  EXPECT_EQ(back->validation.predictedHeadingErrorDeg, 0.8);
  EXPECT_EQ(back->validation.headingRmsDeg, 0.61);
  EXPECT_EQ(back->validation.headingMaxDeg, 1.9);
  EXPECT_FALSE(back->validation.pass);
  EXPECT_EQ(back->validation.reasons, r.validation.reasons);
  EXPECT_EQ(back->report, "/reports/SN-1.pdf");
  EXPECT_EQ(back->writeBack, "verified");
  EXPECT_EQ(back->writeBackTrace, r.writeBackTrace);
  EXPECT_FALSE(back->rollbackOf.has_value());

  const auto plain = store.find(store.add(recordFor("SN-1", 1.0, "")));
  ASSERT_TRUE(plain.has_value());
  EXPECT_GT(plain->id, id);
  EXPECT_FALSE(plain->validation.headingRmsDeg.has_value());
  EXPECT_EQ(plain->recordedUtc.size(), 20u) << plain->recordedUtc;  // filled: YYYY-MM-DDTHH:MM:SSZ
  EXPECT_FALSE(store.find(id + 1000).has_value());
}

TEST_P(HistoryStoreTest, ListFiltersByDeviceOldestFirst) {
  auto store = HistoryStore::open(target());
  store.add(recordFor("SN-A", 3.0, "2026-12-03T00:00:00Z"));
  store.add(recordFor("SN-B", 9.0, "2026-12-02T00:00:00Z"));
  store.add(recordFor("SN-A", 1.0, "2026-12-01T00:00:00Z"));
  store.add(recordFor("SN-A", 2.0, "2026-12-02T00:00:00Z"));
  EXPECT_EQ(store.count(), 4);
  const auto a = store.list("SN-A");
  ASSERT_EQ(a.size(), 3u);
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_DOUBLE_EQ(a[i].calibration.fit.calibration.hardIron.x(), 1.0 + static_cast<double>(i));
  const auto newest = store.list("SN-A", 2);
  ASSERT_EQ(newest.size(), 2u);
  EXPECT_DOUBLE_EQ(newest[0].calibration.fit.calibration.hardIron.x(), 2.0);
  EXPECT_DOUBLE_EQ(newest[1].calibration.fit.calibration.hardIron.x(), 3.0);
  EXPECT_EQ(store.list().size(), 4u);
  EXPECT_TRUE(store.list("SN-none").empty());
}

TEST_P(HistoryStoreTest, DiffAndDriftFollowTheParameters) {
  auto store = HistoryStore::open(target());
  HistoryRecord later = recordFor("SN-D", 14.5, "2026-12-10T00:00:00Z");
  later.calibration.fit.calibration.fieldStrength = 49.0;
  later.calibration.fit.calibration.softIron(0, 1) =
      later.calibration.fit.calibration.softIron(1, 0) = 0.04;
  later.validation.headingRmsDeg = 0.7;
  const auto idA = store.add(recordFor("SN-D", 12.0, "2026-12-01T00:00:00Z"));
  const auto idB = store.add(later);
  const auto changes = diffRecords(*store.find(idA), *store.find(idB));
  auto change = [&](const std::string& name) {
    for (const auto& c : changes)
      if (c.name == name) return c;
    ADD_FAILURE() << "no " << name;
    return ParameterChange{};
  };
  EXPECT_NEAR(*change("hard_iron_x").delta(), 2.5, 1e-12);
  EXPECT_EQ(*change("hard_iron_y").delta(), 0.0);
  EXPECT_NEAR(*change("soft_iron_xy").delta(), 0.03, 1e-12);
  EXPECT_NEAR(*change("field_strength").delta(), 0.5, 1e-12);
  EXPECT_FALSE(change("heading_rms_deg").before.has_value());
  EXPECT_EQ(change("heading_rms_deg").after, 0.7);

  const auto drift = driftOf(store.list("SN-D"));
  ASSERT_EQ(drift.size(), 2u);
  EXPECT_EQ(drift[0].id, idA);
  EXPECT_NEAR(drift[0].hardIronNorm, Eigen::Vector3d(12.0, -3.25, 40.0).norm(), 1e-12);
  EXPECT_NEAR(drift[1].hardIron.x(), 14.5, 1e-12);
  EXPECT_EQ(drift[1].fieldStrength, 49.0);
}

TEST_P(HistoryStoreTest, FailedWritesLeaveNothingBehind) {
  auto store = HistoryStore::open(target());
  store.add(recordFor("SN-T", 1.0, ""));
  HistoryRecord dangling = recordFor("SN-T", 2.0, "");
  dangling.rollbackOf = 424242;  // no such record: the foreign key refuses it
  try {
    store.add(dangling);
    FAIL() << "a rollback of a missing record was stored";
  } catch (const SqlError& e) {
    EXPECT_EQ(e.kind(), SqlFailure::Constraint) << e.what();
  }
  try {
    Transaction transaction(store.connection());
    store.connection().query("DELETE FROM calibration_session");
    throw std::runtime_error("failure half way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(store.count(), 1);
  store.add(recordFor("SN-T", 3.0, ""));  // the connection is usable after both failures
  EXPECT_EQ(store.count(), 2);
}

TEST_P(HistoryStoreTest, DamagedRecordIsReportedAsCorruptNamingIt) {
  auto store = HistoryStore::open(target());
  const auto id = store.add(recordFor("SN-C", 1.0, ""));
  store.connection().query("UPDATE calibration_session SET calibration_json = ? WHERE id = ?",
                           {std::string("{\"hard_iron\": [1, 2"), id});
  try {
    (void)store.find(id);
    FAIL() << "a damaged calibration was read";
  } catch (const SqlError& e) {
    EXPECT_EQ(e.kind(), SqlFailure::Corrupt);
    EXPECT_NE(std::string(e.what()).find("record " + std::to_string(id)), std::string::npos)
        << e.what();
  }
  if (GetParam() != "sqlite") return;  // PostgreSQL's typed columns refuse text outright
  const auto other = store.add(recordFor("SN-C", 2.0, ""));
  store.connection().query("UPDATE calibration_session SET residual_rms = 'n/a' WHERE id = ?",
                           {other});
  try {
    (void)store.find(other);
    FAIL() << "text in a numeric column was read";
  } catch (const SqlError& e) {
    EXPECT_EQ(e.kind(), SqlFailure::Corrupt);
    EXPECT_NE(std::string(e.what()).find("numeric column holds text"), std::string::npos)
        << e.what();
  }
}

TEST_P(HistoryStoreTest, TwoProcessesWritingAtOnceLoseNothing) {
  // Both processes open the fresh database (migrating it) and write as fast as they can, released
  // together by one byte on a pipe.
  constexpr int kProcesses = 2, kRecordsEach = 40;
  int gate[2];
  ASSERT_EQ(::pipe(gate), 0);
  std::vector<pid_t> children;
  for (int p = 0; p < kProcesses; ++p) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      ::close(gate[1]);
      char go = 0;
      if (::read(gate[0], &go, 1) != 1) ::_exit(3);
      try {
        auto store = HistoryStore::open(target());
        for (int i = 0; i < kRecordsEach; ++i)
          store.add(recordFor("SN-P" + std::to_string(p), i, ""));
      } catch (const std::exception& e) {
        std::fprintf(stderr, "child %d: %s\n", p, e.what());
        ::_exit(1);
      }
      ::_exit(0);
    }
    children.push_back(pid);
  }
  ::close(gate[0]);
  const char go[kProcesses] = {};
  ASSERT_EQ(::write(gate[1], go, kProcesses), kProcesses);
  ::close(gate[1]);
  for (pid_t pid : children) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "writer failed";
  }
  auto store = HistoryStore::open(target());
  EXPECT_EQ(store.count(), kProcesses * kRecordsEach);
  std::set<std::int64_t> ids;
  for (int p = 0; p < kProcesses; ++p) {
    const auto records = store.list("SN-P" + std::to_string(p));
    EXPECT_EQ(records.size(), static_cast<std::size_t>(kRecordsEach));
    std::set<double> hardX;
    for (const auto& r : records) {
      ids.insert(r.id);
      hardX.insert(r.calibration.fit.calibration.hardIron.x());
    }
    EXPECT_EQ(hardX.size(), static_cast<std::size_t>(kRecordsEach));
  }
  EXPECT_EQ(ids.size(), static_cast<std::size_t>(kProcesses * kRecordsEach));
}

INSTANTIATE_TEST_SUITE_P(Backends, HistoryStoreTest, ::testing::Values("sqlite", "postgres"),
                         [](const auto& info) { return info.param; });

TEST(HistoryErrors, CorruptSqliteFileIsNamedAndNotTouched) {
  test::TestDatabase db("sqlite", "corrupt");
  const std::string garbage(4096, 'x');
  std::ofstream(db.target()) << garbage;
  try {
    (void)HistoryStore::open(db.target());
    FAIL() << "a corrupt file opened";
  } catch (const SqlError& e) {
    EXPECT_EQ(e.kind(), SqlFailure::Corrupt);
    EXPECT_NE(std::string(e.what()).find(db.target()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a SQLite database"), std::string::npos) << e.what();
  }
  std::ifstream in(db.target());
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), garbage);
}

TEST(HistoryErrors, MissingFileIsNotCreatedForReading) {
  test::TestDatabase db("sqlite", "missing");
  try {
    (void)HistoryStore::open(db.target(), false);
    FAIL() << "opened a missing file";
  } catch (const SqlError& e) {
    EXPECT_EQ(e.kind(), SqlFailure::Unreachable);
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(db.target()));
  try {
    (void)HistoryStore::open((db.dir() / "no-such-folder" / "h.db").string());
    FAIL() << "opened a file in a missing folder";
  } catch (const SqlError& e) {
    EXPECT_EQ(e.kind(), SqlFailure::Unreachable);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

TEST(HistoryErrors, LockHeldTooLongIsReportedAsLockedAndNothingIsWritten) {
  test::TestDatabase db("sqlite", "locked");
  (void)HistoryStore::open(db.target());
  auto holder = openSqlConnection(db.target(), false);
  holder->beginWrite();  // another writer's transaction that does not end
  auto store = HistoryStore::open(db.target(), false, 300);
  try {
    store.add(recordFor("SN-L", 1.0, ""));
    FAIL() << "wrote through a held lock";
  } catch (const SqlError& e) {
    EXPECT_EQ(e.kind(), SqlFailure::Locked);
    EXPECT_NE(std::string(e.what()).find("locked"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(db.target()), std::string::npos) << e.what();
  }
  holder->rollback();
  EXPECT_EQ(store.count(), 0);
  store.add(recordFor("SN-L", 1.0, ""));  // once the lock is gone, writing works
  EXPECT_EQ(store.count(), 1);
}

TEST(HistoryErrors, UnreachableServerIsNamedWithoutItsPassword) {
  const std::string target =
      "host=/nonexistent-magcal-socket-dir dbname=magcal user=station password=secret";
  try {
    (void)HistoryStore::open(target);
    FAIL() << "connected to nothing";
  } catch (const SqlError& e) {
    EXPECT_EQ(e.kind(), SqlFailure::Unreachable);
    const std::string what = e.what();
    EXPECT_NE(what.find("cannot connect"), std::string::npos) << what;
    EXPECT_NE(what.find("dbname=magcal"), std::string::npos) << what;
    EXPECT_EQ(what.find("secret"), std::string::npos) << what;
  }
}

TEST(HistoryTargets, FormsAreRecognisedAndPlaceholdersNumbered) {
  EXPECT_TRUE(isPostgresTarget("postgresql://u@db.example/magcal"));
  EXPECT_TRUE(isPostgresTarget("postgres://db/magcal"));
  EXPECT_TRUE(isPostgresTarget("host=/var/run/postgresql dbname=magcal"));
  EXPECT_TRUE(isPostgresTarget("dbname=magcal"));
  EXPECT_FALSE(isPostgresTarget("history.db"));
  EXPECT_FALSE(isPostgresTarget("/srv/magcal/history.sqlite"));
  EXPECT_FALSE(isPostgresTarget("./a=b.db"));
  EXPECT_EQ(numberedPlaceholders("SELECT a FROM t WHERE b = ? AND c = '?' AND d = ?"),
            "SELECT a FROM t WHERE b = $1 AND c = '?' AND d = $2");
  EXPECT_EQ(redactedTarget("postgresql://u:pw@h/db"), "postgresql://u:***@h/db");
  EXPECT_EQ(redactedTarget("host=h password='a b' dbname=d"), "host=h password=*** dbname=d");
  EXPECT_EQ(redactedTarget("postgres://h/db?sslmode=require&password=pw"),
            "postgres://h/db?sslmode=require&password=***");
}

}  // namespace
}  // namespace magcal::history
