// The motion family's bar margins for one set of heading options: the tool behind every choice
// of a heading constant (docs/heading-and-network.md, "Fourth attempt").
//
//   family_margins [--pairs dev|dev6|held] [--velocity-weight W] [--ensemble N]
//                  [--min-tilt-scale RAD] [--min-residual-gain G] [--tilt combined|robust|
//                  complementary] [--robust-tau S] [--first-stage table|fourier|none]
//                  [--members a,b,...] [--arw-candidates A,B,...|none] [--arw A]
//                  [--gyro-errors SCALE,CROSS]
//
// `dev` (default): train on seed 1 and judge seed 2, 2 -> 3, 3 -> 1, pairs a constant may be
// chosen on; `dev6` adds 4 -> 5, 5 -> 6, 6 -> 4 (seeds no constant was chosen on before session
// 8). `held`: 11 -> 12, 21 -> 22, 31 -> 32, the family test's held-out seeds, to be run once for
// a candidate chosen on the development pairs. Same set-up and bar as core_evaluation_family_test
// (600 s trains, 400 s judges; both judge with evaluation::judgeFamilyBar). The margin of a pair
// is the largest ratio of the network's block RMS or max to the limit it must stay under (<= 1
// meets the bar).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "core/evaluation/family_bar.h"
#include "core/evaluation/heading_comparison.h"
#include "core/simulation/motion_family.h"

using namespace magcal;
using namespace magcal::evaluation;

namespace {

constexpr double kTrainS = 600.0, kJudgeS = 400.0;

struct Settings {
  std::string pairs = "dev";  ///< dev, dev6 (adds 4 -> 5, 5 -> 6, 6 -> 4) or held
  HeadingDataOptions data;
  ComparisonOptions comparison;
  std::vector<std::string> members;
  sim::GyroErrorRanges gyroErrors;
};

struct PairResult {
  std::string member;
  std::uint64_t trainSeed = 0, judgeSeed = 0;
  HeadingComparison held;
  neural::TrainReport report;
  HeadingComparison validation;  ///< the training seed's validation blocks
  double margin = 0;
};

PairResult runPair(const Settings& s, const std::string& name, std::uint64_t trainSeed,
                   std::uint64_t judgeSeed) {
  const sim::FamilyMember& member = sim::familyMember(name);
  const sim::FamilyScenario train =
      sim::simulateFamilyMember(member, trainSeed, kTrainS, 50.0, {}, s.gyroErrors);
  const sim::FamilyScenario judge =
      sim::simulateFamilyMember(member, judgeSeed, kJudgeS, 50.0, {}, s.gyroErrors);
  const HeadingData dTrain =
      prepareHeadingData(recordingOf(train.scenario), train.scenario.calibration, s.data);
  const HeadingData dJudge =
      prepareHeadingData(recordingOf(judge.scenario), judge.scenario.calibration, s.data);
  const neural::TimeSplit split =
      neural::splitByTimeBlocks(dTrain.t, dTrain.usable, s.comparison.split);
  const HeadingModels models = trainHeadingModels(dTrain, split, s.comparison);
  std::vector<std::size_t> all(dJudge.t.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  PairResult r;
  r.member = name;
  r.trainSeed = trainSeed;
  r.judgeSeed = judgeSeed;
  r.held = compareHeadingMethods(dJudge, models, all);
  r.report = models.report;
  r.validation = compareHeadingMethods(dTrain, models, split.validation);
  r.margin = judgeFamilyBar(r.held).margin;
  return r;
}

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

Settings parse(int argc, char** argv) {
  Settings s;
  for (const sim::FamilyMember& m : sim::motionFamily()) s.members.push_back(m.name);
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--pairs")
      s.pairs = value;
    else if (key == "--velocity-weight")
      s.data.combined.velocity.weight = std::stod(value);
    else if (key == "--min-residual-gain")
      s.comparison.network.minResidualGain = std::stod(value);
    else if (key == "--ensemble")
      s.comparison.network.ensembleSize = std::stoi(value);
    else if (key == "--tilt")
      s.data.tiltSource = value == "robust"          ? TiltSource::kRobust
                          : value == "complementary" ? TiltSource::kComplementary
                                                     : TiltSource::kCombined;
    else if (key == "--robust-tau")
      s.data.robust.filter.tauAccS = std::stod(value);
    else if (key == "--arw-candidates") {
      s.data.combined.velocity.angleRandomWalkCandidates.clear();
      if (value != "none")
        for (const std::string& item : splitList(value))
          s.data.combined.velocity.angleRandomWalkCandidates.push_back(std::stod(item));
    } else if (key == "--gyro-errors") {
      const std::vector<std::string> v = splitList(value);
      s.gyroErrors = {std::stod(v.at(0)), std::stod(v.at(1))};
    } else if (key == "--arw")
      s.data.combined.velocity.angleRandomWalk = std::stod(value);
    else if (key == "--min-tilt-scale")
      s.comparison.network.minTiltScaleRad = std::stod(value);
    else if (key == "--first-stage")
      s.comparison.networkFirstStage = value == "none"    ? ComparisonOptions::FirstStage::kNone
                                       : value == "field" ? ComparisonOptions::FirstStage::kField
                                       : value == "fourier"
                                           ? ComparisonOptions::FirstStage::kFourier
                                           : ComparisonOptions::FirstStage::kDeviationTable;
    else if (key == "--members")
      s.members = splitList(value);
    else {
      std::fprintf(stderr, "family_margins: unknown option '%s'\n", key.c_str());
      std::exit(2);
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const Settings s = parse(argc, argv);
  using Pairs = std::vector<std::pair<std::uint64_t, std::uint64_t>>;
  const Pairs pairs = s.pairs == "held"   ? Pairs{{11, 12}, {21, 22}, {31, 32}}
                      : s.pairs == "dev6" ? Pairs{{1, 2}, {2, 3}, {3, 1}, {4, 5}, {5, 6}, {6, 4}}
                                          : Pairs{{1, 2}, {2, 3}, {3, 1}};
  struct Job {
    std::string member;
    std::uint64_t train, judge;
  };
  std::vector<Job> jobs;
  for (const std::string& m : s.members)
    for (const auto& [train, judge] : pairs) jobs.push_back({m, train, judge});
  std::vector<PairResult> results(jobs.size());
  std::mutex next;
  std::size_t nextJob = 0;
  auto worker = [&] {
    for (;;) {
      std::size_t j;
      {
        std::lock_guard<std::mutex> lock(next);
        if (nextJob == jobs.size()) return;
        j = nextJob++;
      }
      results[j] = runPair(s, jobs[j].member, jobs[j].train, jobs[j].judge);
    }
  };
  const unsigned threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < threads; ++k) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();

  std::printf(
      "| member | train -> judge | network rms / max | table | Fourier | margin | validation MSE "
      "table / with residual | validation block rms table / network | residual |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  double sum = 0, worstNonVehicle = 0;
  int metNonVehicle = 0, nonVehicle = 0;
  std::vector<int> metPerPair(pairs.size(), 0);
  for (std::size_t j = 0; j < results.size(); ++j) {
    const PairResult& r = results[j];
    const auto& net = r.held.of("network").blocks;
    const auto& table = r.held.of("deviation_table").blocks;
    const auto& four = r.held.of("fourier").blocks;
    const bool dropped = r.report.stopReason.find("residual dropped") != std::string::npos;
    std::printf(
        "| %s | %llu -> %llu | %.3f / %.3f | %.3f / %.3f | %.3f / %.3f | %.3f%s | %.4f / %.4f | "
        "%.3f / %.3f | %s |\n",
        r.member.c_str(), static_cast<unsigned long long>(r.trainSeed),
        static_cast<unsigned long long>(r.judgeSeed), net.rmsDeg, net.maxAbsDeg, table.rmsDeg,
        table.maxAbsDeg, four.rmsDeg, four.maxAbsDeg, r.margin, r.margin <= 1.0 ? "" : " (no)",
        r.report.firstStageValidationMseDeg2, r.report.residualValidationMseDeg2,
        r.validation.of("deviation_table").blocks.rmsDeg, r.validation.of("network").blocks.rmsDeg,
        dropped ? "dropped" : "kept");
    metPerPair[j % pairs.size()] += r.margin <= 1.0;
    if (r.member == "vehicle") continue;
    ++nonVehicle;
    sum += r.margin;
    worstNonVehicle = std::max(worstNonVehicle, r.margin);
    metNonVehicle += r.margin <= 1.0;
  }
  std::printf("non-vehicle pairs met %d of %d, mean margin %.3f, worst %.3f; members met per pair:",
              metNonVehicle, nonVehicle, nonVehicle ? sum / nonVehicle : 0.0, worstNonVehicle);
  for (std::size_t p = 0; p < pairs.size(); ++p)
    std::printf(" %llu->%llu %d", static_cast<unsigned long long>(pairs[p].first),
                static_cast<unsigned long long>(pairs[p].second), metPerPair[p]);
  std::printf("\n");
  return 0;
}
