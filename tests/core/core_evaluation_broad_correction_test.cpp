// The heading correction on real recordings: trained on one BROAD trial against its optical
// reference and judged on the other trials of the same sensor, which it never saw (held out by
// trial, not by time block). The magnetometer is BROAD's own (factory) calibration, the tilt the
// recordings' default.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "core/evaluation/heading_comparison.h"
#include "core/heading/frames.h"
#include "tests/core/core_heading_broad_trial.h"

using namespace magcal;
using namespace magcal::evaluation;

namespace {

/// deg: samples tilted further than this carry no reference. The heading of the x axis is
/// undefined where it points up or down, and BROAD's rotation trials pass through every
/// attitude; a compass is read within a few tens of degrees of level.
constexpr double kMaxReferenceTiltDeg = 45.0;

// Every heading trial but those with a magnet, whose field changes where the unit moves.
const std::vector<const char*> kTrials = [] {
  std::vector<const char*> out;
  for (const char* name : test::kBroadHeadingTrials)
    if (std::string(name).find("magnet") == std::string::npos) out.push_back(name);
  return out;
}();

HeadingRecording recordingOf(const test::BroadTrial& b, const std::string& name) {
  HeadingRecording r;
  r.source = name;
  r.referenceName = "opt_q";
  for (std::size_t i = 0; i < b.samples.size(); ++i) {
    r.t.push_back(b.samples[i].t);
    r.mag.push_back(b.samples[i].mag.value_or(Eigen::Vector3d::Constant(NAN)));
    r.acc.push_back(b.samples[i].acc);
    r.gyr.push_back(b.samples[i].gyr);
    r.tRef.push_back(b.samples[i].t);
    double ref = NAN;
    if (b.evaluate[i] && b.ref[i].coeffs().allFinite()) {
      const Eigen::Quaterniond frdToNed = heading::toFrdNed(
          b.ref[i].normalized(), heading::WorldFrame::kEnu, heading::BodyFrame::kFlu);
      const heading::Tilt tilt = heading::tiltOf(frdToNed);
      if (std::max(std::abs(tilt.rollRad), std::abs(tilt.pitchRad)) <
          kMaxReferenceTiltDeg * heading::kRadPerDeg)
        ref = heading::headingDeg(frdToNed);
    }
    r.refHeadingDeg.push_back(ref);
  }
  return r;
}

std::vector<double> rawErrorsDeg(const HeadingData& d) {
  std::vector<double> e;
  for (std::size_t i = 0; i < d.t.size(); ++i)
    if (d.usable[i]) e.push_back(heading::wrap180(d.referenceDeg[i] - d.magneticHeadingDeg[i]));
  return e;
}

double meanErrorDeg(const HeadingData& d) { return heading::circularMeanDeg(rawErrorsDeg(d)); }

double rmsDeg(const std::vector<double>& e) {
  double sq = 0;
  for (double x : e) sq += x * x;
  return std::sqrt(sq / double(e.size()));
}

const HeadingData& dataOf(const std::string& name) {
  static std::map<std::string, HeadingData> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  HeadingDataOptions o;
  o.alignTime = false;  // BROAD's optical and inertial streams share one clock
  const test::BroadTrial b = test::readBroadTrial(name);
  HeadingRecording r = recordingOf(b, name);
  // BROAD's metric removes one constant offset per trial (the optical frame's north against the
  // magnetic one): here the reference is turned by the trial's mean difference to the raw field.
  const double offset = meanErrorDeg(prepareHeadingData(r, Calibration{}, o));
  for (double& x : r.refHeadingDeg)
    if (std::isfinite(x)) x = heading::wrap360(x - offset);
  return cache.emplace(name, prepareHeadingData(r, Calibration{}, o)).first->second;
}

HeadingComparison judge(const std::string& train, const std::string& held,
                        ComparisonOptions::FirstStage stage) {
  const HeadingData& d = dataOf(train);
  ComparisonOptions o;
  o.networkFirstStage = stage;
  const neural::TimeSplit split = neural::splitByTimeBlocks(d.t, d.usable, o.split);
  const HeadingModels m = trainHeadingModels(d, split, o);
  const HeadingData& h = dataOf(held);
  std::vector<std::size_t> all(h.t.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return compareHeadingMethods(h, m, all);
}

// The reference's optical tracking drops out and the tilt limit leaves gaps of seconds: no sample
// in them may get an interpolated reference. Before dropouts were marked, the raw heading error
// about its mean was 9.5-58 deg RMS on these trials (the gaps bridged by straight lines); with
// them 3.1-5.0 deg, the factory calibration's error at tilts up to 45 deg.
TEST(BroadCorrection, ReferenceDropoutsAreNotBridged) {
  for (const char* name : kTrials) {
    const HeadingData& d = dataOf(name);
    const std::vector<double> e = rawErrorsDeg(d);
    std::printf("%.2s: %zu samples with a reference, raw error %.2f deg RMS about its mean\n", name,
                e.size(), rmsDeg(e));
    EXPECT_GT(e.size(), 800u) << name;
    EXPECT_LT(rmsDeg(e), 6.0) << name;
  }
}

// BROAD's trials cannot train a correction that carries over (the survey below): below 45 deg of
// tilt they cover 2-7 of the 12 heading sectors in 20-98 s of training blocks, and the training
// says both.
TEST(BroadCorrection, TrainingOnATrialWarnsThatItCoversTooLittle) {
  for (const char* name : kTrials) {
    const HeadingData& d = dataOf(name);
    const ComparisonOptions o;
    const HeadingModels m =
        trainHeadingModels(d, neural::splitByTimeBlocks(d.t, d.usable, o.split), o);
    bool tooShort = false, sectorsMissing = false;
    for (const std::string& w : m.warnings) {
      std::printf("%.2s: %s\n", name, w.c_str());
      tooShort |= w.find("may not carry over") != std::string::npos;
      sectorsMissing |= w.find("heading sectors") != std::string::npos;
    }
    EXPECT_TRUE(tooShort) << name;
    EXPECT_TRUE(sectorsMissing) << name;
  }
}

// Survey, not a verdict (run with --gtest_also_run_disabled_tests; figures in
// docs/heading-and-network.md, "Known limits"): corrections trained on one trial, judged on the
// others, 1 s block means RMS / max (deg).
TEST(BroadCorrection, DISABLED_TrainedOnOneTrialJudgedOnTheOthers) {
  using FS = ComparisonOptions::FirstStage;
  for (const char* train : {kTrials[0], kTrials[3]}) {
    std::printf(
        "train %.2s | held out | none | table | Fourier | network (field) | network (table) | "
        "samples\n",
        train);
    for (const char* held : kTrials) {
      if (held == train) continue;
      const HeadingComparison f = judge(train, held, FS::kField);
      const HeadingComparison t = judge(train, held, FS::kDeviationTable);
      auto cell = [](const HeadingComparison& c, const char* m) {
        return std::to_string(c.of(m).blocks.rmsDeg).substr(0, 5) + " / " +
               std::to_string(c.of(m).blocks.maxAbsDeg).substr(0, 5);
      };
      std::printf("| %.2s | %s | %s | %s | %s | %s | %zu |\n", held, cell(f, "none").c_str(),
                  cell(f, "deviation_table").c_str(), cell(f, "fourier").c_str(),
                  cell(f, "network").c_str(), cell(t, "network").c_str(), f.samples);
    }
  }
}

// The same survey's second half: each trial's own test blocks (held out by time within the trial)
// against the network trained on its other blocks.
TEST(BroadCorrection, DISABLED_OwnTestBlocks) {
  for (const char* name : kTrials) {
    const HeadingData& d = dataOf(name);
    ComparisonOptions o;
    const neural::TimeSplit split = neural::splitByTimeBlocks(d.t, d.usable, o.split);
    const HeadingModels m = trainHeadingModels(d, split, o);
    const HeadingComparison c = compareHeadingMethods(d, m, split.test);
    std::printf(
        "%.2s own test blocks: none %.3f table %.3f fourier %.3f network %.3f (n %zu, train %zu) "
        "%s\n",
        name, c.of("none").blocks.rmsDeg, c.of("deviation_table").blocks.rmsDeg,
        c.of("fourier").blocks.rmsDeg, c.of("network").blocks.rmsDeg, c.samples, split.train.size(),
        m.report.stopReason.c_str());
  }
}

}  // namespace
