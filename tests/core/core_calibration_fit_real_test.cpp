// Fits of real recordings (tests/data): heading against the optical reference of BROAD, the
// CK-Explorer ellipsoid, the never-turned-over x-io Fusion log. Heading error is measured by
// core_calibration_heading_reference.h (1 s block means, one constant offset removed).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cstdio>
#include <numeric>

#include "core/calibration/algebraic_fit.h"
#include "core/calibration/fit.h"
#include "tests/core/core_calibration_heading_reference.h"

namespace magcal {
namespace {

using testing::headingErrorAgainstReferenceDeg;

const std::string kData = MAGCAL_TEST_DATA_DIR;

bool hasWarning(const FitResult& r, const std::string& word) {
  for (const auto& w : r.verdict.warnings)
    if (w.find(word) != std::string::npos) return true;
  return false;
}

const std::string kTrial32 = kData + "/broad/32_disturbed_attached_magnet_1cm_28p57Hz.csv";

std::vector<Eigen::Vector3d> gyroscopeOf(const std::string& path) {
  return testing::vectors(testing::readCsv(path), "gyr_x", "gyr_y", "gyr_z");
}

/// The samples `use` selects, with gyroscope and time stamps for FitOptions.
struct Selection {
  std::vector<Eigen::Vector3d> mag, gyro;
  std::vector<double> time;
  [[nodiscard]] FitOptions withGyro(FitOptions o = {}) const {
    o.gyroscope = gyro;
    o.time = time;
    return o;
  }
};

template <typename Select>
Selection select(const testing::ReferencedRecording& rec, const std::vector<Eigen::Vector3d>& gyro,
                 Select use) {
  Selection s;
  for (std::size_t i = 0; i < rec.mag.size(); ++i)
    if (use(i)) {
      s.mag.push_back(rec.mag[i]);
      s.gyro.push_back(gyro[i]);
      s.time.push_back(rec.time[i]);
    }
  return s;
}

TEST(FitReal, BroadTrial01AutoDoesNotMakeHeadingWorse) {
  const auto rec = testing::readBroad(kData + "/broad/01_undisturbed_slow_rotation_A_28p57Hz.csv");
  const auto movement = [&](std::size_t i) { return static_cast<bool>(rec.movement[i]); };
  const double raw = headingErrorAgainstReferenceDeg(rec, Calibration{}, movement);
  const FitResult r = fitCalibration(rec.mag);
  const double fitted = headingErrorAgainstReferenceDeg(rec, r.calibration, movement);
  FitOptions full;
  full.model = FitModel::Full;
  const FitResult f = fitCalibration(rec.mag, full);
  Calibration upper = f.calibration;
  upper.softIron = f.physical.upperTriangular;
  const double symmetric = headingErrorAgainstReferenceDeg(rec, f.calibration, movement);
  const double triangular = headingErrorAgainstReferenceDeg(rec, upper, movement);
  std::printf(
      "BROAD 01: raw %.3f deg, auto (%s) %.3f deg; full applied symmetric %.3f, "
      "upper-triangular %.3f\n",
      raw, toString(r.model).c_str(), fitted, symmetric, triangular);
  EXPECT_NEAR(raw, 1.93, 0.1);  // the figure of the notes: the helper measures the same thing
  EXPECT_LE(fitted, raw);
  EXPECT_LT(symmetric, triangular);  // applying the rotated (triangular) form biases heading
  EXPECT_TRUE(r.verdict.pass) << r.report();
}

TEST(FitReal, BroadTrial32HardIronSegmentRecoversTheMagnet) {
  const auto rec =
      testing::readBroad(kData + "/broad/32_disturbed_attached_magnet_1cm_28p57Hz.csv");
  const auto segment = [&](std::size_t i) { return rec.time[i] >= 40 && rec.time[i] <= 89; };
  const auto control = [&](std::size_t i) { return rec.time[i] >= 101 && rec.time[i] <= 125; };
  std::vector<Eigen::Vector3d> samples;
  for (std::size_t i = 0; i < rec.mag.size(); ++i)
    if (segment(i)) samples.push_back(rec.mag[i]);
  const FitResult r = fitCalibration(samples);
  const double reference = headingErrorAgainstReferenceDeg(rec, Calibration{}, control);
  const double raw = headingErrorAgainstReferenceDeg(rec, Calibration{}, segment);
  const double fitted = headingErrorAgainstReferenceDeg(rec, r.calibration, segment);
  FitOptions full;
  full.model = FitModel::Full;
  const double fullFit =
      headingErrorAgainstReferenceDeg(rec, fitCalibration(samples, full).calibration, segment);
  std::printf(
      "BROAD 32: control %.3f deg, segment raw %.2f, auto (%s) %.3f (%.3fx), forced full "
      "%.3f (%.3fx); centre (%.2f, %.2f, %.2f)\n",
      reference, raw, toString(r.model).c_str(), fitted, fitted / reference, fullFit,
      fullFit / reference, r.calibration.hardIron.x(), r.calibration.hardIron.y(),
      r.calibration.hardIron.z());
  EXPECT_LT((r.calibration.hardIron - Eigen::Vector3d(-7.2, -1.0, 58.0)).norm(), 0.5);
  EXPECT_NEAR(r.calibration.fieldStrength, 44.5, 1.0);
  EXPECT_LT(fitted, 1.15 * reference);  // MotionCal 1.08x, plain sphere 1.15x in the notes
  EXPECT_LT(fitted, fullFit);           // model selection refuses the unsupported full fit
  EXPECT_NE(r.model, FitModel::Full);
}

TEST(FitReal, BroadTrial32GyroscopeCentreMeetsTheGoal) {
  const auto rec = testing::readBroad(kTrial32);
  const auto control = [&](std::size_t i) { return rec.time[i] >= 101 && rec.time[i] <= 125; };
  const auto segment = [&](std::size_t i) { return rec.time[i] >= 40 && rec.time[i] <= 89; };
  const Selection s = select(rec, gyroscopeOf(kTrial32), segment);
  const FitResult r = fitCalibration(s.mag, s.withGyro());
  const double reference = headingErrorAgainstReferenceDeg(rec, Calibration{}, control);
  const double fitted = headingErrorAgainstReferenceDeg(rec, r.calibration, segment);
  std::printf("BROAD 32 with gyroscope: auto (%s) %.3f deg (%.3fx), centre (%.2f, %.2f, %.2f)\n",
              toString(r.model).c_str(), fitted, fitted / reference, r.calibration.hardIron.x(),
              r.calibration.hardIron.y(), r.calibration.hardIron.z());
  for (const auto& w : r.verdict.warnings) std::printf("  %s\n", w.c_str());
  // Goal 1.05x. The floor: the best constant hard iron, found against the optical reference
  // itself (DISABLED_BroadTrial32Floor), gives 1.006x at (-6.49, -1.25, 58.22).
  EXPECT_LT(fitted, 1.05 * reference);
  EXPECT_LT((r.calibration.hardIron - Eigen::Vector3d(-6.49, -1.25, 58.22)).norm(), 0.5);
  EXPECT_LT((r.calibration.hardIron - Eigen::Vector3d(-7.2, -1.0, 58.0)).norm(), 1.0);
  EXPECT_TRUE(hasWarning(r, "gyroscope")) << r.report();
  EXPECT_TRUE(r.verdict.pass) << r.report();
}

TEST(FitReal, BroadTrials01And04GyroscopeCentreDoesNotMakeHeadingWorse) {
  for (const std::string name : {"01_undisturbed_slow_rotation_A_28p57Hz.csv",
                                 "04_undisturbed_slow_rotation_with_breaks_A_28p57Hz.csv"}) {
    const std::string path = kData + "/broad/" + name;
    const auto rec = testing::readBroad(path);
    const auto movement = [&](std::size_t i) { return static_cast<bool>(rec.movement[i]); };
    const Selection all = select(rec, gyroscopeOf(path), [](std::size_t) { return true; });
    const double raw = headingErrorAgainstReferenceDeg(rec, Calibration{}, movement);
    const double without =
        headingErrorAgainstReferenceDeg(rec, fitCalibration(all.mag).calibration, movement);
    const FitResult r = fitCalibration(all.mag, all.withGyro());
    const double with = headingErrorAgainstReferenceDeg(rec, r.calibration, movement);
    std::printf("BROAD %.2s: raw %.3f deg, auto %.3f, auto with gyroscope (%s) %.3f\n",
                name.c_str(), raw, without, toString(r.model).c_str(), with);
    EXPECT_LE(with, raw) << name;
    EXPECT_LE(with, without * 1.01) << name;
    EXPECT_TRUE(r.verdict.pass) << r.report();
  }
}

// Diagnostic, not part of ctest (--gtest_also_run_disabled_tests): where the BROAD 32 gap to
// 1.05x comes from (segment edges, robust option, the 10-element eigen fit, W = I centre).
TEST(FitReal, DISABLED_BroadTrial32Variants) {
  const auto rec =
      testing::readBroad(kData + "/broad/32_disturbed_attached_magnet_1cm_28p57Hz.csv");
  const auto control = [&](std::size_t i) { return rec.time[i] >= 101 && rec.time[i] <= 125; };
  const double reference = headingErrorAgainstReferenceDeg(rec, Calibration{}, control);
  const auto segment = [&](std::size_t i) { return rec.time[i] >= 40 && rec.time[i] <= 89; };
  for (const double trim : {0.0, 2.0, 5.0}) {
    std::vector<Eigen::Vector3d> samples;
    for (std::size_t i = 0; i < rec.mag.size(); ++i)
      if (rec.time[i] >= 40 + trim && rec.time[i] <= 89 - trim) samples.push_back(rec.mag[i]);
    for (const auto model : {FitModel::Sphere, FitModel::Diagonal, FitModel::Full})
      for (const bool robust : {false, true}) {
        FitOptions o;
        o.model = model;
        o.robust = robust;
        const FitResult r = fitCalibration(samples, o);
        const double h = headingErrorAgainstReferenceDeg(rec, r.calibration, segment);
        std::printf("trim %.0f s %s%s: %.3f (%.3fx) centre (%.2f, %.2f, %.2f) R %.2f\n", trim,
                    toString(model).c_str(), robust ? " robust" : "", h, h / reference,
                    r.calibration.hardIron.x(), r.calibration.hardIron.y(),
                    r.calibration.hardIron.z(), r.calibration.fieldStrength);
      }
    if (const auto e = motionCal10Eig(samples)) {
      Calibration c;
      c.hardIron = e->hardIron;
      c.softIron = e->softIron;
      c.fieldStrength = e->fieldStrength;
      const double h = headingErrorAgainstReferenceDeg(rec, c, segment);
      std::printf("trim %.0f s MotionCal 10-eig: %.3f (%.3fx)\n", trim, h, h / reference);
    }
  }
}

// Nelder-Mead minimum of f from x0 with initial steps `step` (restarted until it stops
// improving): the oracle below needs no derivatives of the block-mean metric.
template <typename F>
Eigen::VectorXd nelderMead(F f, Eigen::VectorXd x0, const Eigen::VectorXd& step) {
  const long n = x0.size();
  double previous = HUGE_VAL;
  for (int restart = 0; restart < 6; ++restart) {
    std::vector<Eigen::VectorXd> x(static_cast<std::size_t>(n + 1), x0);
    std::vector<double> v(static_cast<std::size_t>(n + 1));
    for (long i = 0; i < n; ++i) x[static_cast<std::size_t>(i + 1)](i) += step(i);
    for (std::size_t i = 0; i < x.size(); ++i) v[i] = f(x[i]);
    for (int it = 0; it < 200 * n; ++it) {
      std::vector<std::size_t> order(x.size());
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](auto a, auto b) { return v[a] < v[b]; });
      const std::size_t best = order.front(), worst = order.back(),
                        second = order[order.size() - 2];
      Eigen::VectorXd centroid = Eigen::VectorXd::Zero(n);
      for (std::size_t i = 0; i < x.size(); ++i)
        if (i != worst) centroid += x[i] / static_cast<double>(n);
      const Eigen::VectorXd r = centroid + (centroid - x[worst]);
      const double fr = f(r);
      if (fr < v[best]) {
        const Eigen::VectorXd e = centroid + 2 * (centroid - x[worst]);
        const double fe = f(e);
        x[worst] = fe < fr ? e : r;
        v[worst] = std::min(fe, fr);
      } else if (fr < v[second]) {
        x[worst] = r;
        v[worst] = fr;
      } else {
        const Eigen::VectorXd c = centroid + 0.5 * (x[worst] - centroid);
        const double fc = f(c);
        if (fc < v[worst]) {
          x[worst] = c;
          v[worst] = fc;
        } else {
          for (std::size_t i = 0; i < x.size(); ++i)
            if (i != best) {
              x[i] = x[best] + 0.5 * (x[i] - x[best]);
              v[i] = f(x[i]);
            }
        }
      }
    }
    const auto best = std::min_element(v.begin(), v.end()) - v.begin();
    x0 = x[static_cast<std::size_t>(best)];
    if (previous - v[static_cast<std::size_t>(best)] < 1e-7) break;
    previous = v[static_cast<std::size_t>(best)];
  }
  return x0;
}

// Calibration of the oracle's parameters: b, then (shape 1) diag scale pinned at trace 3,
// (2) symmetric cross terms, (3) an antisymmetric (rotation) part: any linear correction.
Calibration oracleCalibration(const Eigen::VectorXd& p, int shape) {
  Calibration c;
  c.hardIron = p.head<3>();
  if (shape >= 1) c.softIron.diagonal() << 1 + p(3), 1 + p(4), 1 - p(3) - p(4);
  if (shape >= 2) {
    c.softIron(0, 1) = c.softIron(1, 0) = p(5);
    c.softIron(0, 2) = c.softIron(2, 0) = p(6);
    c.softIron(1, 2) = c.softIron(2, 1) = p(7);
  }
  if (shape >= 3) {
    Eigen::Matrix3d a;
    a << 0, -p(10), p(9), p(10), 0, -p(8), -p(9), p(8), 0;
    c.softIron += a;
  }
  return c;
}

template <typename Select>
Calibration oracle(const testing::ReferencedRecording& rec, Select use, int shape,
                   const Eigen::Vector3d& start) {
  const long n = shape == 0 ? 3 : shape == 1 ? 5 : shape == 2 ? 8 : 11;
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n), step = Eigen::VectorXd::Constant(n, 0.02);
  x0.head<3>() = start;
  step.head<3>().setConstant(0.5);
  const auto f = [&](const Eigen::VectorXd& p) {
    return headingErrorAgainstReferenceDeg(rec, oracleCalibration(p, shape), use);
  };
  return oracleCalibration(nelderMead(f, x0, step), shape);
}

// Diagnostic, not part of ctest (--gtest_also_run_disabled_tests): the floor of BROAD 32's
// hard-iron segment. An oracle minimises the metric itself over a constant correction, against
// the optical reference; the control segment gets an oracle with the same freedom; split halves
// show how much of the oracle's gain is fitted noise; restricting both segments to slow samples
// shows whether motion, not the fit, limits the ratio.
TEST(FitReal, DISABLED_BroadTrial32Floor) {
  const auto rec = testing::readBroad(kTrial32);
  const auto gyro = gyroscopeOf(kTrial32);
  const auto control = [&](std::size_t i) { return rec.time[i] >= 101 && rec.time[i] <= 125; };
  const auto segment = [&](std::size_t i) { return rec.time[i] >= 40 && rec.time[i] <= 89; };
  const double reference = headingErrorAgainstReferenceDeg(rec, Calibration{}, control);
  const Selection s = select(rec, gyro, segment);
  const FitResult plain = fitCalibration(s.mag);
  const FitResult withGyro = fitCalibration(s.mag, s.withGyro());
  std::printf("control raw %.3f deg; auto %.3fx, auto with gyroscope %.3fx\n", reference,
              headingErrorAgainstReferenceDeg(rec, plain.calibration, segment) / reference,
              headingErrorAgainstReferenceDeg(rec, withGyro.calibration, segment) / reference);
  const char* names[] = {"hard iron only", "+ diag", "+ symmetric full", "+ rotation (any W)"};
  Calibration oracleB;
  for (int shape = 0; shape < 4; ++shape) {
    const Calibration o = oracle(rec, segment, shape, plain.calibration.hardIron);
    const Calibration oc = oracle(rec, control, shape, Eigen::Vector3d::Zero());
    if (shape == 0) oracleB = o;
    const double h = headingErrorAgainstReferenceDeg(rec, o, segment);
    const double hc = headingErrorAgainstReferenceDeg(rec, oc, control);
    std::printf(
        "oracle %-18s: %.3f deg = %.3fx the raw control; control's own oracle %.3f, ratio of "
        "oracles %.3f; b (%.2f, %.2f, %.2f)\n",
        names[shape], h, h / reference, hc, h / hc, o.hardIron.x(), o.hardIron.y(), o.hardIron.z());
  }
  // Split halves: b from one half's oracle applied to the other half.
  const auto first = [&](std::size_t i) { return segment(i) && rec.time[i] < 64.5; };
  const auto second = [&](std::size_t i) { return segment(i) && rec.time[i] >= 64.5; };
  const Calibration o1 = oracle(rec, first, 0, plain.calibration.hardIron);
  const Calibration o2 = oracle(rec, second, 0, plain.calibration.hardIron);
  const double a = headingErrorAgainstReferenceDeg(rec, o2, first);
  const double b = headingErrorAgainstReferenceDeg(rec, o1, second);
  const auto halves = [&](const Calibration& c1, const Calibration& c2) {
    const double h1 = headingErrorAgainstReferenceDeg(rec, c1, first);
    const double h2 = headingErrorAgainstReferenceDeg(rec, c2, second);
    return std::sqrt(0.5 * (h1 * h1 + h2 * h2)) / reference;
  };
  std::printf(
      "halves 40-64.5 / 64.5-89 s: oracle b in-sample %.3fx, each half with the other half's "
      "oracle b %.3fx (%.3f / %.3f deg); auto %.3fx, with gyroscope %.3fx\n",
      halves(o1, o2), std::sqrt(0.5 * (a * a + b * b)) / reference, a, b,
      halves(plain.calibration, plain.calibration),
      halves(withGyro.calibration, withGyro.calibration));
  // Same motion: both segments restricted to samples below a rotation rate.
  for (const double limit : {90.0, 120.0, 150.0, 200.0, 1e9}) {
    const auto slow = [&](std::size_t i) { return gyro[i].norm() * 180 / M_PI < limit; };
    const auto segmentSlow = [&](std::size_t i) { return segment(i) && slow(i); };
    const auto controlSlow = [&](std::size_t i) { return control(i) && slow(i); };
    const double c = headingErrorAgainstReferenceDeg(rec, Calibration{}, controlSlow);
    std::printf(
        "rate < %4.0f deg/s: control %.3f deg; auto %.3fx, with gyroscope %.3fx, oracle b "
        "%.3fx\n",
        limit, c, headingErrorAgainstReferenceDeg(rec, plain.calibration, segmentSlow) / c,
        headingErrorAgainstReferenceDeg(rec, withGyro.calibration, segmentSlow) / c,
        headingErrorAgainstReferenceDeg(rec, oracleB, segmentSlow) / c);
  }
  std::vector<double> rs, rc;
  for (std::size_t i = 0; i < rec.time.size(); ++i)
    if (segment(i) || control(i)) (segment(i) ? rs : rc).push_back(gyro[i].norm() * 180 / M_PI);
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  std::printf("median rate: segment %.0f deg/s, control %.0f deg/s\n", median(rs), median(rc));
}

// Joint kinematic estimate: u = G (m - b) turns with the gyroscope, u(t2) = Phi u(t1), i.e.
// G m2 - Phi G m1 - (I - Phi) c = 0 with c = G b, linear in (G, c) with trace G = 3. G is a
// general 3x3 matrix, so it includes the rotation from the magnetometer's to the gyroscope's
// frame that an ellipsoid cannot see. Lag grid in tenths of a sample, span 4 samples.
Calibration jointKinematic(const Selection& s, double dt) {
  const auto gyroAt = [&](double x) {
    const auto k = std::min<std::size_t>(static_cast<std::size_t>(std::max(0.0, std::floor(x))),
                                         s.gyro.size() - 2);
    const double f = x - static_cast<double>(k);
    return Eigen::Vector3d((1 - f) * s.gyro[k] + f * s.gyro[k + 1]);
  };
  const int span = 4;
  Calibration best;
  double bestCost = HUGE_VAL;
  for (double lag = -1.0; lag <= 1.0; lag += 0.1) {
    Eigen::Matrix<double, 11, 11> h = Eigen::Matrix<double, 11, 11>::Zero();
    Eigen::Matrix<double, 11, 1> g = Eigen::Matrix<double, 11, 1>::Zero();
    double c0 = 0;
    for (std::size_t i = 0; i + span < s.mag.size(); ++i) {
      Eigen::Matrix3d phi = Eigen::Matrix3d::Identity();
      for (int k = 0; k < 2 * span; ++k) {
        const Eigen::Vector3d w = gyroAt(static_cast<double>(i) + lag + (k + 0.5) / 2);
        if (w.norm() > 0) phi = Eigen::AngleAxisd(-w.norm() * dt / 2, w.normalized()) * phi;
      }
      const Eigen::Vector3d &m1 = s.mag[i], &m2 = s.mag[i + span];
      const auto col = [&](int r, int c) {
        Eigen::Vector3d v = -phi.col(r) * m1(c);
        v(r) += m2(c);
        return v;
      };
      Eigen::Matrix<double, 3, 11> a;
      int q = 0;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          if (r == 2 && c == 2) continue;
          a.col(q++) = col(r, c) - ((r == c) ? col(2, 2) : Eigen::Vector3d::Zero());
        }
      a.rightCols<3>() = -(Eigen::Matrix3d::Identity() - phi);
      const Eigen::Vector3d a0 = 3 * col(2, 2);
      h += a.transpose() * a;
      g += a.transpose() * a0;
      c0 += a0.squaredNorm();
    }
    const Eigen::Matrix<double, 11, 1> x = -h.ldlt().solve(g);
    const double cost = c0 + 2 * g.dot(x) + x.dot(h * x);
    if (cost >= bestCost) continue;
    bestCost = cost;
    int q = 0;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        if (r != 2 || c != 2) best.softIron(r, c) = x(q++);
    best.softIron(2, 2) = 3 - best.softIron(0, 0) - best.softIron(1, 1);
    best.hardIron = best.softIron.inverse() * x.tail<3>();
  }
  return best;
}

// Diagnostic, not part of ctest: what the gyroscope could add beyond the centre. The applied
// calibration of this project is the symmetric W (no rotation); the joint kinematic G also
// turns the magnetometer into the gyroscope's (here: the optical reference's) frame.
TEST(FitReal, DISABLED_GyroscopeJointKinematicShape) {
  for (const std::string name : {"32_disturbed_attached_magnet_1cm_28p57Hz.csv",
                                 "01_undisturbed_slow_rotation_A_28p57Hz.csv",
                                 "04_undisturbed_slow_rotation_with_breaks_A_28p57Hz.csv"}) {
    const std::string path = kData + "/broad/" + name;
    const auto rec = testing::readBroad(path);
    const bool trial32 = name[0] == '3';
    const auto use = [&](std::size_t i) {
      return trial32 ? rec.time[i] >= 40 && rec.time[i] <= 89 : true;
    };
    const auto judge = [&](std::size_t i) {
      return trial32 ? use(i) : static_cast<bool>(rec.movement[i]);
    };
    const Selection s = select(rec, gyroscopeOf(path), use);
    const Calibration joint = jointKinematic(s, rec.time[1] - rec.time[0]);
    Calibration centreOnly;
    centreOnly.hardIron = joint.hardIron;
    const double fitted = headingErrorAgainstReferenceDeg(
        rec, fitCalibration(s.mag, s.withGyro()).calibration, judge);
    const Eigen::AngleAxisd turn(Eigen::Quaterniond(
        Eigen::JacobiSVD<Eigen::Matrix3d>(joint.softIron, Eigen::ComputeFullU | Eigen::ComputeFullV)
            .matrixU() *
        Eigen::JacobiSVD<Eigen::Matrix3d>(joint.softIron, Eigen::ComputeFullU | Eigen::ComputeFullV)
            .matrixV()
            .transpose()));
    std::printf(
        "BROAD %.2s: auto with gyroscope %.3f deg; joint kinematic b (%.2f, %.2f, %.2f) with W = I "
        "%.3f, with its G %.3f (G's rotation %.2f deg)\n",
        name.c_str(), fitted, joint.hardIron.x(), joint.hardIron.y(), joint.hardIron.z(),
        headingErrorAgainstReferenceDeg(rec, centreOnly, judge),
        headingErrorAgainstReferenceDeg(rec, joint, judge), turn.angle() * 180 / M_PI);
  }
}

TEST(FitReal, CkExplorerEllipsoidAxisRatio) {
  const auto t = testing::readCsv(kData + "/ck-explorer/acc_mag_log.csv");
  FitOptions o;
  o.unit = "G";
  const FitResult r = fitCalibration(testing::vectors(t, "mx", "my", "mz"), o);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(r.calibration.softIron);
  const double ratio = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
  std::printf("CK-Explorer: model %s, axis ratio %.4f, R %.4f G, residual %.2f %%\n",
              toString(r.model).c_str(), ratio, r.calibration.fieldStrength, r.residualRmsPercent);
  EXPECT_EQ(r.model, FitModel::Full);
  EXPECT_NEAR(ratio, 1.09, 0.02);
  EXPECT_TRUE(r.verdict.pass) << r.report();
  EXPECT_LT(r.magnitudeSpreadAfter, 0.1 * r.magnitudeSpreadBefore);
}

TEST(FitReal, XioFusionNeverTurnedOverDrawsACoverageWarning) {
  const auto t = testing::readCsv(kData + "/xio-fusion/sensor_data.csv");
  const FitResult r = fitCalibration(
      testing::vectors(t, "Magnetometer X (uT)", "Magnetometer Y (uT)", "Magnetometer Z (uT)"));
  std::printf("x-io Fusion: model %s, coverage %.0f %%, gaps %.1f %%\n", toString(r.model).c_str(),
              100 * r.coverage.fraction, r.coverage.gapsPercent);
  bool coverage = hasWarning(r, "coverage");
  for (const auto& reason : r.verdict.reasons) coverage |= reason.find("coverage") == 0;
  EXPECT_TRUE(coverage) << r.report();  // a warning, or (inliers only: 16 %) a reason
  EXPECT_TRUE(hasWarning(r, "narrow tilt")) << r.report();
  // The ellipsoid is not supported by a cap of directions; the sphere's heading sigma (2.6 deg)
  // is larger than its change from the raw readings, so the data cannot show it is better.
  EXPECT_TRUE(r.model == FitModel::Sphere || r.model == FitModel::Keep) << r.report();
  EXPECT_FALSE(r.verdict.pass);  // heading not determined (predicted error above 2 deg)
}

}  // namespace
}  // namespace magcal
