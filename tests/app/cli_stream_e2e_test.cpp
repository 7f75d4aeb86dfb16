// End to end through pseudo-terminals: magcal-sim streams each protocol, `magcal stream` decodes it
// into CSV, and every decoded row equals what the simulator says it sent (its --truth files).
#include <gtest/gtest.h>

#include <pty.h>
#include <termios.h>

#include <cmath>

#include "device_e2e_support.h"

namespace {

/// Compares every decoded row with the truth row it came from (by counter, or by position after
/// the first match when the protocol has no counter). Host time `t` differs by design.
void expectRowsEqualTruth(const e2e::Csv& got, const e2e::Csv& truth, std::size_t minRows) {
  ASSERT_EQ(got.header, truth.header);
  ASSERT_GE(got.rows.size(), minRows);
  const int counter = got.column("counter");
  const int mag = got.column("mag_x");
  ASSERT_GE(mag, 0);
  auto sameValues = [&](const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 1; i < a.size(); ++i) {  // column 0 is t
      if (std::isnan(a[i]) != std::isnan(b[i])) return false;
      if (!std::isnan(a[i]) && std::abs(a[i] - b[i]) > 1e-9 * std::max(1.0, std::abs(b[i])))
        return false;
    }
    return true;
  };
  std::size_t start = truth.rows.size();
  for (std::size_t i = 0; i < truth.rows.size(); ++i) {
    bool match = counter >= 0 ? truth.rows[i][counter] == got.rows[0][counter]
                              : sameValues(truth.rows[i], got.rows[0]);
    if (match) {
      start = i;
      break;
    }
  }
  ASSERT_LT(start, truth.rows.size()) << "first decoded row is not among the rows sent";
  std::size_t mismatches = 0;
  for (std::size_t k = 0; k < got.rows.size(); ++k) {
    ASSERT_LT(start + k, truth.rows.size());
    if (!sameValues(got.rows[k], truth.rows[start + k])) ++mismatches;
  }
  EXPECT_EQ(mismatches, 0u) << "of " << got.rows.size() << " rows";
}

void streamAndCompare(const std::string& ahrs, const std::string& port,
                      const std::string& protocol) {
  const std::string dir = e2e::tempDir();
  const std::string truthA = dir + "/truth-ahrs.csv", truthR = dir + "/truth-ref.csv";
  const std::string out = dir + "/stream.csv";
  e2e::Sim sim({"--ahrs", ahrs, "--reference", "xsens", "--scenario", "tumble", "--rate", "200",
                "--seed", "5", "--truth-ahrs", truthA, "--truth-reference", truthR});
  ASSERT_TRUE(sim.info.is_object()) << "magcal-sim printed no JSON address line";
  const std::string path = sim.info.at(port).get<std::string>();
  EXPECT_EQ(path.rfind("/dev/pts/", 0), 0u) << path;
  std::string log;
  int rc = e2e::run(e2e::bin("magcal") + " stream --protocol " + protocol + " --port " + path +
                        " --duration 1.5 --output " + out,
                    &log);
  EXPECT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("checksum errors 0"), std::string::npos) << log;
  EXPECT_NE(log.find("counter gaps 0"), std::string::npos) << log;
  EXPECT_EQ(sim.stop(), 0);
  expectRowsEqualTruth(e2e::readCsv(out), e2e::readCsv(port == "ahrs" ? truthA : truthR), 200);
}

}  // namespace

TEST(CliStreamE2e, MahrsDecodedValuesEqualWhatTheSimulatorSent) {
  streamAndCompare("mahrs", "ahrs", "mahrs");
}

TEST(CliStreamE2e, MotionCalRawLinesEqualWhatTheSimulatorSent) {
  streamAndCompare("motioncal", "ahrs", "motioncal");
}

TEST(CliStreamE2e, XsensMtData2EqualsWhatTheSimulatorSent) {
  streamAndCompare("mahrs", "reference", "xsens");
}

TEST(CliStreamE2e, VanishedDeviceIsReportedAndDataKept) {
  const std::string dir = e2e::tempDir();
  e2e::Sim sim(
      {"--ahrs", "mahrs", "--reference", "none", "--rate", "100", "--faults", "disconnect=1.0"});
  ASSERT_TRUE(sim.info.is_object());
  std::string log;
  auto t0 = std::chrono::steady_clock::now();
  int rc = e2e::run(e2e::bin("magcal") + " stream --protocol mahrs --port " +
                        sim.info["ahrs"].get<std::string>() + " --duration 20 --output " + dir +
                        "/kept.csv",
                    &log);
  double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(rc, 1) << log;
  EXPECT_NE(log.find("device vanished"), std::string::npos) << log;
  EXPECT_LT(took, 3.0) << "the disconnect at 1 s took until " << took << " s to be noticed";
  auto kept = e2e::readCsv(dir + "/kept.csv");
  EXPECT_GE(kept.rows.size(), 30u) << log;  // what arrived before the unplug is in the file
}

TEST(CliStreamE2e, TcpLinkCarriesTheSameStream) {
  const std::string dir = e2e::tempDir();
  e2e::Sim sim({"--ahrs", "mahrs", "--reference", "xsens", "--rate", "100", "--tcp", "0",
                "--truth-ahrs", dir + "/truth.csv"});
  ASSERT_TRUE(sim.info.is_object());
  const std::string url = sim.info["ahrs"].get<std::string>();
  EXPECT_EQ(url.rfind("tcp://127.0.0.1:", 0), 0u) << url;
  std::string log;
  EXPECT_EQ(e2e::run(e2e::bin("magcal") + " stream --protocol mahrs --port " + url +
                         " --duration 1.2 --output " + dir + "/tcp.csv",
                     &log),
            0)
      << log;
  sim.stop();
  expectRowsEqualTruth(e2e::readCsv(dir + "/tcp.csv"), e2e::readCsv(dir + "/truth.csv"), 80);
}

TEST(CliStreamE2e, BadProtocolAndMissingPortAreReported) {
  std::string log;
  EXPECT_EQ(e2e::run(e2e::bin("magcal") + " stream --protocol bogus --port /dev/null", &log), 2)
      << log;
  EXPECT_NE(log.find("bogus"), std::string::npos) << log;
  EXPECT_EQ(e2e::run(e2e::bin("magcal") + " stream --protocol mahrs --port /dev/pts/99999", &log),
            1)
      << log;
  EXPECT_NE(log.find("/dev/pts/99999"), std::string::npos) << log;
}

TEST(CliStreamE2e, NmeaHeadingSentencesFromAPty) {
  // No simulated device speaks NMEA: write gpsd's example sentences into a raw pty ourselves.
  int master = -1, slave = -1;
  char name[128];
  termios raw{};
  ::cfmakeraw(&raw);
  ASSERT_EQ(::openpty(&master, &slave, name, &raw, nullptr), 0);
  const std::string dir = e2e::tempDir(), out = dir + "/nmea.csv";
  std::thread writer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(700));  // after magcal opened the port
    const std::string text =
        "$HEHDT,341.8,T*21\r\n$APHDM,218.634,M*39\r\n$HEHDT,341.8,T*22\r\n"
        "garbage$HEHDT,123.4,T*2B\r\n";
    for (int i = 0; i < 3; ++i) {
      [[maybe_unused]] auto n = ::write(master, text.data(), text.size());
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  });
  std::string log;
  int rc = e2e::run(e2e::bin("magcal") + " stream --protocol nmea --port " + name +
                        " --duration 2 --output " + out,
                    &log);
  writer.join();
  ::close(master);
  ::close(slave);
  EXPECT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("checksum errors 3"), std::string::npos) << log;  // the *22 sentence, 3 times
  auto csv = e2e::readCsv(out);
  const int heading = csv.column("heading_deg");
  ASSERT_GE(heading, 0) << log;
  ASSERT_EQ(csv.rows.size(), 9u) << log;
  EXPECT_DOUBLE_EQ(csv.rows[0][heading], 341.8);
  EXPECT_DOUBLE_EQ(csv.rows[1][heading], 218.634);
  EXPECT_DOUBLE_EQ(csv.rows[2][heading], 123.4);
}

TEST(CliStreamE2e, ConfiguresTheXsensBeforeStreaming) {
  e2e::Sim sim({"--ahrs", "none", "--reference", "xsens", "--rate", "100"});
  ASSERT_TRUE(sim.info.is_object());
  std::string log;
  const std::string dir = e2e::tempDir();
  int rc = e2e::run(e2e::bin("magcal") + " stream --protocol xsens --configure --rate 100 --port " +
                        sim.info["reference"].get<std::string>() + " --duration 1 --output " + dir +
                        "/x.csv",
                    &log);
  EXPECT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("configured Xsens device 3700123"), std::string::npos) << log;
  EXPECT_GE(e2e::readCsv(dir + "/x.csv").rows.size(), 50u) << log;
}
