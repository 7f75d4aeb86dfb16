// magcal train: train the BP heading corrector (and fit the deviation-table and Fourier baselines)
// on an AHRS + reference recording; print the held-out comparison; write MODEL.json.
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/magcal/arguments.h"
#include "app/magcal/command_registry.h"
#include "app/magcal/commands/heading_cli.h"
#include "core/common/input_error.h"
#include "core/evaluation/heading_comparison.h"
#include "core/io/atomic_write.h"

namespace magcal::cli {
namespace {

int runTrain(const std::vector<std::string>& argv) {
  const Arguments args(argv,
                       headingValueOptions({"--hidden", "--trainer", "--seed", "-o", "--output",
                                            "--fourier-order", "--max-epochs", "--weight-decay"}),
                       {"--json", "--no-tilt", "--field-inputs"});
  args.requirePositional(1, "one INPUT.csv");
  const std::string output = args.value("-o").value_or(args.value("--output").value_or(""));
  if (output.empty()) throw UsageError("option -o MODEL.json is required");

  evaluation::ComparisonOptions options;
  std::vector<int> hidden;
  for (double h : args.numbers("--hidden")) {
    if (h < 1 || h > 200 || h != std::floor(h))
      throw UsageError("option --hidden: layer sizes 1 to 200, e.g. 10 or 16,8");
    hidden.push_back(int(h));
  }
  if (!hidden.empty()) options.network.hidden = hidden;
  try {
    options.network.training.trainer = neural::parseTrainer(args.value("--trainer", "lm"));
  } catch (const std::invalid_argument&) {
    throw UsageError("option --trainer: expected lm or adam");
  }
  const long seed = args.integer("--seed", 1);
  if (seed < 0) throw UsageError("option --seed must not be negative");
  options.network.seed = std::uint64_t(seed);
  options.network.training.seed = std::uint64_t(seed);
  options.split.seed = std::uint64_t(seed);
  options.fourierOrder = int(args.integer("--fourier-order", 6));
  if (options.fourierOrder < 2 || options.fourierOrder > 20)
    throw UsageError("option --fourier-order: 2 to 20");
  options.network.training.maxEpochs = int(args.integer("--max-epochs", 200));
  if (options.network.training.maxEpochs < 1) throw UsageError("option --max-epochs must be >= 1");
  options.network.training.weightDecay = args.number("--weight-decay", 1e-5);
  options.network.useTilt = !args.flag("--no-tilt");
  options.network.useField = args.flag("--field-inputs");

  const HeadingInput in = loadHeadingInput(args);
  const neural::TimeSplit split =
      neural::splitByTimeBlocks(in.data.t, in.data.usable, options.split);
  evaluation::HeadingModels models;
  try {
    models = evaluation::trainHeadingModels(in.data, split, options);
  } catch (const InputError& e) {
    throw InputError(in.inputPath, 0, e.what());
  } catch (const std::invalid_argument& e) {
    throw InputError(in.inputPath, 0, e.what());
  }
  const evaluation::HeadingComparison held =
      evaluation::compareHeadingMethods(in.data, models, split.test);

  nlohmann::json options_json = {{"hidden", options.network.hidden},
                                 {"trainer", neural::toString(options.network.training.trainer)},
                                 {"seed", seed},
                                 {"tilt_inputs", options.network.useTilt},
                                 {"field_inputs", options.network.useField},
                                 {"fourier_order", options.fourierOrder},
                                 {"split_block_s", options.split.blockS}};
  const nlohmann::json model = {{"format", "magcal-heading-model"},
                                {"version", 1},
                                {"input", in.inputPath},
                                {"calibration", in.calibrationPath},
                                {"reference_column", in.referenceName},
                                {"options", options_json},
                                {"time_offset_s", in.data.alignment.offsetS},
                                {"time_offset_confidence", in.data.alignment.confidence},
                                {"split",
                                 {{"train", split.train.size()},
                                  {"validation", split.validation.size()},
                                  {"test", split.test.size()}}},
                                {"heading_model", evaluation::toJson(models)},
                                {"metrics", evaluation::toJson(held)}};
  io::writeFileAtomically(output, model.dump(2) + "\n");

  if (args.flag("--json")) {
    std::cout << evaluation::toJson(held).dump(2) << "\n";
  } else {
    std::cout << "held-out comparison (test blocks: " << split.test.size() << " samples)\n"
              << evaluation::formatComparison(held);
  }
  for (const std::string& w : models.warnings) std::cerr << "magcal train: warning: " << w << "\n";
  std::cerr << "magcal train: " << models.report.epochs << " epochs (" << models.report.stopReason
            << "), model -> " << output << "\n";
  return kOk;
}

}  // namespace

MAGCAL_REGISTER_COMMAND(Command{
    "train", "train the BP heading corrector against a reference heading",
    "usage: magcal train INPUT.csv --calibration CAL.json -o MODEL.json\n"
    "                    [--reference-column NAME] [--hidden 10[,N...]] [--trainer lm|adam]\n"
    "                    [--seed S] [--json]\n"
    "  more: [--frame frd|flu] [--reference-frame enu|ned|nwu] [--motion any|walk|handheld] "
    "[--no-tilt] [--field-inputs]\n"
    "        [--fourier-order 6] [--max-epochs 200] [--weight-decay 1e-5]\n"
    "  INPUT.csv: t, mag_x..z, acc_x..z, optional gyr_x..z (rad/s), and ref_heading_deg (deg,\n"
    "  clockwise from north) or ref_qw..ref_qz (body to ENU). Body axes x forward, y right,\n"
    "  z down (--frame flu for z up). Prints held-out figures on 1 s block means.",
    runTrain});

}  // namespace magcal::cli
