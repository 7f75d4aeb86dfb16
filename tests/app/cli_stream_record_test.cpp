// `magcal record` of two ports from magcal-sim, killed with SIGKILL mid-run, still leaves a file
// that `magcal replay` plays back through each port's codec with no gaps in the device counters.
#include <gtest/gtest.h>

#include "device_e2e_support.h"

TEST(CliStreamRecord, KilledRecorderLeavesAReplayableSession) {
  const std::string dir = e2e::tempDir(), session = dir + "/session.rec";
  e2e::Sim sim({"--ahrs", "mahrs", "--reference", "xsens", "--rate", "200"});
  ASSERT_TRUE(sim.info.is_object());
  pid_t recorder = ::fork();
  if (recorder == 0) {
    std::string program = e2e::bin("magcal");
    std::string a = sim.info["ahrs"].get<std::string>(),
                r = sim.info["reference"].get<std::string>();
    ::execl(program.c_str(), program.c_str(), "record", "--port", a.c_str(), "--protocol", "mahrs",
            "--port2", r.c_str(), "--protocol2", "xsens", "-o", session.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ::kill(recorder, SIGKILL);  // no destructor, no final sync
  int status = 0;
  ::waitpid(recorder, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  sim.stop();

  for (int port = 0; port < 2; ++port) {
    const std::string out = dir + "/replay" + std::to_string(port) + ".csv";
    std::string log;
    int rc = e2e::run(e2e::bin("magcal") + " replay " + session + " --fast --port-index " +
                          std::to_string(port) + " --output " + out,
                      &log);
    ASSERT_EQ(rc, 0) << log;
    EXPECT_NE(log.find("counter gaps 0"), std::string::npos) << log;
    EXPECT_NE(log.find("checksum errors 0"), std::string::npos) << log;
    auto csv = e2e::readCsv(out);
    ASSERT_GE(csv.rows.size(), 100u) << log;
    const int counter = csv.column("counter");
    ASSERT_GE(counter, 0);
    for (std::size_t i = 1; i < csv.rows.size(); ++i)
      ASSERT_EQ(csv.rows[i][counter], csv.rows[i - 1][counter] + 1) << "row " << i;
  }
  std::string log;
  EXPECT_EQ(e2e::run(e2e::bin("magcal") + " replay " + dir + "/missing.rec", &log), 2) << log;
  EXPECT_NE(log.find("missing.rec"), std::string::npos) << log;
}
