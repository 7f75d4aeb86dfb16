// magcal evaluate: the paper's Table 1 and the accuracy figures of every heading-correction method
// (none, deviation table, Fourier, network) on a recording, with the models `magcal train` wrote.
#include <iostream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <stdexcept>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/heading_cli.h"
#include "core/common/input_error.h"
#include "core/evaluation/heading_comparison.h"
#include "core/io/json_text.h"
#include "core/io/table.h"

namespace magcal::cli {
namespace {

evaluation::HeadingModels loadModels(const std::optional<std::string>& modelPath,
                                     const HeadingInput& in) {
  nlohmann::json j;
  std::string source;
  if (modelPath) {
    source = *modelPath;
    j = io::parseJsonText(io::readTextFile(source), source);
    if (!j.contains("heading_model"))
      throw InputError(source, 0, "no 'heading_model' object (write one with magcal train)");
    j = j.at("heading_model");
  } else if (in.calibrationHeadingModel) {
    source = in.calibrationPath;
    j = *in.calibrationHeadingModel;
  } else {
    return {};  // nothing trained: only "none" can be reported
  }
  return evaluation::headingModelsFromJson(j, source);
}

int runEvaluate(const std::vector<std::string>& argv) {
  const Arguments args(argv, headingValueOptions({"--model"}), {"--json"});
  args.requirePositional(1, "one INPUT.csv");
  const HeadingInput in = loadHeadingInput(args);
  const auto modelPath = args.value("--model");
  const evaluation::HeadingModels models = loadModels(modelPath, in);
  const bool haveModels = modelPath || in.calibrationHeadingModel;
  std::vector<std::size_t> all(in.data.t.size());
  std::iota(all.begin(), all.end(), 0);
  evaluation::HeadingComparison c = evaluation::compareHeadingMethods(in.data, models, all);
  if (!haveModels) c.methods.resize(1);  // no stored baselines: "none" only
  if (args.flag("--json")) {
    std::cout << evaluation::toJson(c).dump(2) << "\n";
  } else {
    if (!haveModels) std::cout << "no --model and no heading_model in the calibration: raw only\n";
    std::cout << evaluation::formatComparison(c);
  }
  return kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "evaluate", "Table 1 and heading accuracy of every correction method on a recording",
    "usage: magcal evaluate INPUT.csv --calibration CAL.json [--model MODEL.json] [--json]\n"
    "  more: [--reference-column NAME] [--frame frd|flu] [--reference-frame enu|ned|nwu] [--motion "
    "any|walk|handheld]\n"
    "  Every sample is held out (the models were trained elsewhere); the deviation table and\n"
    "  Fourier baselines are the ones MODEL.json stores. Figures on 1 s block means and per "
    "sample.",
    runEvaluate});

}  // namespace magcal::cli
