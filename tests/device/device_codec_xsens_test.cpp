// Xsens MT binary codec against the worked frames of protocols.md, plus encoder round trips.
#include <gtest/gtest.h>

#include <cmath>

#include "device/codecs/xsens.h"
#include "device/codecs/xsens_config.h"
#include "tests/device/codec_test_util.h"

namespace magcal::codec::xsens {
namespace {

using test::feedAll;
using test::hex;

const char* kWorked =
    "FA FF 36 23 10 20 02 12 34 20 30 0C 3F C0 00 00 C0 10 00 00 42 F6 00 00 C0 20 0C 3F 00 00 00 "
    "BE 80 00 00 3F 40 00 00 E5";
const char* kCapture =
    "FA FF 36 16 10 60 04 09 3A 7C B7 20 30 0C BF 49 1A 52 BE C3 6A 10 C3 2E E2 EF 3E";
const char* kSetOutput =
    "FA FF C0 14 10 20 FF FF 10 60 FF FF 20 30 00 64 C0 20 00 64 E0 20 FF FF 9B";

TEST(XsensCodec, WorkedMtData2FrameDecodes) {
  XsensDecoder d;
  d.setEmitDataMessages(true);
  feedAll(d, hex(kWorked), 12.5);
  const auto samples = d.takeSamples();
  ASSERT_EQ(samples.size(), 1u);
  const Sample& s = samples[0];
  EXPECT_EQ(s.hostTime, 12.5);
  EXPECT_EQ(s.counter.value(), 0x1234u);
  EXPECT_EQ(*s.eulerDeg, Eigen::Vector3d(1.5, -2.25, 123.0));
  EXPECT_EQ(*s.mag, Eigen::Vector3d(0.5, -0.25, 0.75));
  // ENU yaw 123 deg (counter-clockwise from east) is heading 90 - 123 = -33 = 327 deg.
  EXPECT_NEAR(*s.headingDeg, 327.0, 1e-9);
  const auto messages = d.takeMessages();
  ASSERT_EQ(messages.size(), 1u);
  const auto& m = std::get<Message>(messages[0]);
  EXPECT_EQ(m.mid, mid::MTData2);
  EXPECT_EQ(m.data->orientationFrame, CoordSystem::ENU);
  EXPECT_EQ(d.stats().frames, 1u);
  EXPECT_EQ(d.stats().checksumErrors, 0u);
}

TEST(XsensCodec, EncoderReproducesWorkedFrame) {
  DataPacket p;
  p.packetCounter = 0x1234;
  p.eulerDeg = Eigen::Vector3d(1.5, -2.25, 123.0);
  p.mag = Eigen::Vector3d(0.5, -0.25, 0.75);
  EXPECT_EQ(encodeMtData2(p), hex(kWorked));
}

TEST(XsensCodec, RealCaptureDecodes) {
  XsensDecoder d;
  feedAll(d, hex(kCapture));
  const auto samples = d.takeSamples();
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_NEAR(samples[0].deviceTime, 154827959 / 10000.0, 1e-9);
  EXPECT_NEAR(samples[0].eulerDeg->x(), -0.786, 5e-4);
  EXPECT_NEAR(samples[0].eulerDeg->y(), -0.382, 5e-4);
  EXPECT_NEAR(samples[0].eulerDeg->z(), -174.886, 5e-4);
}

TEST(XsensCodec, SetOutputConfigurationExample) {
  const std::vector<OutputConfig> entries{
      {0x1020, 0xFFFF}, {0x1060, 0xFFFF}, {0x2030, 100}, {0xC020, 100}, {0xE020, 0xFFFF}};
  EXPECT_EQ(encodeSetOutputConfiguration(entries), hex(kSetOutput));
  XsensDecoder d;
  feedAll(d, hex(kSetOutput));
  const auto messages = d.takeMessages();
  ASSERT_EQ(messages.size(), 1u);
  EXPECT_EQ(std::get<Message>(messages[0]).outputConfig, entries);
}

TEST(XsensCodec, ConfigurationFramesMatchManual) {
  EXPECT_EQ(encodeGoToConfig(), hex("FA FF 30 00 D1"));
  EXPECT_EQ(encodeGoToMeasurement(), hex("FA FF 10 00 F1"));
  EXPECT_EQ(encodeReqDID(), hex("FA FF 00 00 01"));
  EXPECT_EQ(encodeMessage(0xC0), hex("FA FF C0 00 41"));
  EXPECT_EQ(encodeError(0x04), hex("FA FF 42 01 04 BA"));
  EXPECT_EQ(encodeWakeUp(), hex("FA FF 3E 00 C3"));
}

TEST(XsensCodec, ErrorMessageSurfacesItsMeaning) {
  XsensDecoder d;
  feedAll(d, hex("FA FF 42 01 04 BA"));
  const auto messages = d.takeMessages();
  ASSERT_EQ(messages.size(), 1u);
  const auto& m = std::get<Message>(messages[0]);
  EXPECT_EQ(m.errorCode.value(), 4);
  EXPECT_EQ(m.errorText, "message sent is invalid or not implemented");
  EXPECT_EQ(errorMeaning(41), "output data exceeds the bus bandwidth (baud rate too low)");
}

TEST(XsensCodec, DeviceIdAndWakeUpRoundTrip) {
  XsensDecoder d;
  feedAll(d, encodeDeviceId(0x03880123));
  feedAll(d, encodeWakeUp());
  const auto messages = d.takeMessages();
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(std::get<Message>(messages[0]).deviceId.value(), 0x03880123u);
  EXPECT_EQ(std::get<Message>(messages[1]).mid, mid::WakeUp);
}

TEST(XsensCodec, ExtendedLengthFrame) {
  const std::vector<std::uint8_t> payload(300, 0);
  const auto frame = encodeMessage(mid::MTData2, payload);
  ASSERT_EQ(frame.size(), 307u);
  EXPECT_EQ(std::vector<std::uint8_t>(frame.begin(), frame.begin() + 6), hex("FA FF 36 FF 01 2C"));
  EXPECT_EQ(frame.back(), 0x9F);
  XsensDecoder d;
  d.setEmitDataMessages(true);
  feedAll(d, frame);
  const auto messages = d.takeMessages();
  ASSERT_EQ(messages.size(), 1u);
  // 300 zero bytes are 100 items with XDI 0 and size 0: skipped as unknown.
  EXPECT_EQ(std::get<Message>(messages[0]).data->unknownXdis.size(), 100u);
}

TEST(XsensCodec, FixedPointFormatsMatchVerifiedBytes) {
  DataPacket p;
  p.acc = Eigen::Vector3d(-1.25, 0, 0);
  auto frame = encodeMtData2(p, Precision::Fp1632);
  // XDI 0x4022, size 18, first element -1.25 = C0 00 00 00 FF FE.
  EXPECT_EQ(std::vector<std::uint8_t>(frame.begin() + 4, frame.begin() + 13),
            hex("40 22 12 C0 00 00 00 FF FE"));
  frame = encodeMtData2(p, Precision::Fp1220);
  EXPECT_EQ(std::vector<std::uint8_t>(frame.begin() + 4, frame.begin() + 11),
            hex("40 21 0C FF EC 00 00"));
}

class XsensRoundTrip : public ::testing::TestWithParam<std::tuple<Precision, CoordSystem>> {};

TEST_P(XsensRoundTrip, EveryItemSurvivesEncodeDecode) {
  const auto [precision, frame] = GetParam();
  DataPacket p;
  p.packetCounter = 65535;
  p.sampleTimeFine = 4000000000u;
  const Eigen::Quaterniond q =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()));
  p.quaternion = q;
  p.rotationMatrix = q.toRotationMatrix();
  p.eulerDeg = Eigen::Vector3d(10.25, -20.5, 170.125);
  p.acc = Eigen::Vector3d(0.125, -9.80665, 3.5);
  p.gyr = Eigen::Vector3d(-0.01, 0.02, 1.5);
  p.mag = Eigen::Vector3d(0.45, -0.12, 0.88);
  p.statusWord = 0x0001C003;
  p.orientationFrame = frame;
  XsensDecoder d;
  d.setEmitDataMessages(true);
  feedAll(d, encodeMtData2(p, precision));
  const auto messages = d.takeMessages();
  ASSERT_EQ(messages.size(), 1u);
  const DataPacket& got = *std::get<Message>(messages[0]).data;
  const double tol = precision == Precision::Float32  ? 2e-5
                     : precision == Precision::Fp1220 ? 2e-6
                                                      : 1e-9;
  EXPECT_EQ(*got.packetCounter, 65535);
  EXPECT_EQ(*got.sampleTimeFine, 4000000000u);
  EXPECT_EQ(*got.statusWord, 0x0001C003u);
  EXPECT_EQ(got.orientationFrame, frame);
  EXPECT_TRUE(got.quaternion->coeffs().isApprox(q.coeffs(), tol));
  EXPECT_TRUE(got.rotationMatrix->isApprox(q.toRotationMatrix(), tol));
  EXPECT_LT((*got.eulerDeg - *p.eulerDeg).cwiseAbs().maxCoeff(), 200 * tol);
  EXPECT_LT((*got.acc - *p.acc).cwiseAbs().maxCoeff(), 10 * tol);
  EXPECT_LT((*got.gyr - *p.gyr).cwiseAbs().maxCoeff(), tol);
  EXPECT_LT((*got.mag - *p.mag).cwiseAbs().maxCoeff(), tol);
  // The Sample's orientation is the same rotation expressed into ENU.
  const auto samples = d.takeSamples();
  ASSERT_EQ(samples.size(), 1u);
  const Eigen::Quaterniond enu = frameToEnu(frame) * q;
  EXPECT_NEAR(samples[0].orientation->angularDistance(enu), 0.0, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(
    AllFormats, XsensRoundTrip,
    ::testing::Combine(::testing::Values(Precision::Float32, Precision::Fp1220, Precision::Fp1632,
                                         Precision::Float64),
                       ::testing::Values(CoordSystem::ENU, CoordSystem::NED, CoordSystem::NWU)));

TEST(XsensCodec, HeadingFromEulerInEachFrame) {
  // Yaw 30 deg: NED yaw is heading; ENU yaw is counter-clockwise from east; NWU counter-clockwise
  // from north.
  const std::pair<CoordSystem, double> cases[] = {
      {CoordSystem::NED, 30.0}, {CoordSystem::ENU, 60.0}, {CoordSystem::NWU, 330.0}};
  for (const auto& [frame, heading] : cases) {
    DataPacket p;
    p.eulerDeg = Eigen::Vector3d(0, 0, 30);
    p.orientationFrame = frame;
    XsensDecoder d;
    feedAll(d, encodeMtData2(p));
    const auto s = d.takeSamples();
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(*s[0].headingDeg, heading, 1e-9) << static_cast<int>(frame);
  }
}

TEST(XsensCodec, BadChecksumIsCountedAndNextFrameFound) {
  auto bad = hex(kWorked);
  bad[10] ^= 0x01;
  XsensDecoder d;
  feedAll(d, bad);
  feedAll(d, hex(kWorked));
  EXPECT_EQ(d.takeSamples().size(), 1u);
  EXPECT_EQ(d.stats().checksumErrors, 1u);
  EXPECT_GE(d.stats().resyncs, 1u);
}

TEST(XsensCodec, MalformedItemIsRejectedWithItsIdentifier) {
  // Euler item claiming 13 bytes inside a 15-byte payload.
  try {
    const auto payload = hex("20 30 0D 3F C0 00 00 C0 10 00 00 42 F6 00");
    (void)parseMtData2(payload.data(), payload.size());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0x2030"), std::string::npos) << e.what();
  }
  XsensDecoder d;
  feedAll(d, encodeMessage(mid::MTData2, hex("20 30 0B 3F C0 00 00 C0 10 00 00 42 F6 00")));
  EXPECT_EQ(d.takeSamples().size(), 0u);
  EXPECT_EQ(d.stats().malformed, 1u);
}

TEST(XsensCodec, CounterGapsAreCounted) {
  XsensDecoder d;
  for (std::uint16_t c : {65534, 65535, 0, 1, 5, 6}) {
    DataPacket p;
    p.packetCounter = c;
    feedAll(d, encodeMtData2(p));
  }
  EXPECT_EQ(d.stats().counterGaps, 1u);
  EXPECT_EQ(d.stats().lostFrames, 3u);
}

TEST(XsensCodec, OutputConfigurationAckComparison) {
  const std::vector<OutputConfig> asked{{0x1020, 100}, {0x2030, 100}, {0xC020, 0xFFFF}};
  EXPECT_TRUE(
      compareOutputConfiguration(asked, {{0x1020, 0xFFFF}, {0x2030, 100}, {0xC020, 400}}).ok);
  const auto check = compareOutputConfiguration(asked, {{0x1020, 100}, {0x2030, 50}});
  EXPECT_FALSE(check.ok);
  ASSERT_EQ(check.problems.size(), 2u);
  EXPECT_EQ(check.problems[0], "XDI 0x2030 requested at 100 Hz, device applied 50 Hz");
  EXPECT_EQ(check.problems[1], "XDI 0xC020 requested at 65535 Hz is missing from the ack");
  EXPECT_FALSE(compareOutputConfiguration({{0x2030, 100}}, {{0x2030, 100}, {0x4020, 100}}).ok);
  // Only rateless items may come back as 0xFFFF.
  EXPECT_FALSE(compareOutputConfiguration({{0x2030, 100}}, {{0x2030, 0xFFFF}}).ok);
}

TEST(XsensCodec, OversizedPayloadIsRefused) {
  EXPECT_THROW((void)encodeMessage(mid::MTData2, std::vector<std::uint8_t>(8186)), InputError);
}

TEST(XsensCodec, FactoryMakesEveryProtocol) {
  for (const auto& name : decoderProtocols()) EXPECT_EQ(makeDecoder(name)->protocol(), name);
  EXPECT_THROW((void)makeDecoder("ubx"), InputError);
}

// A scripted device: answers each request the way an MTi does, through the real codec both ways.
struct FakeMti {
  std::vector<OutputConfig> applyAs;  // what the device claims it applied (empty: as asked)
  std::optional<std::uint8_t> errorOnSetOutput;
  XsensDecoder fromHost;
  std::vector<std::uint8_t> answer(const std::vector<std::uint8_t>& request) {
    fromHost.feed(request, 0.0);
    std::vector<std::uint8_t> out = encodeMtData2(DataPacket{});  // a frame still in flight
    for (const auto& any : fromHost.takeMessages()) {
      const auto& m = std::get<Message>(any);
      std::vector<std::uint8_t> reply;
      if (m.mid == mid::GoToConfig) reply = encodeMessage(mid::GoToConfigAck);
      if (m.mid == mid::ReqDID) reply = encodeDeviceId(0x03880123);
      if (m.mid == mid::SetOutputConfiguration) {
        reply = errorOnSetOutput
                    ? encodeError(*errorOnSetOutput)
                    : encodeOutputConfigurationAck(applyAs.empty() ? m.outputConfig : applyAs);
      }
      if (m.mid == mid::GoToMeasurement) reply = encodeMessage(mid::GoToMeasurementAck);
      out.insert(out.end(), reply.begin(), reply.end());
    }
    return out;
  }
};

void runExchange(ConfigExchange& x, FakeMti& device) {
  XsensDecoder fromDevice;
  auto send = x.start();
  for (int round = 0; round < 10 && !send.empty(); ++round) {
    fromDevice.feed(device.answer(send), 0.0);
    send.clear();
    for (const auto& any : fromDevice.takeMessages()) {
      auto next = x.onMessage(std::get<Message>(any));
      send.insert(send.end(), next.begin(), next.end());
    }
  }
}

const std::vector<OutputConfig> kWanted{{0x1020, 0xFFFF}, {0x2030, 100}, {0xC020, 100}};

TEST(XsensConfigExchange, CompletesAgainstAnAgreeingDevice) {
  ConfigExchange x(kWanted);
  FakeMti device;
  runExchange(x, device);
  EXPECT_TRUE(x.done()) << x.error();
  EXPECT_EQ(x.deviceId().value(), 0x03880123u);
  EXPECT_EQ(x.applied(), kWanted);
}

TEST(XsensConfigExchange, FailsWhenTheAckDiffersFromTheRequest) {
  ConfigExchange x(kWanted);
  FakeMti device;
  device.applyAs = {{0x1020, 0xFFFF}, {0x2030, 50}, {0xC020, 100}};
  runExchange(x, device);
  EXPECT_TRUE(x.failed());
  EXPECT_EQ(x.error(),
            "SetOutputConfiguration: device applied a different configuration: XDI 0x2030 "
            "requested at 100 Hz, device applied 50 Hz");
}

TEST(XsensConfigExchange, SurfacesDeviceErrorsAndTimesOut) {
  ConfigExchange x(kWanted);
  FakeMti device;
  device.errorOnSetOutput = 33;
  runExchange(x, device);
  EXPECT_TRUE(x.failed());
  EXPECT_EQ(x.error(), "SetOutputConfiguration: device error 33 (invalid parameter)");

  ConfigExchange silent(kWanted, 2);
  EXPECT_EQ(silent.start(), encodeGoToConfig());
  EXPECT_EQ(silent.onTimeout(), encodeGoToConfig());
  EXPECT_EQ(silent.onTimeout(), encodeGoToConfig());
  EXPECT_TRUE(silent.onTimeout().empty());
  EXPECT_EQ(silent.error(), "GoToConfig: no answer after 3 tries");
}

TEST(XsensConfigExchange, WakeUpIsAnsweredAndRestarts) {
  ConfigExchange x(kWanted);
  (void)x.start();
  Message ack;
  ack.mid = mid::GoToConfigAck;
  EXPECT_EQ(x.onMessage(ack), encodeReqDID());
  Message wake;
  wake.mid = mid::WakeUp;
  auto expected = encodeWakeUpAck();
  const auto again = encodeGoToConfig();
  expected.insert(expected.end(), again.begin(), again.end());
  EXPECT_EQ(x.onMessage(wake), expected);
  EXPECT_EQ(x.step(), ConfigExchange::Step::GoToConfig);
}

}  // namespace
}  // namespace magcal::codec::xsens
