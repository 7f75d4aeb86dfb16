// `magcal record` of two ports from magcal-sim, killed with SIGKILL mid-run, still leaves a file
// that `magcal replay` plays back through each port's codec with no gaps in the device counters.
#include <gtest/gtest.h>
#include <sys/stat.h>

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
  // Kill once the file holds well over 100 records per port (both ports together write
  // tens of KB/s at 200 Hz), not after a fixed time: under a sanitizer or a loaded machine the
  // recorder can take seconds to connect, and a fixed 1.5 s left the file empty.
  constexpr off_t kEnoughBytes = 96 * 1024;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  struct stat st {};
  while (std::chrono::steady_clock::now() < deadline &&
         (::stat(session.c_str(), &st) != 0 || st.st_size < kEnoughBytes))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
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
