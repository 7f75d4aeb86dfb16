#include "core/neural/heading_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/heading/angles.h"

namespace magcal::neural {
namespace {
using heading::kDegPerRad;
using heading::kRadPerDeg;
}  // namespace

std::vector<std::string> HeadingModel::inputNames() const {
  std::vector<std::string> names{"sin_heading", "cos_heading"};
  if (useTilt_) names.insert(names.end(), {"roll", "pitch"});
  if (useField_) names.insert(names.end(), {"field_x", "field_y", "field_z"});
  return names;
}

Eigen::VectorXd HeadingModel::features(const HeadingInput& in) const {
  Eigen::VectorXd f(inputNames().size());
  const double h = in.magneticHeadingDeg * kRadPerDeg;
  int k = 0;
  f[k++] = std::sin(h);
  f[k++] = std::cos(h);
  if (useTilt_) f[k++] = in.rollRad, f[k++] = in.pitchRad;
  if (useField_) f.segment<3>(k) = in.field, k += 3;
  if (mean_.size() == f.size()) f = (f - mean_).cwiseQuotient(std_);
  return f;
}

Eigen::MatrixXd HeadingModel::featureMatrix(const std::vector<HeadingInput>& in) const {
  Eigen::MatrixXd x(long(inputNames().size()), long(in.size()));
  for (std::size_t i = 0; i < in.size(); ++i) x.col(long(i)) = features(in[i]);
  return x;
}

Eigen::MatrixXd HeadingModel::targets(const std::vector<double>& deg) const {
  if (output_ == CorrectionOutput::kAngle) {
    Eigen::MatrixXd t(1, long(deg.size()));
    for (std::size_t i = 0; i < deg.size(); ++i) t(0, long(i)) = deg[i] / outputScale_;
    return t;
  }
  Eigen::MatrixXd t(2, long(deg.size()));
  for (std::size_t i = 0; i < deg.size(); ++i)
    t(0, long(i)) = std::sin(deg[i] * kRadPerDeg), t(1, long(i)) = std::cos(deg[i] * kRadPerDeg);
  return t;
}

double HeadingModel::baseDeg(const HeadingInput& in) const {
  const double field = baseField_.correctionDeg(in.field, {in.rollRad, in.pitchRad});
  if (base_.empty()) return field;
  const double h = in.magneticHeadingDeg * kRadPerDeg;
  double s = base_[0] + field;
  for (std::size_t k = 1; 2 * k < base_.size(); ++k)
    s += base_[2 * k - 1] * std::sin(double(k) * h) + base_[2 * k] * std::cos(double(k) * h);
  return s;
}

double HeadingModel::networkDeg(const Eigen::MatrixXd& y, long c) const {
  return output_ == CorrectionOutput::kAngle ? y(0, c) * outputScale_
                                             : std::atan2(y(0, c), y(1, c)) * kDegPerRad;
}

void HeadingModel::zeroOutputLayer() {
  const std::vector<int>& sizes = net_.sizes();
  const long last = long(sizes.back()) * long(sizes[sizes.size() - 2] + 1);  // weights and bias
  Eigen::VectorXd p = net_.parameters();
  p.tail(last).setZero();
  net_.setParameters(p);
}

namespace {

// Mean squared error (deg^2) of corrections against targets.
double meanSquaredDeg(const std::vector<double>& correction, const std::vector<double>& target) {
  double s = 0;
  for (std::size_t i = 0; i < target.size(); ++i) {
    const double e = heading::wrap180(correction[i] - target[i]);
    s += e * e;
  }
  return target.empty() ? 0.0 : s / double(target.size());
}

// One network equal to the mean of `nets` (same sizes, one hidden layer each): their hidden
// units side by side, the output weights divided by their number, the output biases averaged.
Mlp averagedNetwork(const std::vector<Mlp>& nets, const std::vector<Activation>& acts) {
  const int in = nets.front().sizes()[0], hid = nets.front().sizes()[1];
  const int out = nets.front().sizes()[2], k = int(nets.size());
  Mlp merged({in, hid * k, out}, acts, 1);
  Eigen::VectorXd p(merged.parameterCount());
  const long w1 = long(hid) * in, l1 = w1 + hid;  // one network's first layer: weights, bias
  Eigen::Index at = 0;
  for (const Mlp& n : nets) p.segment(at, w1) = n.parameters().head(w1), at += w1;
  for (const Mlp& n : nets) p.segment(at, hid) = n.parameters().segment(w1, hid), at += hid;
  for (int o = 0; o < out; ++o)
    for (const Mlp& n : nets)
      p.segment(at, hid) = n.parameters().segment(l1 + long(o) * hid, hid) / double(k), at += hid;
  for (int o = 0; o < out; ++o) {
    double b = 0;
    for (const Mlp& n : nets) b += n.parameters()[l1 + long(out) * hid + o];
    p[at++] = b / double(k);
  }
  merged.setParameters(p);
  return merged;
}

nlohmann::json fieldRefinementToJson(const heading::FieldRefinement& f) {
  const std::vector<double> p = f.parameters();
  return {{"linear", std::vector<double>(p.begin(), p.begin() + 9)},
          {"offset_uT", std::vector<double>(p.begin() + 9, p.begin() + 12)},
          {"heading_offset_deg", p[12]},
          {"form",
           "field' = (I + linear) field + offset (linear row-major, body FRD); correction "
           "= heading(field', tilt) - heading(field, tilt) + heading_offset_deg"}};
}

heading::FieldRefinement fieldRefinementFromJson(const nlohmann::json& j) {
  for (const char* key : {"linear", "offset_uT", "heading_offset_deg"})
    if (!j.contains(key))
      throw std::invalid_argument(std::string("heading model: base_field is missing '") + key +
                                  "'");
  const auto linear = j.at("linear").get<std::vector<double>>();
  const auto offset = j.at("offset_uT").get<std::vector<double>>();
  if (linear.size() != 9 || offset.size() != 3)
    throw std::invalid_argument("heading model: base_field needs 9 'linear' and 3 'offset_uT'");
  std::vector<double> p = linear;
  p.insert(p.end(), offset.begin(), offset.end());
  p.push_back(j.at("heading_offset_deg").get<double>());
  return heading::FieldRefinement::fromParameters(p);
}

}  // namespace

HeadingModel HeadingModel::train(const std::vector<HeadingInput>& in,
                                 const std::vector<double>& targetDeg,
                                 const std::vector<HeadingInput>& valIn,
                                 const std::vector<double>& valTargetDeg,
                                 const HeadingModelOptions& options, TrainReport* report,
                                 const std::vector<double>& baseFourier,
                                 const heading::FieldRefinement& baseField) {
  if (in.empty() || in.size() != targetDeg.size())
    throw std::invalid_argument("heading model: no training samples or target count mismatch");
  if (!baseFourier.empty() && baseFourier.size() % 2 == 0)
    throw std::invalid_argument("heading model: a Fourier first stage has 1 + 2k coefficients");
  HeadingModel m;
  m.useTilt_ = options.useTilt;
  m.useField_ = options.useField;
  m.output_ = options.output;
  m.base_ = baseFourier;
  m.baseField_ = baseField;
  auto residual = [&m](const std::vector<HeadingInput>& x, const std::vector<double>& t) {
    std::vector<double> r(t.size());
    for (std::size_t i = 0; i < t.size(); ++i) r[i] = heading::wrap180(t[i] - m.baseDeg(x[i]));
    return r;
  };
  const std::vector<double> fitTarget = residual(in, targetDeg);
  const std::vector<double> valTarget = residual(valIn, valTargetDeg);
  // Standardise with training statistics; sin/cos stay as they are (already unit scale).
  const Eigen::MatrixXd raw = m.featureMatrix(in);
  m.mean_ = raw.rowwise().mean();
  m.std_ = ((raw.colwise() - m.mean_).array().square().rowwise().mean()).sqrt();
  m.mean_.head<2>().setZero();
  m.std_.head<2>().setOnes();
  if (m.useTilt_) {
    m.std_[2] = std::max(m.std_[2], options.minTiltScaleRad);
    m.std_[3] = std::max(m.std_[3], options.minTiltScaleRad);
  }
  for (long i = 0; i < m.std_.size(); ++i)
    if (!(m.std_[i] > 1e-9)) m.std_[i] = 1.0;
  double var = 0;
  for (double d : fitTarget) var += d * d;
  m.outputScale_ = std::max(std::sqrt(var / double(fitTarget.size())), 1e-3);

  std::vector<int> sizes{int(m.inputNames().size())};
  sizes.insert(sizes.end(), options.hidden.begin(), options.hidden.end());
  sizes.push_back(m.output_ == CorrectionOutput::kAngle ? 1 : 2);
  std::vector<Activation> acts(options.hidden.size(), options.hiddenActivation);
  acts.push_back(Activation::kLinear);
  const Eigen::MatrixXd x = m.featureMatrix(in), xVal = m.featureMatrix(valIn);
  const Eigen::MatrixXd y = m.targets(fitTarget), yVal = m.targets(valTarget);
  const int members = options.hidden.size() == 1 ? std::max(1, options.ensembleSize) : 1;
  std::vector<Mlp> nets;
  TrainReport r;
  for (int k = 0; k < members; ++k) {
    nets.emplace_back(sizes, acts, options.seed + std::uint64_t(k));
    r = neural::train(nets.back(), x, y, xVal, yVal, options.training);
  }
  m.net_ = members == 1 ? nets.front() : averagedNetwork(nets, acts);
  if (m.hasFirstStage()) {
    // Keep the residual only where it helps on the data that judges it.
    const bool haveVal = !valIn.empty();
    const auto& judgeIn = haveVal ? valIn : in;
    const auto& judgeTarget = haveVal ? valTarget : fitTarget;
    const Eigen::MatrixXd yJudge = m.net_.forward(m.featureMatrix(judgeIn));
    std::vector<double> net(judgeIn.size());
    for (std::size_t i = 0; i < net.size(); ++i) net[i] = m.networkDeg(yJudge, long(i));
    const double withResidual = meanSquaredDeg(net, judgeTarget);
    const double firstStage =
        meanSquaredDeg(std::vector<double>(judgeTarget.size(), 0.0), judgeTarget);
    r.firstStageValidationMseDeg2 = firstStage;
    r.residualValidationMseDeg2 = withResidual;
    const bool residualKept = withResidual < (1.0 - options.minResidualGain) * firstStage;
    if (!residualKept) {
      m.zeroOutputLayer();
      r.stopReason += "; residual dropped (no better than the first stage alone)";
    }
    // And the whole correction only where it beats no correction on that data: a first stage
    // fitted to a recording too short or too narrow to carry over (BROAD's trials, 20-100 s of
    // tumbling) must not make the heading worse than the calibration alone.
    const double none = meanSquaredDeg(std::vector<double>(judgeIn.size(), 0.0),
                                       haveVal ? valTargetDeg : targetDeg);
    r.noneValidationMseDeg2 = none;
    if ((residualKept ? withResidual : firstStage) >= none) {
      m.base_.clear();
      m.baseField_ = {};
      m.zeroOutputLayer();
      r.stopReason += "; correction dropped (no better than none)";
    }
  }
  if (report) *report = r;
  return m;
}

double HeadingModel::correctionDeg(const HeadingInput& in) const {
  return correctionDeg(std::vector<HeadingInput>{in}).front();
}

std::vector<double> HeadingModel::correctionDeg(const std::vector<HeadingInput>& in) const {
  if (empty()) throw std::logic_error("heading model used before training or loading");
  const Eigen::MatrixXd y = net_.forward(featureMatrix(in));
  std::vector<double> out(in.size());
  for (std::size_t i = 0; i < in.size(); ++i) out[i] = baseDeg(in[i]) + networkDeg(y, long(i));
  return out;
}

nlohmann::json HeadingModel::toJson() const {
  nlohmann::json j;
  j["type"] = "bp_mlp_heading_correction";
  j["inputs"] = inputNames();
  j["input_mean"] = std::vector<double>(mean_.data(), mean_.data() + mean_.size());
  j["input_std"] = std::vector<double>(std_.data(), std_.data() + std_.size());
  j["output"] = output_ == CorrectionOutput::kAngle ? "correction_deg" : "correction_sin_cos";
  j["output_scale_deg"] = outputScale_;
  j["network"] = net_.toJson();
  if (!base_.empty()) j["base_fourier"] = base_;
  if (!baseField_.empty()) j["base_field"] = fieldRefinementToJson(baseField_);
  j["corrected_heading"] = std::string("wrap360(magnetic_heading") +
                           (base_.empty() ? "" : " + base_fourier(magnetic_heading)") +
                           (baseField_.empty() ? "" : " + base_field(field, roll, pitch)") +
                           " + correction)";
  return j;
}

HeadingModel HeadingModel::fromJson(const nlohmann::json& j) {
  for (const char* key : {"inputs", "input_mean", "input_std", "output", "network"})
    if (!j.contains(key))
      throw std::invalid_argument(std::string("heading model: missing '") + key + "'");
  HeadingModel m;
  const auto names = j.at("inputs").get<std::vector<std::string>>();
  auto has = [&](const char* n) { return std::find(names.begin(), names.end(), n) != names.end(); };
  m.useTilt_ = has("roll");
  m.useField_ = has("field_x");
  if (m.inputNames() != names) throw std::invalid_argument("heading model: unsupported input list");
  const std::string out = j.at("output").get<std::string>();
  if (out == "correction_deg")
    m.output_ = CorrectionOutput::kAngle;
  else if (out == "correction_sin_cos")
    m.output_ = CorrectionOutput::kSinCos;
  else
    throw std::invalid_argument("heading model: unknown output '" + out + "'");
  const auto mean = j.at("input_mean").get<std::vector<double>>();
  const auto sd = j.at("input_std").get<std::vector<double>>();
  if (mean.size() != names.size() || sd.size() != names.size())
    throw std::invalid_argument("heading model: input_mean/input_std do not match the inputs");
  for (std::size_t i = 0; i < mean.size(); ++i)
    if (!std::isfinite(mean[i]) || !std::isfinite(sd[i]) || !(sd[i] > 0))
      throw std::invalid_argument("heading model: input_mean/input_std must be finite, std > 0");
  m.mean_ = Eigen::Map<const Eigen::VectorXd>(mean.data(), long(mean.size()));
  m.std_ = Eigen::Map<const Eigen::VectorXd>(sd.data(), long(sd.size()));
  m.outputScale_ = j.value("output_scale_deg", 1.0);
  if (!std::isfinite(m.outputScale_))
    throw std::invalid_argument("heading model: output_scale_deg is not finite");
  if (j.contains("base_fourier")) {
    m.base_ = j.at("base_fourier").get<std::vector<double>>();
    if (m.base_.size() % 2 == 0)
      throw std::invalid_argument("heading model: base_fourier needs 1 + 2k coefficients");
  }
  if (j.contains("base_field")) m.baseField_ = fieldRefinementFromJson(j.at("base_field"));
  m.net_ = Mlp::fromJson(j.at("network"));
  if (m.net_.inputs() != int(names.size()) ||
      m.net_.outputs() != (m.output_ == CorrectionOutput::kAngle ? 1 : 2))
    throw std::invalid_argument("heading model: network size does not match inputs/output");
  return m;
}

DeviceArray HeadingModel::toDeviceArray() const {
  DeviceArray d;
  const long n = mean_.size();
  for (long i = 0; i < n; ++i) d.values.push_back(float(mean_[i]));
  for (long i = 0; i < n; ++i) d.values.push_back(float(std_[i]));
  d.values.push_back(float(outputScale_));
  const Eigen::VectorXd& p = net_.parameters();
  for (long i = 0; i < p.size(); ++i) d.values.push_back(float(p[i]));
  nlohmann::json net = net_.toJson();
  net.erase("parameters");
  d.layout = {
      {"dtype", "float32"},
      {"count", d.values.size()},
      {"inputs", inputNames()},
      {"input_mean", {{"offset", 0}, {"count", n}}},
      {"input_std", {{"offset", n}, {"count", n}}},
      {"output_scale_deg", {{"offset", 2 * n}, {"count", 1}}},
      {"network", {{"offset", 2 * n + 1}, {"count", p.size()}, {"shape", net}}},
      {"output", output_ == CorrectionOutput::kAngle ? "correction_deg" : "correction_sin_cos"},
      {"feature", "(raw - input_mean) / input_std; raw = sin h, cos h, roll, pitch (rad), field"}};
  if (!base_.empty()) {
    const long offset = long(d.values.size());
    for (double c : base_) d.values.push_back(float(c));
    d.layout["count"] = d.values.size();
    d.layout["base_fourier"] = {
        {"offset", offset},
        {"count", base_.size()},
        {"form", "A + sum_k B_k sin(k h) + C_k cos(k h); coefficients A, B_1, C_1, ..."}};
    d.layout["corrected_heading"] = "magnetic_heading + base_fourier(h) + network output";
  }
  if (!baseField_.empty()) {
    const long offset = long(d.values.size());
    for (double c : baseField_.parameters()) d.values.push_back(float(c));
    d.layout["count"] = d.values.size();
    d.layout["base_field"] = {
        {"offset", offset},
        {"count", 13},
        {"form",
         "linear[9] row-major, offset_uT[3], heading_offset_deg: field' = (I + linear) "
         "field + offset; adds heading(field', tilt) - heading(field, tilt) + "
         "heading_offset_deg"}};
    d.layout["corrected_heading"] = std::string("magnetic_heading") +
                                    (base_.empty() ? "" : " + base_fourier(h)") +
                                    " + base_field(field, tilt) + network output";
  }
  return d;
}

}  // namespace magcal::neural
