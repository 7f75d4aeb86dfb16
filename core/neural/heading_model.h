#pragma once
// The neural heading corrector: a BP network that maps the magnetic heading (with, optionally, the
// tilt and the calibrated field) to the correction that brings it onto the reference heading.
// Heading is circular, so it enters as (sin, cos) and the correction leaves as a small angle (or as
// the sin/cos of it): 359 deg and 1 deg are neighbours for the network too. Inputs are standardised
// with statistics stored in the model, so a saved model is self-contained.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/heading/field_refinement.h"
#include "core/neural/mlp.h"
#include "core/neural/trainer.h"

namespace magcal::neural {

/// What the network sees of one sample.
struct HeadingInput {
  double magneticHeadingDeg = 0;  ///< tilt-compensated heading of the calibrated field
  double rollRad = 0;             ///< from the attitude filter
  double pitchRad = 0;
  Eigen::Vector3d field = Eigen::Vector3d::Zero();  ///< calibrated field, body FRD
};

enum class CorrectionOutput { kAngle, kSinCos };

struct HeadingModelOptions {
  std::vector<int> hidden{10};
  Activation hiddenActivation = Activation::kTanh;
  bool useTilt = true;
  bool useField = false;
  CorrectionOutput output = CorrectionOutput::kAngle;
  std::uint64_t seed = 1;  ///< initial weights
  /// Networks trained from different initial weights (seeds seed, seed + 1, ...) and averaged
  /// (one hidden layer only; deeper networks train one). The average is stored as one network
  /// with their hidden units side by side and the output weights divided by their number, so a
  /// model file and the device array keep their form; the report is the last member's. 3 by
  /// default (session 8), chosen with the velocity-aided tilt on the family's development pairs
  /// of seeds 1-6: members meeting the bar per pair 9 9 8 8 9 8 with 3, 9 8 8 8 8 8 with 1 and
  /// with 5 (`bench/family_margins --pairs dev6 --ensemble N`); it costs 2.5-3x the training time
  /// of one network.
  int ensembleSize = 3;
  /// With a first stage: the residual network is kept only when it removes more than this
  /// fraction of the first stage's validation MSE. 0: any improvement. 0.15 was tried on the
  /// motion family (seeds 11, 21, 31): it dropped the vehicle's residual on seed 11 (good) but not
  /// on seed 21 (where it did not transfer), and dropped a useful one on `warming` seed 31 (0.26 ->
  /// 0.35 deg held out), so it is not the default.
  double minResidualGain = 0.0;
  /// rad: the smallest scale the roll and pitch inputs are standardised with (0: their training
  /// std alone). Standardising by the training std made a drive with 1 deg of tilt spread see the
  /// next drive's different mount offset (up to 8 deg) as 8 sigma, where the tanh network
  /// extrapolates. 0.5 rad is above every family member's tilt spread (0.02-0.1 rad), so the tilt
  /// enters in one physical unit everywhere. Chosen on the development pairs of seeds 1-6
  /// (`bench/family_margins --pairs dev6 --min-tilt-scale S`; rule: every non-vehicle pair meets
  /// the bar, then the lowest mean margin over all 54 pairs): 0 0.465 (47 of 48 non-vehicle
  /// pairs met), 0.03 0.470, 0.06 0.467, 0.1 0.455, 0.15 0.444 (47 each), 0.25 0.433, 0.35 0.423,
  /// 0.5 0.419, 1.0 0.423 (48 each). Held-out seeds 12, 22, 32, run once: 8 / 9 / 9 members meet
  /// the bar (0: 8 / 8 / 8).
  double minTiltScaleRad = 0.5;
  TrainOptions training;
};

/// A float array for a device, with the layout that says how to read it.
struct DeviceArray {
  std::vector<float> values;
  nlohmann::json layout;
};

class HeadingModel {
 public:
  HeadingModel() = default;

  /// Trains on samples and their target corrections (deg, reference minus magnetic heading,
  /// wrapped); validation data drives early stopping. Throws std::invalid_argument on empty data.
  /// `baseFourier` (A, B_1, C_1, ..., B_k, C_k of a Fourier series in the magnetic heading, may be
  /// empty): the model's correction is that series plus the network, which learns the residual.
  /// `baseField` (may be empty): a refinement of the field that is part of the first stage too
  /// (its correction is added to the series').
  /// When the trained residual does not lower the validation error (training error without
  /// validation data) by options.minResidualGain below the first stage alone, the network's
  /// output is zeroed and the report says so: the model is then never worse than its first stage
  /// on the data that judged it.
  static HeadingModel train(const std::vector<HeadingInput>& in,
                            const std::vector<double>& targetDeg,
                            const std::vector<HeadingInput>& valIn,
                            const std::vector<double>& valTargetDeg,
                            const HeadingModelOptions& options, TrainReport* report = nullptr,
                            const std::vector<double>& baseFourier = {},
                            const heading::FieldRefinement& baseField = {});

  [[nodiscard]] bool empty() const { return net_.parameterCount() == 0; }
  [[nodiscard]] double correctionDeg(const HeadingInput& in) const;
  [[nodiscard]] std::vector<double> correctionDeg(const std::vector<HeadingInput>& in) const;
  [[nodiscard]] const Mlp& network() const { return net_; }
  [[nodiscard]] std::vector<std::string> inputNames() const;
  /// Coefficients of the first-stage Fourier series (empty: the network alone).
  [[nodiscard]] const std::vector<double>& baseFourier() const { return base_; }
  /// The first stage's field refinement (empty: none).
  [[nodiscard]] const heading::FieldRefinement& baseField() const { return baseField_; }

  [[nodiscard]] nlohmann::json toJson() const;
  /// Throws std::invalid_argument naming what is missing or inconsistent.
  [[nodiscard]] static HeadingModel fromJson(const nlohmann::json& j);
  /// Layout: input_mean[n], input_std[n], output_scale, the network parameters in Mlp order, then
  /// the first-stage Fourier coefficients (none without a first stage), then the 13 numbers of
  /// the field refinement (none without one).
  [[nodiscard]] DeviceArray toDeviceArray() const;

 private:
  [[nodiscard]] Eigen::VectorXd features(const HeadingInput& in) const;
  [[nodiscard]] Eigen::MatrixXd featureMatrix(const std::vector<HeadingInput>& in) const;
  [[nodiscard]] Eigen::MatrixXd targets(const std::vector<double>& deg) const;
  [[nodiscard]] double baseDeg(const HeadingInput& in) const;
  [[nodiscard]] bool hasFirstStage() const { return !base_.empty() || !baseField_.empty(); }
  void zeroOutputLayer();  ///< network output 0: the model is its first stage alone
  [[nodiscard]] double networkDeg(const Eigen::MatrixXd& y, long column) const;

  bool useTilt_ = true;
  bool useField_ = false;
  CorrectionOutput output_ = CorrectionOutput::kAngle;
  Eigen::VectorXd mean_, std_;          ///< standardisation of the raw features
  double outputScale_ = 1.0;            ///< deg per network output unit (angle output)
  std::vector<double> base_;            ///< first-stage Fourier series; empty: none
  heading::FieldRefinement baseField_;  ///< first-stage field refinement; empty: none
  Mlp net_;
};

}  // namespace magcal::neural
