// `magcal fit --history` and `magcal history` as a user runs them, on SQLite and (with
// MAGCAL_TEST_PG) PostgreSQL: records, list/show/diff/drift, two magcal processes writing at
// once, a rollback into the simulated AHRS verified by read-back, and clear errors.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>

#include "cli_test_support.h"
#include "device_e2e_support.h"
#include "tests/core/core_history_test_support.h"

namespace {

using magcal::test::q;
using magcal::test::runMagcal;
using magcal::test::slurp;
using nlohmann::json;

// Single-quoted for the shell, quotes inside included (libpq's options='-c search_path=...').
std::string shellQuoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

class CliHistoryTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    MAGCAL_REQUIRE_BACKEND(GetParam());
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    db_ = std::make_unique<magcal::test::TestDatabase>(GetParam(),
                                                       "cli_" + name.substr(0, name.find('/')));
    dir_ = magcal::test::freshDir("cli_history");
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  [[nodiscard]] std::string db() const { return shellQuoted(db_->target()); }

  // Simulated data and a fit recorded for device `serial`; returns the calibration file's JSON.
  json fitRecorded(const std::string& name, int seed, const std::string& serial,
                   double field = 50) {
    const auto data = dir_ / (name + ".csv"), cal = dir_ / (name + ".json");
    EXPECT_EQ(runMagcal("simulate --scenario tumble --samples 600 --seed " + std::to_string(seed) +
                        " --field " + std::to_string(field) + " -o " + q(data) + " --truth " +
                        q(dir_ / "t.json"))
                  .status,
              0);
    const auto r = runMagcal("fit " + q(data) + " -o " + q(cal) + " --history " + db() +
                             " --device-serial " + serial +
                             " --device-model mAHRS-1 --device-protocol mahrs --operator Ada"
                             " --station bench-2");
    EXPECT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("recorded as history record"), std::string::npos) << r.out;
    return json::parse(slurp(cal));
  }

  json history(const std::string& args) {
    const auto r = runMagcal("history --db " + db() + " " + args + " --json");
    EXPECT_EQ(r.status, 0) << args << "\n" << r.out << r.err;
    return json::parse(r.out, nullptr, false);
  }

  std::unique_ptr<magcal::test::TestDatabase> db_;
  std::filesystem::path dir_;
};

TEST_P(CliHistoryTest, FitsAreRecordedListedComparedAndFollowed) {
  const json first = fitRecorded("a", 3, "SN-42", 50);
  const json second = fitRecorded("b", 4, "SN-42", 46);
  fitRecorded("c", 5, "SN-7");

  const json all = history("list");
  ASSERT_EQ(all.size(), 3u);
  const json mine = history("list --serial SN-42");
  ASSERT_EQ(mine.size(), 2u);
  const auto idA = mine[0]["id"].get<long>(), idB = mine[1]["id"].get<long>();
  EXPECT_EQ(mine[0]["device"]["model"], "mAHRS-1");
  EXPECT_EQ(mine[0]["operator"], "Ada");
  EXPECT_EQ(mine[0]["station"], "bench-2");
  EXPECT_EQ(mine[0]["kind"], "fit");
  EXPECT_EQ(mine[0]["validation"]["verdict"], "pass");

  const json shown = history("show " + std::to_string(idA));
  EXPECT_EQ(shown["calibration"]["hard_iron"], first["hard_iron"]);
  EXPECT_EQ(shown["calibration"]["soft_iron"], first["soft_iron"]);
  EXPECT_EQ(shown["calibration"]["provenance"]["input_sha256"],
            first["provenance"]["input_sha256"]);
  EXPECT_NE(shown["report"].get<std::string>().find("Hard iron"), std::string::npos)
      << shown["report"];

  const json diff = history("diff " + std::to_string(idA) + " " + std::to_string(idB));
  std::map<std::string, json> byName;
  for (const auto& c : diff["changes"]) byName[c["name"]] = c;
  for (int i = 0; i < 3; ++i) {
    const std::string name = std::string("hard_iron_") + "xyz"[i];
    EXPECT_NEAR(byName[name]["delta"].get<double>(),
                second["hard_iron"][i].get<double>() - first["hard_iron"][i].get<double>(), 1e-9);
  }
  // The simulated field went from 50 to 46 uT; both fits are in uT.
  EXPECT_NEAR(byName["field_strength"]["delta"].get<double>(),
              second["field_strength"].get<double>() - first["field_strength"].get<double>(), 1e-9);
  // R carries the overall scale the fit pins, so it follows the 4 uT step only roughly.
  EXPECT_LT(byName["field_strength"]["delta"].get<double>(), -2.0);
  EXPECT_TRUE(byName.count("predicted_heading_error_deg"));

  const json drift = history("drift --serial SN-42");
  ASSERT_EQ(drift["points"].size(), 2u);
  EXPECT_EQ(drift["points"][0]["id"], idA);
  EXPECT_EQ(drift["points"][1]["hard_iron"], second["hard_iron"]);
  EXPECT_NEAR(drift["points"][1]["field_strength"].get<double>(),
              second["field_strength"].get<double>(), 1e-12);

  const auto text = runMagcal("history --db " + db() + " drift --serial SN-42");
  EXPECT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("hard iron moved"), std::string::npos) << text.out;
}

TEST_P(CliHistoryTest, TwoMagcalProcessesWritingAtOnceLoseNothing) {
  constexpr int kFitsEach = 6;
  ASSERT_EQ(runMagcal("simulate --scenario tumble --samples 300 --seed 9 -o " + q(dir_ / "d.csv") +
                      " --truth " + q(dir_ / "t.json"))
                .status,
            0);
  const std::string magcal = "'" + std::string(MAGCAL_BIN_DIR) + "/magcal'";
  std::string script;
  for (const char* station : {"P1", "P2"})
    script += "( for i in $(seq " + std::to_string(kFitsEach) + "); do " + magcal + " fit " +
              q(dir_ / "d.csv") + " -o " + q(dir_ / (std::string(station) + "-$i.json")) +
              " --history " + db() + " --station " + station + " --device-serial SN-" + station +
              " >/dev/null || echo FAILED; done ) &\n";
  std::ofstream(dir_ / "writers.sh") << script << "wait\n";
  std::string log;
  ASSERT_EQ(e2e::run("bash " + q(dir_ / "writers.sh"), &log), 0) << log;
  EXPECT_EQ(log.find("FAILED"), std::string::npos) << log;
  const json all = history("list");
  ASSERT_EQ(all.size(), 2u * kFitsEach);
  std::set<long> ids;
  std::map<std::string, int> perStation;
  for (const auto& r : all) {
    ids.insert(r["id"].get<long>());
    ++perStation[r["station"].get<std::string>()];
  }
  EXPECT_EQ(ids.size(), 2u * kFitsEach);
  EXPECT_EQ(perStation["P1"], kFitsEach);
  EXPECT_EQ(perStation["P2"], kFitsEach);
}

TEST_P(CliHistoryTest, RollbackWritesTheStoredCalibrationAndRecordsIt) {
  const json old = fitRecorded("old", 3, "SN-R");
  fitRecorded("new", 4, "SN-R");
  const json list = history("list --serial SN-R");
  ASSERT_EQ(list.size(), 2u);
  const long oldId = list[0]["id"].get<long>();
  const std::string flash = (dir_ / "flash.json").string();
  std::string log;
  {
    e2e::Sim sim({"--ahrs", "mahrs", "--reference", "none", "--flash", flash});
    ASSERT_TRUE(sim.info.is_object());
    const int rc = e2e::run(e2e::bin("magcal") + " history --db " + db() + " rollback " +
                                std::to_string(oldId) + " --port " +
                                sim.info.at("ahrs").get<std::string>() + " --operator Bob",
                            &log);
    ASSERT_EQ(rc, 0) << log;
    EXPECT_NE(log.find("verified by read-back"), std::string::npos) << log;
  }
  // What the device holds after a restart is the stored calibration of the old record.
  e2e::Sim restarted({"--ahrs", "mahrs", "--reference", "none", "--flash", flash});
  ASSERT_TRUE(restarted.info.is_object());
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(restarted.info["active_calibration"]["hard_iron"][i].get<double>(),
                old["hard_iron"][i].get<double>(), 1e-4);

  const json after = history("list");
  ASSERT_EQ(after.size(), 3u);
  const json& rollback = after[2];
  EXPECT_EQ(rollback["kind"], "rollback");
  EXPECT_EQ(rollback["rollback_of"], oldId);
  EXPECT_EQ(rollback["write_back"], "verified");
  EXPECT_EQ(rollback["operator"], "Bob");
  EXPECT_EQ(rollback["hard_iron"], old["hard_iron"]);
  EXPECT_FALSE(rollback["device"]["serial"].get<std::string>().empty());
  const json shown = history("show " + std::to_string(rollback["id"].get<long>()));
  EXPECT_NE(shown["write_back_trace"].get<std::string>().find("commit"), std::string::npos)
      << shown["write_back_trace"];
}

TEST_P(CliHistoryTest, FailedRollbackIsRecordedWithTheFailingStep) {
  fitRecorded("a", 3, "SN-F");
  // The reference speaks Xsens: the mahrs write gets no answer.
  e2e::Sim sim({"--ahrs", "none", "--reference", "xsens"});
  ASSERT_TRUE(sim.info.is_object());
  std::string log;
  const int rc = e2e::run(e2e::bin("magcal") + " history --db " + db() +
                              " rollback 1 --timeout-ms 300 --port " +
                              sim.info.at("reference").get<std::string>(),
                          &log);
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("rollback failed"), std::string::npos) << log;
  const json all = history("list");
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1]["kind"], "rollback");
  EXPECT_EQ(all[1]["rollback_of"], 1);
  EXPECT_EQ(all[1]["write_back"].get<std::string>().rfind("failed: ", 0), 0u) << all[1];
}

TEST_P(CliHistoryTest, MissingRecordIsBadInput) {
  fitRecorded("a", 3, "SN-1");
  const auto r = runMagcal("history --db " + db() + " show 999");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("no record 999"), std::string::npos) << r.err;
  const auto d = runMagcal("history --db " + db() + " diff 1 x");
  EXPECT_EQ(d.status, 64) << d.err;
}

INSTANTIATE_TEST_SUITE_P(Backends, CliHistoryTest, ::testing::Values("sqlite", "postgres"),
                         [](const auto& info) { return info.param; });

TEST(CliHistoryErrors, BrokenDatabasesGiveAClearMessageAndExitStatus) {
  const auto dir = magcal::test::freshDir("cli_history_errors");
  std::ofstream(dir / "corrupt.db") << std::string(2048, 'z');
  auto r = runMagcal("history --db " + q(dir / "corrupt.db") + " list");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find((dir / "corrupt.db").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a SQLite database"), std::string::npos) << r.err;

  r = runMagcal("history --db " + q(dir / "missing.db") + " list");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "missing.db"));

  r = runMagcal("history --db 'host=/nonexistent-magcal-dir dbname=magcal' list");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("cannot connect"), std::string::npos) << r.err;

  // An unusable history stops the fit before it writes anything.
  ASSERT_EQ(runMagcal("simulate --scenario tumble --samples 300 -o " + q(dir / "d.csv") +
                      " --truth " + q(dir / "t.json"))
                .status,
            0);
  r = runMagcal("fit " + q(dir / "d.csv") + " -o " + q(dir / "cal.json") + " --history " +
                q(dir / "no-folder" / "h.db"));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("cannot open"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "cal.json"));
  std::filesystem::remove_all(dir);
}

}  // namespace
