#pragma once
// Simulated calibration sessions: a known sensor error model, a motion (full tumble, limited tilt,
// planar) and noise, optionally with gross outliers, returning the readings, the accelerometer,
// the attitude and the truth. The CLI `magcal simulate` and the tests use it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"
#include "core/calibration/error_model.h"

namespace magcal::sim {

enum class Scenario { Tumble, Tilt30, Planar };
std::string toString(Scenario scenario);
/// "tumble", "tilt30", "planar"; throws std::invalid_argument otherwise.
Scenario scenarioFromString(const std::string& text);

struct ScenarioOptions {
  Scenario scenario = Scenario::Tumble;
  std::size_t samples = 1000;
  double noise = 0.5;  ///< per-axis white noise, uT
  unsigned seed = 1;
  double fieldStrength = 50.0;      ///< |B|, uT
  double dipDeg = 60.0;             ///< inclination
  double maxTiltDeg = 30.0;         ///< for Tilt30 (the name keeps the default)
  double outlierFraction = 0.0;     ///< share of samples hit by a gross disturbance
  double outlierSize = 30.0;        ///< uT, size of that disturbance (random direction)
  double unitsPerMicrotesla = 1.0;  ///< 10 for mG, e.g. 6.7 for raw counts
  std::string unit = "uT";
  bool randomiseModel = true;  ///< draw the error model from the seed (else defaultModel())
  /// Accelerometer white noise per axis, m/s^2 (a MEMS part at rest: about 0.02). Drawn from its
  /// own generator, so the magnetometer readings do not depend on it.
  double accelNoise = 0.02;
};

/// A typical small-sensor error model in uT: scale within a few %, non-orthogonality about 1 deg,
/// mild soft iron, tens of uT of hard iron, no mounting misalignment (not observable).
ErrorModel defaultModel();
ErrorModel randomModel(unsigned seed);

struct SimulatedData {
  std::vector<Eigen::Vector3d> mag;            ///< readings in the chosen unit
  std::vector<Eigen::Vector3d> accelerometer;  ///< specific force, m/s^2, body frame (z down)
  std::vector<Eigen::Quaterniond> bodyToNed;   ///< attitude
  std::vector<double> headingDeg;              ///< true heading, clockwise from north
  std::vector<bool> outlier;                   ///< which samples were disturbed
  ErrorModel model;                            ///< in the chosen unit
  Calibration truth;                           ///< observable part: symmetric W, b, R = |B|
  ScenarioOptions options;
};

SimulatedData simulate(const ScenarioOptions& options);

/// Heading error due to a calibration: RMS over 360 level headings of the heading computed from
/// `fitted` against that from `truth`, for readings produced by `model` at this dip (deg).
double headingErrorRmsDeg(const Calibration& fitted, const ErrorModel& model, double fieldStrength,
                          double dipDeg);

}  // namespace magcal::sim
