// Calibration write-back into the in-process simulator over an in-memory link: mahrs stage /
// read back / commit with a generation bump, MotionCal packet with echo confirmation, refusal of
// unvalidated calibrations, and a power loss in the middle of a commit keeping the old one.
#include <gtest/gtest.h>
#include <unistd.h>

#include "device/codecs/mahrs.h"
#include "device/codecs/motioncal.h"
#include "device/simulator/simulator.h"
#include "device/transport/tcp_transport.h"
#include "device/writeback/calibration_writer.h"

using namespace magcal;
using namespace magcal::device;

namespace {

std::string tempFlash() {
  char path[] = "/tmp/magcal-flash-XXXXXX";
  int fd = ::mkstemp(path);
  ::close(fd);
  ::unlink(path);  // the simulator creates it on the first write
  return path;
}

struct Rig {
  std::unique_ptr<sim::Simulator> simulator;
  std::unique_ptr<StreamReader> stream;
  Rig(const std::string& protocol, const std::string& flash, bool powerLoss = false) {
    auto config = sim::defaultRig(protocol, false, sim::Scenario::LimitedTilt, 100.0, 3);
    config.link = sim::Link::Memory;
    config.ahrs->flashPath = flash;
    config.faults.powerLossAtCommit = powerLoss;
    simulator = std::make_unique<sim::Simulator>(config);
    stream =
        std::make_unique<StreamReader>(simulator->takeAhrsHostEnd(), codec::makeDecoder(protocol));
    stream->start();
    simulator->start();
  }
  ~Rig() {
    stream->stop();
    simulator->stop();
  }
};

Calibration sampleCalibration(double k) {
  Calibration c;
  c.hardIron = Eigen::Vector3d(12.5, -3.25, 40.0) * k;
  c.softIron << 1.02, 0.01, -0.02, 0.01, 0.98, 0.03, -0.02, 0.03, 1.005;
  c.fieldStrength = 48.5;
  return c;
}

WriteOptions validated() {
  WriteOptions o;
  o.validationPassed = true;
  return o;
}

}  // namespace

TEST(DeviceWriteback, MahrsWriteReadsBackAndBumpsGeneration) {
  std::string flash = tempFlash();
  {
    Rig rig("mahrs", flash);
    auto image = toMahrsImage(sampleCalibration(1.0));
    image.neuralModel = std::vector<std::uint8_t>(700, 0x5A);  // more than one chunk
    WriteResult r = writeMahrs(*rig.stream, image, validated());
    ASSERT_TRUE(r.ok()) << r.reason;
    EXPECT_EQ(r.generation, 1u);
    std::string why;
    std::uint32_t generation = 0;
    auto active = readActiveMahrs(*rig.stream, 1000, why, &generation);
    ASSERT_TRUE(active) << why;
    EXPECT_TRUE(*active == image);
    EXPECT_EQ(generation, 1u);
    WriteResult second = writeMahrs(*rig.stream, toMahrsImage(sampleCalibration(2.0)), validated());
    ASSERT_TRUE(second.ok()) << second.reason;
    EXPECT_EQ(second.generation, 2u);
  }
  // A restarted device boots with what was committed last.
  sim::FlashStore reloaded(flash);
  EXPECT_EQ(reloaded.state().active.generation, 2u);
  auto image = codec::mahrs::decodeImage(reloaded.state().active.image.data(),
                                         reloaded.state().active.image.size());
  EXPECT_NEAR(image.hardIron.z(), 80.0, 1e-12);
  ::unlink(flash.c_str());
}

TEST(DeviceWriteback, UnvalidatedCalibrationIsNeverSent) {
  std::string flash = tempFlash();
  Rig rig("mahrs", flash);
  WriteOptions notValidated;
  WriteResult r = writeMahrs(*rig.stream, toMahrsImage(sampleCalibration(1.0)), notValidated);
  EXPECT_EQ(r.failure, WriteFailure::NotValidated);
  EXPECT_NE(r.reason.find("not passed validation"), std::string::npos);
  EXPECT_EQ(rig.simulator->ahrsDevice()->flash().state().active.generation, 0u);
  WriteResult m = writeMotionCal(*rig.stream, toMotionCal(sampleCalibration(1.0)), notValidated);
  EXPECT_EQ(m.failure, WriteFailure::NotValidated);
}

TEST(DeviceWriteback, PowerLossMidCommitKeepsTheOldCalibration) {
  std::string flash = tempFlash();
  codec::mahrs::CalibrationImage old = toMahrsImage(sampleCalibration(1.0));
  {
    Rig rig("mahrs", flash);
    ASSERT_TRUE(writeMahrs(*rig.stream, old, validated()).ok());
  }
  {
    Rig rig("mahrs", flash, /*powerLoss=*/true);
    WriteResult r = writeMahrs(*rig.stream, toMahrsImage(sampleCalibration(3.0)), validated());
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(r.failure == WriteFailure::DeviceVanished || r.failure == WriteFailure::NoAnswer)
        << failureName(r.failure) << ": " << r.reason;
    EXPECT_NE(r.reason.find("commit"), std::string::npos) << r.reason;
  }
  sim::FlashStore reloaded(flash);
  EXPECT_EQ(reloaded.state().active.generation, 1u);
  auto active = codec::mahrs::decodeImage(reloaded.state().active.image.data(),
                                          reloaded.state().active.image.size());
  EXPECT_TRUE(active == old);
  {
    Rig rig("mahrs", flash);  // and the rebooted device serves it
    std::string why;
    auto served = readActiveMahrs(*rig.stream, 1000, why);
    ASSERT_TRUE(served) << why;
    EXPECT_TRUE(*served == old);
  }
  ::unlink(flash.c_str());
  ::unlink((flash + ".tmp").c_str());
}

TEST(DeviceWriteback, MotionCalPacketIsConfirmedByTheEcho) {
  std::string flash = tempFlash();
  auto cal = toMotionCal(sampleCalibration(1.0));
  {
    Rig rig("motioncal", flash);
    WriteResult r = writeMotionCal(*rig.stream, cal, validated());
    ASSERT_TRUE(r.ok()) << r.reason;
  }
  sim::FlashStore reloaded(flash);
  const auto& packet = reloaded.state().motionCalPacket;
  ASSERT_EQ(packet.size(), 68u);
  auto expected = codec::motioncal::encodeCalPacket(cal);
  EXPECT_TRUE(std::equal(packet.begin(), packet.end(), expected.begin()));
  ::unlink(flash.c_str());
}

TEST(DeviceWriteback, SilentDeviceGivesNoAnswerNamingTheStep) {
  auto pipe = makeMemoryPipe("mute");  // nobody answers on the device end
  StreamReader stream(std::move(pipe.host), codec::makeDecoder("mahrs"));
  stream.start();
  WriteOptions o = validated();
  o.answerTimeoutMs = 200;
  WriteResult r = writeMahrs(stream, toMahrsImage(sampleCalibration(1.0)), o);
  EXPECT_EQ(r.failure, WriteFailure::NoAnswer);
  EXPECT_NE(r.reason.find("device info"), std::string::npos) << r.reason;
  stream.stop();
}
