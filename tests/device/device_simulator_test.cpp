// The simulated devices on their own: Xsens configuration exchange (acks compared with what was
// asked, errors in the wrong state), AHRS physics against core's error model, clock offset and
// drift of the reference, motion scenarios, MotionCal board output format, fault parsing.
#include <gtest/gtest.h>

#include <cmath>

#include "core/common/input_error.h"
#include "device/codecs/xsens.h"
#include "device/simulator/faults.h"
#include "device/simulator/simulated_ahrs.h"
#include "device/simulator/simulated_xsens.h"
#include "device/simulator/simulator.h"
#include "device/stream/xsens_setup.h"

using namespace magcal;
namespace xsens = magcal::codec::xsens;

namespace {

/// Decodes what a simulated device answered.
std::vector<xsens::Message> answers(const std::vector<std::uint8_t>& bytes) {
  std::vector<xsens::Message> out;
  auto d = codec::makeDecoder("xsens");
  d->setMessageHandler([&](const codec::Message& m) {
    if (auto* x = std::get_if<xsens::Message>(&m)) out.push_back(*x);
  });
  d->feed(bytes, 0.0);
  return out;
}

std::vector<Sample> samplesOf(const std::vector<std::uint8_t>& bytes, const char* protocol) {
  auto d = codec::makeDecoder(protocol);
  d->feed(bytes, 0.0);
  d->finish();
  return d->takeSamples();
}

}  // namespace

TEST(DeviceSimulator, XsensConfigurationExchange) {
  sim::SimulatedXsens dev(sim::XsensConfig{});
  ASSERT_FALSE(dev.tick(0.0).empty());  // powers up measuring
  auto bytes = xsens::encodeGoToConfig();
  auto a = answers(dev.receive(bytes.data(), bytes.size(), 0.0));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].mid, xsens::mid::GoToConfigAck);
  EXPECT_TRUE(dev.tick(0.01).empty());  // no data in config state

  const std::vector<xsens::OutputConfig> asked = {{xsens::xdi::PacketCounter, 0xFFFF},
                                                  {xsens::xdi::EulerAngles, 100},
                                                  {xsens::xdi::MagneticField, 100}};
  bytes = xsens::encodeSetOutputConfiguration(asked);
  a = answers(dev.receive(bytes.data(), bytes.size(), 0.0));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].mid, xsens::mid::OutputConfiguration);
  EXPECT_TRUE(xsens::compareOutputConfiguration(asked, a[0].outputConfig).ok);

  bytes = xsens::encodeReqDID();
  a = answers(dev.receive(bytes.data(), bytes.size(), 0.0));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].deviceId.value_or(0), 0x03700123u);

  bytes = xsens::encodeGoToMeasurement();
  a = answers(dev.receive(bytes.data(), bytes.size(), 0.0));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].mid, xsens::mid::GoToMeasurementAck);
  auto s = samplesOf(dev.tick(0.02), "xsens");
  ASSERT_EQ(s.size(), 1u);
  EXPECT_TRUE(s[0].eulerDeg.has_value());
  EXPECT_TRUE(s[0].mag.has_value());
  EXPECT_FALSE(s[0].acc.has_value());  // not asked for any more

  // Configuration while measuring is an Error 4, surfaced with its meaning.
  bytes = xsens::encodeSetOutputConfiguration(asked);
  a = answers(dev.receive(bytes.data(), bytes.size(), 0.0));
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0].mid, xsens::mid::Error);
  EXPECT_EQ(a[0].errorCode.value_or(0), 4);
}

TEST(DeviceSimulator, AhrsReadingsFollowCoresErrorModel) {
  sim::AhrsConfig config;
  config.scenario = sim::Scenario::Tumble;
  sim::SimulatedAhrs dev(config);
  const ErrorModel& model = dev.physics().ahrsErrors();
  double worst = 0, rawSpread = 0;
  for (int k = 0; k < 500; ++k) {
    auto s = samplesOf(dev.tick(k * 0.05), "mahrs");
    ASSERT_EQ(s.size(), 1u);
    // Undoing the error model gives back the Earth field's magnitude (up to noise).
    worst = std::max(worst, std::abs(model.inverse(*s[0].mag).norm() - 50.0));
    rawSpread = std::max(rawSpread, std::abs(s[0].mag->norm() - 50.0));
    EXPECT_NEAR(s[0].acc->norm(), 9.80665, 0.2);
    EXPECT_EQ(*s[0].counter, static_cast<std::uint32_t>(k));
  }
  EXPECT_LT(worst, 2.0);
  EXPECT_GT(rawSpread, 5.0);  // and the raw readings really are distorted
}

TEST(DeviceSimulator, ReferenceClockHasOffsetAndDrift) {
  sim::XsensConfig config;
  config.clock = sim::ClockModel{12.5, 40.0};
  sim::SimulatedXsens dev(config);
  auto s0 = samplesOf(dev.tick(0.0), "xsens");
  auto s1 = samplesOf(dev.tick(100.0), "xsens");
  ASSERT_EQ(s0.size(), 1u);
  ASSERT_EQ(s1.size(), 1u);
  EXPECT_NEAR(s0[0].deviceTime, 12.5, 1e-4);
  EXPECT_NEAR(s1[0].deviceTime - s0[0].deviceTime, 100.0 * (1 + 40e-6), 2e-4);
}

TEST(DeviceSimulator, ScenariosMoveAsNamed) {
  for (const auto& name : sim::scenarioNames()) EXPECT_NO_THROW((void)sim::parseScenario(name));
  try {
    (void)sim::parseScenario("spin");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("turntable"), std::string::npos);
  }
  auto yawDeg = [](const Eigen::Quaterniond& q) {
    Eigen::Vector3d x = q * Eigen::Vector3d::UnitX();
    return std::atan2(x.y(), x.x()) * 180 / M_PI;
  };
  sim::Motion walk(sim::Scenario::Walk, 1);
  double turn = yawDeg(walk.at(12.0).frdToNed) - yawDeg(walk.at(0.0).frdToNed);
  EXPECT_NEAR(std::remainder(turn, 360.0), 90.0, 8.0);  // sway adds a few degrees
  sim::Motion table(sim::Scenario::Turntable, 1);
  EXPECT_LT(table.at(3.0).gyr.norm(), 1e-6);  // holding between steps
  EXPECT_GT(table.at(5.5).gyr.norm(), 0.1);   // moving to the next step
  sim::Motion still(sim::Scenario::StaticSoftIron, 1);
  EXPECT_LT(still.at(7.0).gyr.norm(), 1e-9);
}

TEST(DeviceSimulator, MotionCalBoardPrintsRawLinesAndEchoes) {
  sim::AhrsConfig config;
  config.protocol = sim::AhrsProtocol::MotionCal;
  sim::SimulatedAhrs dev(config);
  std::string all;
  for (int k = 0; k < 100; ++k) {
    auto b = dev.tick(k * 0.01);
    std::string line(b.begin(), b.end());
    if (k == 0) {
      EXPECT_EQ(line.rfind("Raw:", 0), 0u);
      EXPECT_EQ(line.substr(line.size() - 2), "\r\n");
    }
    all += line;
  }
  EXPECT_NE(all.find("Cal1:"), std::string::npos);  // echoed once per 100 lines
  EXPECT_NE(all.find("Cal2:"), std::string::npos);
}

TEST(DeviceSimulator, FaultListParsesAndRejectsWithNames) {
  auto f = sim::parseFaults("flip=1e-3,drop=2e-4,garbage=0.5,disconnect=30,powerloss-commit");
  EXPECT_DOUBLE_EQ(f.flipPerByte, 1e-3);
  EXPECT_DOUBLE_EQ(f.dropPerByte, 2e-4);
  EXPECT_DOUBLE_EQ(f.garbagePerSecond, 0.5);
  EXPECT_DOUBLE_EQ(f.disconnectAfter, 30);
  EXPECT_TRUE(f.powerLossAtCommit);
  EXPECT_THROW((void)sim::parseFaults("flip"), InputError);
  EXPECT_THROW((void)sim::parseFaults("flip=2"), InputError);
  try {
    (void)sim::parseFaults("melt=1");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("melt"), std::string::npos);
  }
  sim::FaultInjector none(sim::FaultConfig{}, 1);
  std::vector<std::uint8_t> bytes = {1, 2, 3};
  none.apply(bytes, 0.01);
  EXPECT_EQ(bytes, (std::vector<std::uint8_t>{1, 2, 3}));
}

TEST(DeviceSimulator, HostConfiguresTheSimulatedXsensOverALink) {
  auto config = sim::defaultRig("none", true, sim::Scenario::Tumble, 100.0, 2);
  config.link = sim::Link::Memory;
  sim::Simulator simulator(config);
  device::StreamReader stream(simulator.takeReferenceHostEnd(), codec::makeDecoder("xsens"));
  stream.start();
  simulator.start();
  std::vector<xsens::OutputConfig> outputs = {{xsens::xdi::PacketCounter, 0xFFFF},
                                              {xsens::xdi::EulerAngles | 0x0004, 100},  // NED
                                              {xsens::xdi::MagneticField, 100}};
  auto result = device::configureXsens(stream, outputs);
  ASSERT_TRUE(result.ok) << (result.problems.empty() ? "" : result.problems.front());
  EXPECT_EQ(result.deviceId, 0x03700123u);
  EXPECT_EQ(result.applied.size(), 3u);
  (void)stream.samples().waitAndTake(500);
  auto after = stream.samples().waitAndTake(500);
  ASSERT_FALSE(after.empty());
  ASSERT_TRUE(after.back().eulerDeg.has_value());
  EXPECT_FALSE(after.back().acc.has_value());
  // NED Euler: the yaw is the heading (clockwise from north), unlike ENU's counter-clockwise yaw.
  std::vector<xsens::OutputConfig> both = {{xsens::xdi::Quaternion, 100},
                                           {xsens::xdi::EulerAngles | 0x0004, 100}};
  ASSERT_TRUE(device::configureXsens(stream, both).ok);
  (void)stream.samples().waitAndTake(300);
  auto ned = stream.samples().waitAndTake(500);
  ASSERT_FALSE(ned.empty());
  ASSERT_TRUE(ned.back().headingDeg && ned.back().eulerDeg);
  EXPECT_NEAR(std::remainder((*ned.back().eulerDeg)[2] - *ned.back().headingDeg, 360.0), 0.0, 0.01);
  EXPECT_TRUE(device::configureXsens(stream, device::referenceOutputs(100)).ok);
  stream.stop();
  simulator.stop();
}
