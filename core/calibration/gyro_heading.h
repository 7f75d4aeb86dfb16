#pragma once
// Heading consistency with the gyroscope: a check of a calibration's heading that needs no
// heading reference. For a pair of samples i, j a short lag apart, the calibrated field at i is
// carried to j's body frame by the rotation the gyroscope integrates between them, and its
// angle about the accelerometer's down axis is compared with the field calibrated at j. A
// perfect calibration and gyroscope give zero; a calibration's heading error e adds
// e(j) - e(i). The two fields are nearly parallel, so the accelerometer's own tilt error (motion
// acceleration) cancels in their difference to first order; a constant heading error
// (declination, mounting) cancels too, as in the BROAD metric. The gyroscope's own linear errors
// are removed by regression (per calibration): a bias b and a response error E turn the carried
// field by the integral of R_j^T R(t) (b + E omega(t)) dt, linear in b and E, and that turn
// changes the pair's angle through the field's direction (by tan(dip) for a turn about the
// horizontal field, so the vertical part of the turn alone would not do). So is a latency
// between magnetometer and gyroscope (BROAD: 11-12 ms), which turns each end's field by
// tau omega. Whether the response error is worth its 9 parameters is decided per recording on
// held-out blocks (with a bootstrap calibration): left out always, the simulated keep-or-refit
// family (gyroscope 1 % scale, 0.5 % cross-axis, 1 deg off the magnetometer) kept a worse
// current calibration on 1 of 40 seeds; regressed always, BROAD's optical ranking was matched
// less often (docs/calibration-method.md).
//
// Scores are mean squared pair residuals (deg^2) per time block of kGyroHeadingBlockS, so two
// calibrations are compared paired, block by block, with a t-statistic over blocks (pairs in
// one block share motion and are correlated; blocks are nearly independent).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <iterator>
#include <optional>
#include <vector>

#include "core/calibration/calibration.h"

namespace magcal {

/// Pair lags (s): a ladder, not a chosen value. The shortest keeps the gyroscope's scale and
/// bias errors small (1 % of a 30 deg turn is 0.3 deg); the longest lets slow motion turn far
/// enough that a calibration's one- and two-cycle heading errors change between the two
/// samples.
constexpr double kGyroHeadingLagsS[] = {1.0, 2.0, 4.0};
/// Time block (s) of the paired comparison: several pair lags long, so blocks are nearly
/// independent, and short enough that a 1-3 min recording gives 6-18 of them.
constexpr double kGyroHeadingBlockS = 10.0;
/// A sample interval longer than this many median intervals breaks the integration (a dropped
/// sample or two is integrated through; a pause in the recording is not).
constexpr double kGyroHeadingMaxStepIntervals = 2.5;
/// Fewer pairs or blocks than these: no check.
constexpr std::size_t kGyroHeadingMinPairs = 100;
constexpr std::size_t kGyroHeadingMinBlocks = 4;

/// A gyroscope heading score differs by more than this many standard errors
/// (paired over the time blocks) before it overrules the residual rule: the two-sided 95 %
/// point of a normal, a textbook figure, not fitted.
constexpr double kGyroHeadingSignificance = 2.0;

struct GyroHeadingScore {
  double rmsDeg = 0.0;              ///< RMS pair residual after the bias regression
  std::vector<double> blockMeanSq;  ///< deg^2 per block (same blocks for every calibration)
};

class GyroHeadingCheck {
 public:
  /// The pairs of a recording: needs gyroscope (rad/s), accelerometer and time stamps, one per
  /// sample, in the magnetometer's frame. Samples with (*excluded)[i] take part in no pair.
  /// nullopt when the columns are missing or too few pairs or blocks form. With `bootstrap`,
  /// the gyroscope is first corrected by the errors (bias, response) that this calibration's
  /// pairs show, and integrated again (large biases turn the pairs beyond the linear range).
  static std::optional<GyroHeadingCheck> build(const std::vector<Eigen::Vector3d>& mag,
                                               const std::vector<Eigen::Vector3d>& gyroscope,
                                               const std::vector<Eigen::Vector3d>& accelerometer,
                                               const std::vector<double>& time,
                                               const std::vector<bool>* excluded = nullptr,
                                               const Calibration* bootstrap = nullptr);

  /// The gyroscope's errors (rad/s; response: measured = (I + E) omega + bias) that best
  /// explain a calibration's pair residuals.
  struct GyroErrors {
    Eigen::Vector3d bias = Eigen::Vector3d::Zero();
    Eigen::Matrix3d response = Eigen::Matrix3d::Zero();
  };
  [[nodiscard]] GyroErrors gyroErrors(const Calibration& calibration) const;

  [[nodiscard]] GyroHeadingScore score(const Calibration& calibration) const;
  [[nodiscard]] std::size_t pairs() const { return pairs_.size(); }
  [[nodiscard]] std::size_t blocks() const { return blocks_; }
  /// Whether the gyroscope's response error (9 parameters) is regressed out, not only its bias.
  [[nodiscard]] bool regressesResponse() const { return response_; }

 private:
  struct Pair {
    std::size_t i = 0, j = 0, lag = 0, block = 0;
    Eigen::Quaterniond turn;  ///< body frame at i to body frame at j (applied to vectors at i)
    Eigen::Vector3d down;     ///< unit, body frame at j
    /// Turn error (body frame at j, rad) per unit of gyroscope bias (rad/s) and of response
    /// error (E row-major): integrals of R_j^T R(t) and R_j^T R(t) (omega^T kron I).
    Eigen::Matrix3d biasMap;
    Eigen::Matrix<double, 3, 9> responseMap;
    /// Angular rates at i (turned into j's frame) and at j: a latency tau between magnetometer
    /// and gyroscope turns the field read at a sample by tau omega there.
    Eigen::Vector3d rateI, rateJ;
  };
  static constexpr int kUnknowns = int(std::size(kGyroHeadingLagsS)) + 3 + 9 + 1;
  using Normal = Eigen::Matrix<double, kUnknowns, kUnknowns>;
  using Unknowns = Eigen::Matrix<double, kUnknowns, 1>;
  struct Regression {
    Eigen::VectorXd y;                                      ///< pair residuals, deg
    Eigen::Matrix<double, Eigen::Dynamic, kUnknowns> rows;  ///< one per pair
    Eigen::Matrix<double, kUnknowns, 1>
        x;  ///< per-lag constants, bias, response (row-major), latency
  };
  static std::optional<GyroHeadingCheck> integrate(
      const std::vector<Eigen::Vector3d>& mag, const std::vector<Eigen::Vector3d>& gyroscope,
      const std::vector<Eigen::Vector3d>& accelerometer, const std::vector<double>& time,
      const std::vector<bool>* excluded);
  [[nodiscard]] Regression regress(const Calibration& calibration) const;
  /// Least squares from the normal equations, the response columns held at 0 unless response_.
  [[nodiscard]] Unknowns solve(Normal ata, Unknowns aty) const;
  /// Leave-one-block-out residual of the bootstrap calibration's pairs with and without the
  /// response columns: true when the response lowers it (response_ is left set to true).
  bool responseImprovesHeldOutBlocks(const Calibration& calibration);

  std::vector<Eigen::Vector3d> mag_;
  std::vector<Pair> pairs_;
  std::size_t blocks_ = 0;
  bool response_ = true;  ///< response error in the regression (build decides with a bootstrap)
};

/// Paired t-statistic over blocks of b's score minus a's: > 0 when a is more consistent with
/// the gyroscope than b. 0 when fewer than kGyroHeadingMinBlocks blocks.
[[nodiscard]] double gyroHeadingT(const GyroHeadingScore& a, const GyroHeadingScore& b);

}  // namespace magcal
