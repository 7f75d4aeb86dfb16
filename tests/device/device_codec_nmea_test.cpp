// NMEA 0183 heading sentences: gpsd's examples, HDG arithmetic per the standard, PASHR attitude.
#include <gtest/gtest.h>

#include "device/codecs/nmea.h"
#include "tests/device/codec_test_util.h"

namespace magcal::codec::nmea {
namespace {

using test::bytesOf;
using test::feedAll;

std::vector<Message> decodeAll(const std::string& text, NmeaDecoder& d) {
  feedAll(d, bytesOf(text));
  std::vector<Message> out;
  for (auto& m : d.takeMessages()) out.push_back(std::get<Message>(m));
  return out;
}

TEST(NmeaCodec, GpsdExamples) {
  NmeaDecoder d;
  const auto m =
      decodeAll("$HEHDT,341.8,T*21\r\n$APHDM,218.634,M*39\r\n$SDHDG,234.6,,,1.3,E*34\r\n", d);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].kind, Kind::HDT);
  EXPECT_EQ(m[0].talker, "HE");
  EXPECT_DOUBLE_EQ(*m[0].trueHeadingDeg, 341.8);
  EXPECT_EQ(m[1].kind, Kind::HDM);
  EXPECT_EQ(m[1].talker, "AP");
  EXPECT_DOUBLE_EQ(*m[1].magneticHeadingDeg, 218.634);
  EXPECT_EQ(m[2].kind, Kind::HDG);
  EXPECT_FALSE(m[2].deviationDeg);
  EXPECT_DOUBLE_EQ(*m[2].variationDeg, 1.3);
  EXPECT_NEAR(*m[2].trueHeadingDeg, 235.9, 1e-9);
  const auto samples = d.takeSamples();
  ASSERT_EQ(samples.size(), 3u);
  EXPECT_DOUBLE_EQ(*samples[0].headingDeg, 341.8);
  EXPECT_DOUBLE_EQ(*samples[1].headingDeg, 218.634);
  EXPECT_EQ(d.stats().checksumErrors, 0u);
}

TEST(NmeaCodec, ProtocolsMdExamples) {
  NmeaDecoder d;
  const auto m = decodeAll(
      "$HEHDT,123.4,T*2B\r\n$HCHDM,120.2,M*28\r\n$HCHDG,120.2,0.0,E,3.1,W*53\r\n"
      "$PASHR,123456.789,123.45,T,-1.23,2.34,,0.05,0.05,0.10,1,3*15\r\n",
      d);
  ASSERT_EQ(m.size(), 4u);
  EXPECT_DOUBLE_EQ(*m[0].trueHeadingDeg, 123.4);
  EXPECT_DOUBLE_EQ(*m[1].magneticHeadingDeg, 120.2);
  // Westerly variation is subtracted: true = 120.2 + 0.0 - 3.1.
  EXPECT_NEAR(*m[2].magneticHeadingDeg, 120.2, 1e-9);
  EXPECT_NEAR(*m[2].trueHeadingDeg, 117.1, 1e-9);
  EXPECT_EQ(m[3].kind, Kind::PASHR);
  EXPECT_EQ(m[3].utcTime, "123456.789");
  EXPECT_DOUBLE_EQ(*m[3].trueHeadingDeg, 123.45);
  EXPECT_DOUBLE_EQ(*m[3].rollDeg, -1.23);
  EXPECT_DOUBLE_EQ(*m[3].pitchDeg, 2.34);
  EXPECT_FALSE(m[3].heaveM);
  EXPECT_DOUBLE_EQ(*m[3].headingSigmaDeg, 0.10);
  EXPECT_EQ(*m[3].gnssQuality, 1);
  EXPECT_EQ(*m[3].imuAlignment, 3);
  const auto s = d.takeSamples();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(*s[3].eulerDeg, Eigen::Vector3d(-1.23, 2.34, 123.45));
}

TEST(NmeaCodec, HdgDeviationWestIsSubtracted) {
  // The spec, not gpsd: a westerly deviation lowers the magnetic heading.
  const auto m = parseSentence("$HCHDG,10.0,2.5,W,4.0,W*00");
  ASSERT_TRUE(m);
  EXPECT_NEAR(*m->magneticHeadingDeg, 7.5, 1e-12);
  EXPECT_NEAR(*m->trueHeadingDeg, 3.5, 1e-12);
  const auto wrap = parseSentence("$HCHDG,1.0,2.0,W,,*00");
  ASSERT_TRUE(wrap);
  EXPECT_NEAR(*wrap->magneticHeadingDeg, 359.0, 1e-12);
  EXPECT_FALSE(wrap->trueHeadingDeg);
}

TEST(NmeaCodec, BadOrMissingChecksumIsRejected) {
  NmeaDecoder d;
  const auto m = decodeAll("$HEHDT,341.8,T*22\r\n$HEHDT,341.8,T\r\n$HEHDT,341.8,T*21\r\n", d);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(d.stats().checksumErrors, 2u);
}

TEST(NmeaCodec, OtherSentencesAndAshtechFormsAreIgnored) {
  NmeaDecoder d;
  const auto m =
      decodeAll(withChecksum("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,,,,") +
                    withChecksum("PASHR,POS,0,10,123456.00") + encodeHdt(5.0),
                d);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_DOUBLE_EQ(*m[0].trueHeadingDeg, 5.0);
}

TEST(NmeaCodec, CutSentenceRestartsAtDollar) {
  NmeaDecoder d;
  const auto m = decodeAll("$HEHDT,34$HEHDT,341.8,T*21\n", d);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_GE(d.stats().resyncs, 1u);
}

TEST(NmeaCodec, EncodersRoundTrip) {
  NmeaDecoder d;
  Message a;
  a.kind = Kind::PASHR;
  a.utcTime = "235959.250";
  a.trueHeadingDeg = 359.99;
  a.rollDeg = -12.5;
  a.pitchDeg = 3.25;
  a.heaveM = 0.12;
  a.rollSigmaDeg = 0.011;
  a.pitchSigmaDeg = 0.012;
  a.headingSigmaDeg = 0.2;
  a.gnssQuality = 4;
  a.imuAlignment = 3;
  const auto m = decodeAll(encodeHdt(12.34, "GP") + encodeHdm(0.5) + encodeHdg(90, 1.5, -2.25) +
                               encodeHdg(45, std::nullopt, std::nullopt, "II") + encodePashr(a),
                           d);
  ASSERT_EQ(m.size(), 5u);
  EXPECT_EQ(m[0].talker, "GP");
  EXPECT_DOUBLE_EQ(*m[0].trueHeadingDeg, 12.34);
  EXPECT_DOUBLE_EQ(*m[1].magneticHeadingDeg, 0.5);
  EXPECT_DOUBLE_EQ(*m[2].deviationDeg, 1.5);
  EXPECT_DOUBLE_EQ(*m[2].variationDeg, -2.25);
  EXPECT_NEAR(*m[2].trueHeadingDeg, 89.25, 1e-12);
  EXPECT_EQ(m[3].talker, "II");
  EXPECT_FALSE(m[3].variationDeg);
  EXPECT_DOUBLE_EQ(*m[3].magneticHeadingDeg, 45.0);
  EXPECT_EQ(m[4].utcTime, a.utcTime);
  EXPECT_DOUBLE_EQ(*m[4].trueHeadingDeg, 359.99);
  EXPECT_DOUBLE_EQ(*m[4].rollDeg, -12.5);
  EXPECT_DOUBLE_EQ(*m[4].heaveM, 0.12);
  EXPECT_DOUBLE_EQ(*m[4].pitchSigmaDeg, 0.012);
  EXPECT_EQ(*m[4].gnssQuality, 4);
  EXPECT_EQ(*m[4].imuAlignment, 3);
}

}  // namespace
}  // namespace magcal::codec::nmea
