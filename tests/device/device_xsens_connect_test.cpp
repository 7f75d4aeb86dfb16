// The simulated MTi-G-700 answers every request an Xsens host sends while connecting: each request
// goes in as hand-built bytes (checksums from protocols.md 1.2, several cross-checked against
// frames quoted in public hosts), and each reply is checked byte by byte: framing, checksum, MID,
// payload. Then the project's own set-up against a device that refuses optional requests.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "core/common/input_error.h"
#include "device/codecs/decoder.h"
#include "device/codecs/xsens.h"
#include "device/simulator/faults.h"
#include "device/simulator/simulated_xsens.h"
#include "device/simulator/simulator.h"
#include "device/stream/stream_reader.h"
#include "device/stream/xsens_setup.h"

using namespace magcal;
using Bytes = std::vector<std::uint8_t>;

namespace {

struct Reply {
  std::uint8_t mid = 0;
  Bytes payload;
};

/// One whole frame from the device: preamble, BID 0xFF, short length, checksum summing to 0.
Reply parseOne(const Bytes& b) {
  Reply r;
  EXPECT_GE(b.size(), 5u);
  if (b.size() < 5) return r;
  EXPECT_EQ(b[0], 0xFA);
  EXPECT_EQ(b[1], 0xFF);
  EXPECT_EQ(b.size(), b[3] + 5u) << "one frame, short length form";
  std::uint8_t sum = 0;
  for (std::size_t i = 1; i < b.size(); ++i) sum = static_cast<std::uint8_t>(sum + b[i]);
  EXPECT_EQ(sum, 0) << "checksum";
  r.mid = b[2];
  r.payload.assign(b.begin() + 4, b.end() - 1);
  return r;
}

class SimulatedMti : public ::testing::Test {
 protected:
  Reply ask(const Bytes& request) {
    t_ += 0.001;
    return parseOne(device_.receive(request.data(), request.size(), t_));
  }
  sim::SimulatedXsens device_{sim::XsensConfig{}};
  double t_ = 0;
};

// Hand-built requests (FA FF MID LEN [data] CS).
const Bytes kGoToConfig = {0xFA, 0xFF, 0x30, 0x00, 0xD1};
const Bytes kGoToMeasurement = {0xFA, 0xFF, 0x10, 0x00, 0xF1};
const Bytes kReqDID = {0xFA, 0xFF, 0x00, 0x00, 0x01};
const Bytes kReqProductCode = {0xFA, 0xFF, 0x1C, 0x00, 0xE5};  // as in Xsens' own example host
const Bytes kReqFWRev = {0xFA, 0xFF, 0x12, 0x00, 0xEF};        // as in Xsens' own example host
const Bytes kReqHardwareVersion = {0xFA, 0xFF, 0x1E, 0x00, 0xE3};
const Bytes kReqBaudrate = {0xFA, 0xFF, 0x18, 0x00, 0xE9};
const Bytes kReqOutputConfiguration = {0xFA, 0xFF, 0xC0, 0x00, 0x41};  // protocols.md 1.2
const Bytes kReqErrorMode = {0xFA, 0xFF, 0xDA, 0x00, 0x27};
const Bytes kReqOptionFlags = {0xFA, 0xFF, 0x48, 0x00, 0xB9};
const Bytes kReqLocationID = {0xFA, 0xFF, 0x84, 0x00, 0x7D};
const Bytes kReqSyncSettings = {0xFA, 0xFF, 0x2C, 0x00, 0xD5};
const Bytes kReqConfiguration = {0xFA, 0xFF, 0x0C, 0x00, 0xF5};
const Bytes kReqStringOutputType = {0xFA, 0xFF, 0x8E, 0x00, 0x73};
const Bytes kReqLatLonAlt = {0xFA, 0xFF, 0x6E, 0x00, 0x93};
const Bytes kReqAlignmentRotationSensor = {0xFA, 0xFF, 0xEC, 0x01, 0x00, 0x14};
const Bytes kSetLocationId0x0042 = {0xFA, 0xFF, 0x84, 0x02, 0x00, 0x42, 0x39};
const Bytes kRunSelfTest = {0xFA, 0xFF, 0x24, 0x00, 0xDD};
const Bytes kError4 = {0x04};

}  // namespace

TEST_F(SimulatedMti, AnswersEveryConnectTimeRequestInConfigState) {
  Reply r = ask(kGoToConfig);
  EXPECT_EQ(r.mid, 0x31);
  EXPECT_TRUE(r.payload.empty());

  r = ask(kReqDID);
  EXPECT_EQ(r.mid, 0x01);
  EXPECT_EQ(r.payload, (Bytes{0x03, 0x70, 0x01, 0x23}));

  r = ask(kReqProductCode);
  EXPECT_EQ(r.mid, 0x1D);
  EXPECT_EQ(std::string(r.payload.begin(), r.payload.end()), "MTi-G-700-2A8G4");

  r = ask(kReqFWRev);  // 11-byte form: major, minor, revision, build u32, svn u32 (ethz)
  EXPECT_EQ(r.mid, 0x13);
  ASSERT_EQ(r.payload.size(), 11u);
  EXPECT_EQ((Bytes{r.payload[0], r.payload[1], r.payload[2]}), (Bytes{1, 8, 2}));

  r = ask(kReqHardwareVersion);
  EXPECT_EQ(r.mid, 0x1F);
  EXPECT_EQ(r.payload, (Bytes{0x02, 0x00}));

  r = ask(kReqBaudrate);  // code 0x02 = 115200
  EXPECT_EQ(r.mid, 0x19);
  EXPECT_EQ(r.payload, (Bytes{0x02}));

  r = ask(kReqOutputConfiguration);  // the factory output list, 4 bytes an item
  EXPECT_EQ(r.mid, 0xC1);
  ASSERT_EQ(r.payload.size(), 7u * 4u);
  EXPECT_EQ((Bytes(r.payload.begin(), r.payload.begin() + 4)), (Bytes{0x10, 0x20, 0xFF, 0xFF}));

  r = ask(kReqErrorMode);
  EXPECT_EQ(r.mid, 0xDB);
  EXPECT_EQ(r.payload, (Bytes{0x00, 0x01}));

  r = ask(kReqOptionFlags);
  EXPECT_EQ(r.mid, 0x49);
  EXPECT_EQ(r.payload, (Bytes{0, 0, 0, 0}));

  r = ask(kReqLocationID);
  EXPECT_EQ(r.mid, 0x85);
  EXPECT_EQ(r.payload, (Bytes{0x00, 0x00}));

  r = ask(kReqSyncSettings);  // none configured
  EXPECT_EQ(r.mid, 0x2D);
  EXPECT_TRUE(r.payload.empty());

  r = ask(kReqConfiguration);  // 118 bytes, mtdevice.py GetConfiguration layout
  EXPECT_EQ(r.mid, 0x0D);
  ASSERT_EQ(r.payload.size(), 118u);
  EXPECT_EQ((Bytes(r.payload.begin(), r.payload.begin() + 4)), (Bytes{0x03, 0x70, 0x01, 0x23}));
  EXPECT_EQ(r.payload[4] << 8 | r.payload[5], 1152);  // period: 115200 / 100 Hz
  EXPECT_EQ(r.payload[96] << 8 | r.payload[97], 1);   // number of devices
  EXPECT_EQ((Bytes(r.payload.begin() + 98, r.payload.begin() + 102)),
            (Bytes{0x03, 0x70, 0x01, 0x23}));
  // Data length: counter 3+2, time 3+4, quaternion 3+16, acc/gyr/mag 3 x (3+12), status 3+4.
  EXPECT_EQ(r.payload[102] << 8 | r.payload[103], 5 + 7 + 19 + 45 + 7);

  r = ask(kReqStringOutputType);
  EXPECT_EQ(r.mid, 0x8F);
  EXPECT_EQ(r.payload, (Bytes{0x00, 0x00}));

  r = ask(kReqLatLonAlt);
  EXPECT_EQ(r.mid, 0x6F);
  EXPECT_EQ(r.payload, Bytes(24, 0));

  r = ask(kReqAlignmentRotationSensor);  // parameter, then the identity quaternion in float32
  EXPECT_EQ(r.mid, 0xED);
  EXPECT_EQ(r.payload, (Bytes{0x00, 0x3F, 0x80, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}));

  r = ask(kRunSelfTest);  // not simulated: refused the way a real unit refuses what it lacks
  EXPECT_EQ(r.mid, 0x42);
  EXPECT_EQ(r.payload, kError4);
}

TEST_F(SimulatedMti, SettingsAreKeptAndOnlyChangedInConfigState) {
  ASSERT_EQ(ask(kGoToConfig).mid, 0x31);
  Reply r = ask(kSetLocationId0x0042);
  EXPECT_EQ(r.mid, 0x85);
  EXPECT_TRUE(r.payload.empty());  // a set is acknowledged without data
  EXPECT_EQ(ask(kReqLocationID).payload, (Bytes{0x00, 0x42}));

  ASSERT_EQ(ask(kGoToMeasurement).mid, 0x11);
  EXPECT_FALSE(device_.tick(1.0).empty());  // streaming again
  // Identity is answered in measurement state too; settings are not (Error 4).
  EXPECT_EQ(ask(kReqDID).mid, 0x01);
  EXPECT_EQ(ask(kReqFWRev).mid, 0x13);
  r = ask(kReqErrorMode);
  EXPECT_EQ(r.mid, 0x42);
  EXPECT_EQ(r.payload, kError4);
  r = ask(kSetLocationId0x0042);
  EXPECT_EQ(r.mid, 0x42);
}

/// The orientation items of one MTData2 frame from the device.
codec::xsens::DataPacket packetOf(const Bytes& frame) {
  const std::size_t header = codec::xsens::frameHeaderSize(frame);
  return codec::xsens::parseMtData2(frame.data() + header, frame.size() - header - 1);
}

// A host that asks for NED orientation gets NED numbers, so that its decoder turns them back into
// the same ENU orientation as a host that asked for ENU (the decoder takes the frame bits at
// their word). The simulator used to label ENU numbers NED.
TEST_F(SimulatedMti, OrientationIsSentInTheFrameTheHostAskedFor) {
  using namespace codec::xsens;
  constexpr auto kNed = static_cast<std::uint16_t>(CoordSystem::NED);
  ASSERT_EQ(ask(kGoToConfig).mid, 0x31);
  const Bytes set =
      encodeSetOutputConfiguration({{std::uint16_t(xdi::Quaternion | kNed), 100},
                                    {std::uint16_t(xdi::EulerAngles | kNed), 100},
                                    {std::uint16_t(xdi::RotationMatrix | kNed), 100}});
  ASSERT_EQ(ask(set).mid, 0xC1);
  ASSERT_EQ(ask(kGoToMeasurement).mid, 0x11);
  sim::SimulatedXsens enuDevice{sim::XsensConfig{}};  // its default output is ENU
  for (double t : {1.0, 2.5, 4.0}) {
    const DataPacket ned = packetOf(device_.tick(t));
    const DataPacket enu = packetOf(enuDevice.tick(t));
    ASSERT_EQ(ned.orientationFrame, CoordSystem::NED);
    ASSERT_TRUE(ned.quaternion && ned.rotationMatrix && ned.eulerDeg && enu.quaternion);
    const Eigen::Quaterniond back = frameToEnu(CoordSystem::NED) * *ned.quaternion;
    EXPECT_LT(back.angularDistance(*enu.quaternion), 1e-5) << t;  // float32 on the wire
    EXPECT_LT((*ned.rotationMatrix - ned.quaternion->toRotationMatrix()).norm(), 1e-5) << t;
    // Euler angles (roll, pitch, yaw, deg) of the NED rotation: yaw is clockwise from north.
    const Eigen::Matrix3d m = ned.quaternion->toRotationMatrix();
    EXPECT_NEAR(ned.eulerDeg->z(), std::atan2(m(1, 0), m(0, 0)) * 180.0 / M_PI, 1e-3) << t;
    EXPECT_NEAR(ned.eulerDeg->x(), std::atan2(m(2, 1), m(2, 2)) * 180.0 / M_PI, 1e-3) << t;
  }
}

TEST(SimulatedMtiFaults, RefusedRequestsAreParsedAndAnsweredWithError4) {
  auto faults = sim::parseFaults("refuse=0x12+30");
  EXPECT_EQ(faults.refusedXsensMids, (Bytes{0x12, 30}));
  EXPECT_FALSE(faults.any());  // refusing is behaviour, not damage to the bytes
  EXPECT_THROW((void)sim::parseFaults("refuse=0x100"), InputError);
  EXPECT_THROW((void)sim::parseFaults("refuse=fw"), InputError);

  sim::XsensConfig config;
  config.refusedMids = faults.refusedXsensMids;
  sim::SimulatedXsens device(config);
  const Bytes reply = device.receive(kReqFWRev.data(), kReqFWRev.size(), 0.0);
  EXPECT_EQ(reply, (Bytes{0xFA, 0xFF, 0x42, 0x01, 0x04, 0xBA}));  // protocols.md 1.2
}

namespace {

/// Runs the project's set-up against the simulated rig with `faults` on the reference.
device::XsensSetupResult setUpWith(const std::string& faults, std::size_t* samplesAfter) {
  auto config = sim::defaultRig("none", true, sim::Scenario::Tumble, 100.0, 3);
  config.link = sim::Link::Memory;
  config.faults = sim::parseFaults(faults);
  sim::Simulator simulator(config);
  device::StreamReader stream(simulator.takeReferenceHostEnd(), codec::makeDecoder("xsens"));
  stream.start();
  simulator.start();
  auto result = device::configureXsens(stream, device::referenceOutputs(100), 500);
  (void)stream.samples().takeAll();
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  *samplesAfter = stream.samples().takeAll().size();
  stream.stop();
  simulator.stop();
  return result;
}

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  for (const auto& l : lines)
    if (l.find(what) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(XsensSetup, ReadsTheIdentityAndCopesWithARefusedOptionalRequest) {
  std::size_t after = 0;
  auto full = setUpWith("", &after);
  ASSERT_TRUE(full.ok) << (full.problems.empty() ? "" : full.problems.front());
  EXPECT_EQ(full.productCode, "MTi-G-700-2A8G4");
  EXPECT_EQ(full.firmwareRevision.rfind("1.8.2", 0), 0u) << full.firmwareRevision;
  EXPECT_EQ(full.hardwareVersion, "2.0");
  EXPECT_TRUE(full.notes.empty());

  auto refused = setUpWith("refuse=0x12+0x1E", &after);  // ReqFWRev, ReqHardwareVersion
  ASSERT_TRUE(refused.ok) << (refused.problems.empty() ? "" : refused.problems.front());
  EXPECT_TRUE(refused.firmwareRevision.empty());
  EXPECT_TRUE(refused.hardwareVersion.empty());
  EXPECT_EQ(refused.productCode, "MTi-G-700-2A8G4");
  EXPECT_TRUE(mentions(refused.notes, "ReqFWRev: device Error 4")) << refused.notes.size();
  EXPECT_TRUE(mentions(refused.notes, "ReqHardwareVersion"));
  EXPECT_EQ(refused.applied.size(), device::referenceOutputs(100).size());
  EXPECT_GT(after, 10u);  // 100 Hz for 0.3 s
}

TEST(XsensSetup, ARefusedRequiredStepFailsButLeavesTheDeviceStreaming) {
  std::size_t after = 0;
  auto result = setUpWith("refuse=0xC0", &after);  // SetOutputConfiguration
  EXPECT_FALSE(result.ok);
  EXPECT_TRUE(mentions(result.problems, "SetOutputConfiguration: device Error 4"));
  EXPECT_GT(after, 10u) << "GoToMeasurement was sent after the failure";
}
