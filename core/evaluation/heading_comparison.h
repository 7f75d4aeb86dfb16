#pragma once
// Every heading-correction method side by side on held-out data: none, the 5-coefficient deviation
// table, a higher-order Fourier series and the BP network. Training sees only the training (and,
// for early stopping, validation) blocks of a time-block split; figures come from the test blocks.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/evaluation/fourier_correction.h"
#include "core/evaluation/heading_data.h"
#include "core/evaluation/heading_metrics.h"
#include "core/neural/heading_model.h"
#include "core/neural/time_split.h"

namespace magcal::evaluation {

struct ComparisonOptions {
  int fourierOrder = 6;
  double fourierRidge = 1e-4;
  neural::HeadingModelOptions network;
  /// What the network learns the residual of (its first stage) instead of the whole correction;
  /// it falls back to the first stage alone when the residual does not help on the validation
  /// blocks.
  /// kField (the default since session 10): a refinement of the calibrated field fitted to the
  /// reference (heading::FieldRefinement), the paper's body-fixed error model, which carries over
  /// to the tilts of another recording; kDeviationTable: the 5-coefficient table in the heading.
  /// Chosen on the family's development pairs of seeds 1-6 (`bench/family_margins --pairs dev6
  /// --first-stage field|table`): members meeting the bar per pair 9 9 9 9 9 9 against
  /// 8 9 8 8 9 9, mean non-vehicle margin 0.340 against 0.349, every non-vehicle pair met with
  /// both; the vehicle met on 6 of 6 pairs against 3. Held-out seeds 12, 22, 32, run once: 9 / 9 /
  /// 9 against 8 / 9 / 9.
  enum class FirstStage { kNone, kDeviationTable, kFourier, kField };
  FirstStage networkFirstStage = FirstStage::kField;
  heading::FieldRefinementOptions fieldRefinement;
  neural::SplitOptions split;
  double blockS = 1.0;  ///< block length of the headline figures
};

struct HeadingModels {
  FourierCorrection deviationTable;
  FourierCorrection fourier;
  neural::HeadingModel network;
  neural::TrainReport report;
  /// What the training blocks leave uncovered (trainingCoverage), for the user: empty when the
  /// data are what the correction was shown to carry over from.
  std::vector<std::string> warnings;
};

struct MethodMetrics {
  std::string name;  ///< "none", "deviation_table", "fourier", "network"
  HeadingMetrics metrics;
};

struct HeadingComparison {
  std::vector<MethodMetrics> methods;
  double timeOffsetS = 0;
  double timeOffsetConfidence = 0;
  std::size_t samples = 0;  ///< samples evaluated (reference present, tilt filter converged)
  /// Samples with a reference left out because the tilt filter had not converged yet; every
  /// figure (per-sample maximum included) is after convergence.
  std::size_t excludedBeforeConvergence = 0;
  [[nodiscard]] const HeadingMetrics& of(const std::string& name) const;
};

/// Fits the baselines and trains the network on split.train (split.validation for early stopping).
/// Throws magcal::InputError when the split leaves too few samples.
[[nodiscard]] HeadingModels trainHeadingModels(const HeadingData& data,
                                               const neural::TimeSplit& split,
                                               const ComparisonOptions& options);

/// Corrected heading of every sample by one method.
[[nodiscard]] std::vector<double> correctedHeadingDeg(const HeadingData& data,
                                                      const HeadingModels& models,
                                                      const std::string& method);

/// Figures of every method on the samples `indices` (the network only when models has one).
[[nodiscard]] HeadingComparison compareHeadingMethods(const HeadingData& data,
                                                      const HeadingModels& models,
                                                      const std::vector<std::size_t>& indices,
                                                      double blockS = 1.0);

/// {"methods": {"none": M, ...}, "time_offset_s": x, "time_offset_confidence": c, "samples": n,
///  "excluded_before_convergence": k}
[[nodiscard]] nlohmann::json toJson(const HeadingComparison& c);
/// Table 1 (reference against corrected heading per method) and the summary figures, as text.
[[nodiscard]] std::string formatComparison(const HeadingComparison& c);

/// The "heading_model" object of a calibration file / MODEL.json: baselines and network.
[[nodiscard]] nlohmann::json toJson(const HeadingModels& m);
/// Throws std::invalid_argument naming what is missing.
[[nodiscard]] HeadingModels headingModelsFromJson(const nlohmann::json& j);
/// The same for a model a user hands us: any problem is an InputError naming `source`.
[[nodiscard]] HeadingModels headingModelsFromJson(const nlohmann::json& j,
                                                  const std::string& source);

}  // namespace magcal::evaluation
