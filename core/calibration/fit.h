#pragma once
// Fitting a magnetometer calibration: calibrated = W (raw - b) on a sphere of radius R.
// fitCalibration() runs the chosen model (or picks one by cross-validation), refines it by a
// geometric maximum-likelihood fit, and returns the calibration with its uncertainty, quality
// figures and a verdict with reasons. Throws magcal::InputError for unusable input (too few
// samples, NaN/inf, all identical or collinear) and std::runtime_error("cancelled") when
// options.cancelled() returns true.
#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/calibration/coverage.h"

namespace magcal {

/// "sphere", "diag", "full", "auto"; "keep": the current calibration kept (a result, or a request
/// to only judge the current calibration on these samples).
enum class FitModel { Sphere, Diagonal, Full, Auto, Keep };

std::string toString(FitModel model);
/// Accepts "sphere", "diag" (or "diagonal"), "full", "auto", "keep"; throws std::invalid_argument
/// otherwise.
FitModel fitModelFromString(const std::string& text);

struct FitOptions {
  FitModel model = FitModel::Auto;
  /// Cauchy M-estimator (IRLS) against transients and outliers: true always (`--robust`), false
  /// never (`--no-robust`), unset (default) when the residuals show heavy tails (robust_screen.h).
  std::optional<bool> robust;
  std::optional<double> expectedFieldStrength;  ///< |B| from the world magnetic model, input units
  std::optional<double> expectedDipDeg;  ///< inclination from WMM: heading prediction, dip check
  /// Optional, one per sample: dip consistency check, and on narrow tilt the joint dip fit.
  std::vector<Eigen::Vector3d> accelerometer;
  /// Optional, one per sample (rad/s, sensor frame) with `time` (s): hard iron from rotation
  /// (gyro_hard_iron.h) as the centre prior, independent of coverage and shape.
  std::vector<Eigen::Vector3d> gyroscope;
  std::vector<double> time;
  /// Optional: the continuous stream the samples were picked from (the wizard keeps spaced
  /// samples only), for the gyroscope heading check of the model choice (gyro_heading.h); its
  /// four columns one per stream sample, time in s. Unset: the samples' own columns.
  struct MotionStream {
    std::vector<Eigen::Vector3d> mag, gyroscope, accelerometer;
    std::vector<double> time;
  };
  std::optional<MotionStream> motionStream;
  /// The calibration the device applies now (the "keep" candidate); unset: the samples are raw
  /// readings of an uncorrected sensor (identity, R = mean |m|).
  std::optional<Calibration> current;
  unsigned seed = 1;                ///< cross-validation folds
  std::function<bool()> cancelled;  ///< optional, polled in long loops
  std::string unit = "uT";          ///< unit of the samples ("uT", "mG", "G", "counts", ...)
};

/// 1-sigma uncertainties from the fit covariance.
struct ParameterUncertainty {
  Eigen::Vector3d hardIron = Eigen::Vector3d::Zero();
  Eigen::Matrix3d softIron = Eigen::Matrix3d::Zero();  ///< per element of the symmetric W
  double fieldStrength = 0.0;
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();
  ///< of (b, W11, W22, W33, W12, W13, W23) as far as the model has them; unused rows zero
};

/// The paper's instrument-only model K = C_k C_d (upper triangular) from the same ellipsoid.
struct PhysicalParameters {
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< kx, ky, kz (relative, overall scale pinned)
  double alphaDeg = 0.0, betaDeg = 0.0, gammaDeg = 0.0;  ///< non-orthogonality
  Eigen::Matrix3d upperTriangular =
      Eigen::Matrix3d::Identity();  ///< correction U: calibrated = U (raw - b)
  Eigen::Matrix3d rotationToSymmetric = Eigen::Matrix3d::Identity();  ///< Q with U = Q W
  Eigen::Vector3d scaleSigma = Eigen::Vector3d::Zero();
  double alphaSigmaDeg = 0.0, betaSigmaDeg = 0.0, gammaSigmaDeg = 0.0;
};

/// Joint fit with the accelerometer's constant dip (narrow tilt with accelerometer data). The
/// applied calibration stays the symmetric W; Q turns it into the accelerometer frame.
struct AccelerometerAlignment {
  bool used = false;
  Eigen::Matrix3d rotation =
      Eigen::Matrix3d::Identity();  ///< Q: accelerometer-frame field = Q W (m - b)
  Eigen::Vector3d rotationDeg = Eigen::Vector3d::Zero();       ///< rotation vector of Q
  Eigen::Vector3d rotationSigmaDeg = Eigen::Vector3d::Zero();  ///< 1-sigma per component
  double dipDeg = 0.0;  ///< atan(|d| / H), the constant angle between field and horizontal
  double dipSigmaDeg = 0.0;
  double verticalComponent = 0.0;  ///< d = n.c, input units (sign: accelerometer convention)
  double gravity = 0.0;            ///< median |a|, accelerometer units
  std::size_t downweighted = 0;    ///< samples down-weighted (dynamic acceleration, robust)
  double verticalSigma = 0.0, horizontalSigma = 0.0;  ///< residual noise of r_v, r_h found
  /// Correlation time of r_v, r_h in samples (1: independent); the covariance counts that many
  /// consecutive samples as one.
  double verticalCorrelation = 1.0, horizontalCorrelation = 1.0;
};

struct Verdict {
  bool pass = false;
  /// One line: "PASS", "FAIL", or "PASS: no recalibration needed (keep the current calibration)".
  std::string summary;
  std::vector<std::string> reasons;   ///< why it failed (empty when pass)
  std::vector<std::string> warnings;  ///< things to know even when it passes
};

struct ModelCandidate {
  FitModel model = FitModel::Sphere;
  double heldOutRms = 0.0;  ///< cross-validated residual, input units
  double trainRms = 0.0;
  bool chosen = false;
  std::string note;
  bool gyroscopePrior = false;    ///< centre prior from the gyroscope (gyro_centre.h)
  double headingChangeDeg = 0.0;  ///< RMS level-heading change against the current calibration
  double headingSigmaDeg = 0.0;   ///< noise + coverage 1-sigma of its heading (model_choice.h)
  double headingBiasDeg = 0.0;    ///< model error: its heading bias against the reference model
  double expectedHeadingErrorDeg = 0.0;  ///< sqrt(sigma^2 + bias^2): what the choice minimises
  /// With gyroscope and accelerometer (gyro_heading.h): the RMS pair residual (deg) and the
  /// paired t against the residual rule's choice (> 0: more consistent; 0 for that choice).
  std::optional<double> gyroHeadingRmsDeg = std::nullopt, gyroHeadingT = std::nullopt;
};

/// The parts of the predicted heading error (deg, 1 sigma, RMS over level headings).
struct HeadingUncertainty {
  double noiseDeg = 0.0;     ///< from the fit covariance
  double coverageDeg = 0.0;  ///< jackknife over the direction-region folds
  double modelDeg = 0.0;     ///< bias of the chosen model against the reference model
  double totalDeg = 0.0;     ///< root sum of squares = FitResult::predictedHeadingErrorDeg
};

/// A run of consecutive rejected samples (gaps up to 10 samples merged).
struct RejectedRange {
  double begin = 0.0, end = 0.0;  ///< time stamps (s), or sample numbers (1-based) without time
  std::size_t samples = 0;
};

/// Samples the robust fit rejected (further than 5 robust sigmas off the sphere).
struct RejectionSummary {
  bool robust = false;      ///< the Cauchy M-estimator was used
  std::string robustWhy;    ///< asked, or the heavy tails found
  double tailFraction = 0;  ///< outliers in the first (algebraic) fit's residuals
  std::size_t count = 0;
  double fraction = 0.0;
  /// Rejected fraction that warns / fails (stored with the calibration). The limits are meant
  /// as 5 % / 20 % of disturbed samples; disturbances that leave |B| unchanged cannot be seen,
  /// and on simulated gross outliers (30 uT, random direction) 85-90 % of the disturbed samples
  /// are rejected (5 %: 4.5 % over 20 seeds, 25 %: 21.2 % over 6), so the fail limit is 0.875 x 20
  /// %.
  double warnAbove = 0.05;
  double failAbove = 0.175;
  bool rangesInSeconds = false;
  std::vector<RejectedRange> ranges;  ///< longest first
};

struct FitResult {
  Calibration calibration;
  FitModel model = FitModel::Sphere;   ///< the model chosen
  double residualRms = 0.0;            ///< | |W(m-b)| - R | RMS, input units, overall scale pinned
  double residualRmsPercent = 0.0;     ///< of R
  double magnitudeSpreadBefore = 0.0;  ///< std(|m|) raw
  double magnitudeSpreadAfter = 0.0;   ///< std(|W(m-b)|)
  ParameterUncertainty uncertainty;
  PhysicalParameters physical;
  double predictedHeadingErrorDeg = 0.0;  ///< 1-sigma heading error: noise, coverage and model
  HeadingUncertainty heading;
  CoverageReport coverage{};
  std::vector<ModelCandidate> candidates;
  Verdict verdict;
  int iterations = 0;
  std::string terminationReason;
  std::size_t sampleCount = 0;
  std::size_t outliersDownweighted = 0;  ///< robust fit: samples with weight < 0.5
  RejectionSummary rejection;
  AccelerometerAlignment accelerometerAlignment;

  /// Readable multi-line summary (CLI, GUI and PDF print the same text).
  [[nodiscard]] std::string report() const;
};

FitResult fitCalibration(const std::vector<Eigen::Vector3d>& samples,
                         const FitOptions& options = {});

}  // namespace magcal
