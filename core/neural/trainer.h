#pragma once
// Trainers for Mlp: Levenberg-Marquardt (small networks, as MATLAB's trainlm) and Adam (larger
// ones). Both minimise mean squared error + weightDecay * |weights|^2, stop early when the
// validation error has not improved for `patience` epochs (and return the best network seen), are
// deterministic for a given seed, report progress through a callback and stop when the cancel flag
// is set. The callback runs on the training thread; the flag may be set from any thread.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "core/neural/mlp.h"

namespace magcal::neural {

enum class Trainer { kLevenbergMarquardt, kAdam };

/// "lm" or "adam"; throws std::invalid_argument otherwise.
[[nodiscard]] Trainer parseTrainer(const std::string& name);
[[nodiscard]] std::string toString(Trainer t);

struct TrainProgress {
  int epoch = 0;
  double trainMse = 0;
  double validationMse = 0;  ///< NaN without validation data
};

struct TrainOptions {
  Trainer trainer = Trainer::kLevenbergMarquardt;
  int maxEpochs = 200;           ///< LM iterations or Adam passes over the data
  double weightDecay = 1e-5;     ///< L2 penalty on weights (not biases)
  int patience = 12;             ///< epochs without validation improvement before stopping
  double minImprovement = 1e-4;  ///< relative validation improvement that counts
  std::uint64_t seed = 1;        ///< Adam batch order (initial weights come from the Mlp's seed)
  double learningRate = 3e-3;    ///< Adam
  int batchSize = 64;            ///< Adam
  double mu = 1e-3;              ///< LM initial damping
  std::function<void(const TrainProgress&)> progress;
  const std::atomic<bool>* cancel = nullptr;
};

struct TrainReport {
  int epochs = 0;
  double trainMse = 0;
  double validationMse = 0;
  bool cancelled = false;
  /// HeadingModel with a first stage: validation MSE (deg^2) of the first stage alone and with
  /// the residual network (0 when there is no first stage).
  double firstStageValidationMseDeg2 = 0, residualValidationMseDeg2 = 0;
  /// The same for no correction at all; the model is dropped to none when it is not below it.
  double noneValidationMseDeg2 = 0;
  std::string stopReason;  ///< "early stopping", "max epochs", "converged", "cancelled"
};

/// Trains `net` in place on columns of x / target; validation data may be empty (no early
/// stopping).
TrainReport train(Mlp& net, const Eigen::MatrixXd& x, const Eigen::MatrixXd& target,
                  const Eigen::MatrixXd& xVal, const Eigen::MatrixXd& targetVal,
                  const TrainOptions& options);

}  // namespace magcal::neural
