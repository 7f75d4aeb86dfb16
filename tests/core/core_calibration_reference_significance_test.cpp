// The held-out significance route to the reference model (model_choice.h,
// kFoldGainSignificance) on simulated held-out seeds (401-440, used by no constant): a factory-
// calibrated sensor whose remaining error is a hard iron and a small axis-scale mismatch, with a
// realistic model error no ellipsoid represents (a smooth l = 3 harmonic of the field's
// magnitude, 0.6 uT peak, 0.31 uT RMS: the BROAD clean trials' residuals are 1.04-1.15x their
// white noise, i.e. 0.23-0.43x of it, 0.2-0.3 uT, from model error). The route must not pull in
// richer models where they do not help: with a sphere truth the automatic choice stays as good
// as the sphere itself; with a small scale mismatch (held-out gain of diag near the 1 % margin)
// it is no worse than the sphere.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "core/calibration/fit.h"
#include "core/simulation/calibration_scenario.h"

namespace magcal {
namespace {

constexpr double kField = 50.0, kDip = 60.0, kNoise = 0.5, kModelErrorPeak = 0.6;

struct Data {
  std::vector<Eigen::Vector3d> mag;
  ErrorModel model;
};

Data simulateFactoryCalibrated(unsigned seed, double scaleMismatch) {
  sim::ScenarioOptions so;
  so.seed = seed;
  so.noise = kNoise;
  const sim::SimulatedData attitudes = sim::simulate(so);
  Data d;
  d.model.hardIronField = Eigen::Vector3d(1.5, -0.8, 2.0);
  d.model.scale = Eigen::Vector3d(1.0 + scaleMismatch, 1.0 - scaleMismatch, 1.0);
  const double dip = kDip * M_PI / 180;
  const Eigen::Vector3d ned(kField * std::cos(dip), 0, kField * std::sin(dip));
  std::mt19937 rng(seed * 7919u + 1);
  std::normal_distribution<double> noise(0.0, kNoise);
  for (const auto& q : attitudes.bodyToNed) {
    const Eigen::Vector3d body = q.conjugate() * ned;
    const Eigen::Vector3d u = body.normalized();
    // Model error: |B| varies smoothly with direction as an l = 3 harmonic (xyz peaks at 0.19).
    const double bend = kModelErrorPeak / 0.19 * u.x() * u.y() * u.z();
    const Eigen::Vector3d field = body + bend * u;
    d.mag.push_back(d.model.forward(field) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  return d;
}

struct Tally {
  double autoSq = 0, sphereSq = 0;
  int fired = 0, seeds = 0;
};

Tally run(double scaleMismatch) {
  Tally t;
  for (unsigned seed = 401; seed <= 440; ++seed) {
    const Data d = simulateFactoryCalibrated(seed, scaleMismatch);
    FitOptions o;
    const FitResult a = fitCalibration(d.mag, o);
    o.model = FitModel::Sphere;
    const FitResult s = fitCalibration(d.mag, o);
    const double ea = sim::headingErrorRmsDeg(a.calibration, d.model, kField, kDip);
    const double es = sim::headingErrorRmsDeg(s.calibration, d.model, kField, kDip);
    // The reference came by the significance route when its held-out gain over the sphere row
    // is below the 1 % margin.
    double sphereHeld = 0, refHeld = 0;
    for (const auto& c : a.candidates) {
      if (c.model == FitModel::Sphere && !c.gyroscopePrior) sphereHeld = c.heldOutRms;
      if (c.note.find("reference") != std::string::npos) refHeld = c.heldOutRms;
    }
    const bool fired = refHeld > 0 && refHeld < sphereHeld && refHeld > 0.99 * sphereHeld;
    t.fired += fired;
    t.autoSq += ea * ea;
    t.sphereSq += es * es;
    ++t.seeds;
  }
  std::printf(
      "scale mismatch %.1f %%: auto %.3f deg, sphere %.3f deg RMS over %d seeds; "
      "significance route taken on %d\n",
      100 * scaleMismatch, std::sqrt(t.autoSq / t.seeds), std::sqrt(t.sphereSq / t.seeds), t.seeds,
      t.fired);
  return t;
}

TEST(ReferenceSignificance, SphereTruthWithModelErrorKeepsTheSpheresAccuracy) {
  const Tally t = run(0.0);
  EXPECT_LE(std::sqrt(t.autoSq / t.seeds), 1.10 * std::sqrt(t.sphereSq / t.seeds));
  EXPECT_LE(t.fired, t.seeds / 5);
}

TEST(ReferenceSignificance, SmallScaleMismatchIsNotWorseThanTheSphere) {
  for (double mismatch : {0.001, 0.002, 0.003, 0.006}) {
    const Tally t = run(mismatch);
    EXPECT_LE(std::sqrt(t.autoSq / t.seeds), 1.02 * std::sqrt(t.sphereSq / t.seeds)) << mismatch;
  }
}

}  // namespace
}  // namespace magcal
