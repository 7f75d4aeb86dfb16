#include "core/neural/mlp.h"

#include <cmath>
#include <random>
#include <stdexcept>

namespace magcal::neural {

std::string toString(Activation a) {
  switch (a) {
    case Activation::kTanh:
      return "tanh";
    case Activation::kSigmoid:
      return "sigmoid";
    case Activation::kRelu:
      return "relu";
    case Activation::kLinear:
      return "linear";
  }
  return "linear";
}

Activation parseActivation(const std::string& name) {
  for (Activation a :
       {Activation::kTanh, Activation::kSigmoid, Activation::kRelu, Activation::kLinear})
    if (toString(a) == name) return a;
  throw std::invalid_argument("unknown activation '" + name + "'");
}

Mlp::Mlp(std::vector<int> sizes, std::vector<Activation> activations, std::uint64_t seed)
    : sizes_(std::move(sizes)), activations_(std::move(activations)) {
  if (sizes_.size() < 2)
    throw std::invalid_argument("an MLP needs at least input and output sizes");
  if (activations_.size() != sizes_.size() - 1)
    throw std::invalid_argument("an MLP needs one activation per layer");
  for (int s : sizes_)
    if (s <= 0) throw std::invalid_argument("MLP layer sizes must be positive");
  params_.resize(offset(int(sizes_.size()) - 1));
  std::mt19937_64 rng(seed);
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    const int in = sizes_[l], out = sizes_[l + 1];
    const double limit = std::sqrt(6.0 / (in + out));
    std::uniform_real_distribution<double> u(-limit, limit);
    const int o = offset(int(l));
    for (int i = 0; i < in * out; ++i) params_[o + i] = u(rng);
    for (int i = 0; i < out; ++i) params_[o + in * out + i] = 0.0;
  }
}

int Mlp::offset(int layer) const {
  int o = 0;
  for (int l = 0; l < layer; ++l) o += sizes_[l + 1] * (sizes_[l] + 1);
  return o;
}

void Mlp::setParameters(const Eigen::VectorXd& p) {
  if (p.size() != params_.size()) throw std::invalid_argument("parameter count mismatch");
  params_ = p;
}

Eigen::VectorXd Mlp::weightMask() const {
  Eigen::VectorXd m = Eigen::VectorXd::Zero(params_.size());
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l)
    m.segment(offset(int(l)), sizes_[l] * sizes_[l + 1]).setOnes();
  return m;
}

Mlp::Forward Mlp::run(const Eigen::MatrixXd& x, bool withDerivatives) const {
  if (x.rows() != inputs()) throw std::invalid_argument("MLP input size mismatch");
  Forward f;
  f.a.push_back(x);
  for (std::size_t l = 0; l + 1 < sizes_.size(); ++l) {
    const int in = sizes_[l], out = sizes_[l + 1], o = offset(int(l));
    // Row-major [out][in] in the flat vector: map as the transpose of a column-major [in][out].
    Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> w(
        params_.data() + o, out, in);
    Eigen::Map<const Eigen::VectorXd> b(params_.data() + o + in * out, out);
    Eigen::MatrixXd z = w * f.a.back();
    z.colwise() += b;
    Eigen::MatrixXd d;
    switch (activations_[l]) {
      case Activation::kTanh:
        z = z.array().tanh();
        if (withDerivatives) d = 1.0 - z.array().square();
        break;
      case Activation::kSigmoid:
        z = 1.0 / (1.0 + (-z.array()).exp());
        if (withDerivatives) d = z.array() * (1.0 - z.array());
        break;
      case Activation::kRelu:
        if (withDerivatives) d = (z.array() > 0).cast<double>();
        z = z.array().max(0.0);
        break;
      case Activation::kLinear:
        if (withDerivatives) d = Eigen::MatrixXd::Ones(z.rows(), z.cols());
        break;
    }
    f.a.push_back(std::move(z));
    if (withDerivatives) f.da.push_back(std::move(d));
  }
  return f;
}

Eigen::MatrixXd Mlp::forward(const Eigen::MatrixXd& x) const { return run(x, false).a.back(); }

void Mlp::jacobian(const Eigen::MatrixXd& x, Eigen::MatrixXd& y, Eigen::MatrixXd& jac) const {
  const Forward f = run(x, true);
  y = f.a.back();
  const long n = x.cols();
  const int layers = int(sizes_.size()) - 1;
  jac.resize(n * outputs(), params_.size());
  for (int k = 0; k < outputs(); ++k) {
    // delta = d y_k / d z_l for every sample, from the output layer back.
    // Rows of output k in a column of the Jacobian: k, k + outputs, k + 2 outputs, ...
    auto column = [&](int c) {
      return Eigen::Map<Eigen::VectorXd, 0, Eigen::InnerStride<>>(
          jac.data() + long(c) * jac.rows() + k, n, Eigen::InnerStride<>(outputs()));
    };
    Eigen::MatrixXd delta = Eigen::MatrixXd::Zero(sizes_.back(), n);
    delta.row(k) = f.da[layers - 1].row(k);
    for (int l = layers - 1; l >= 0; --l) {
      const int in = sizes_[l], out = sizes_[l + 1], o = offset(l);
      for (int i = 0; i < out; ++i) {
        for (int j = 0; j < in; ++j)
          column(o + i * in + j) = (f.a[l].row(j).array() * delta.row(i).array()).transpose();
        column(o + in * out + i) = delta.row(i).transpose();
      }
      if (l > 0) {
        Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> w(
            params_.data() + o, out, in);
        delta = ((w.transpose() * delta).array() * f.da[l - 1].array()).matrix();
      }
    }
  }
}

double Mlp::gradient(const Eigen::MatrixXd& x, const Eigen::MatrixXd& target,
                     Eigen::VectorXd& grad) const {
  const Forward f = run(x, true);
  const Eigen::MatrixXd e = f.a.back() - target;
  grad.setZero(params_.size());
  const int layers = int(sizes_.size()) - 1;
  Eigen::MatrixXd delta = (e.array() * f.da[layers - 1].array()).matrix();
  for (int l = layers - 1; l >= 0; --l) {
    const int in = sizes_[l], out = sizes_[l + 1], o = offset(l);
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> gw(
        grad.data() + o, out, in);
    gw = delta * f.a[l].transpose();
    grad.segment(o + in * out, out) = delta.rowwise().sum();
    if (l > 0) {
      Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> w(
          params_.data() + o, out, in);
      delta = ((w.transpose() * delta).array() * f.da[l - 1].array()).matrix();
    }
  }
  return 0.5 * e.squaredNorm();
}

nlohmann::json Mlp::toJson() const {
  nlohmann::json j;
  j["sizes"] = sizes_;
  std::vector<std::string> acts;
  for (Activation a : activations_) acts.push_back(toString(a));
  j["activations"] = acts;
  j["parameters"] = std::vector<double>(params_.data(), params_.data() + params_.size());
  j["parameter_order"] = "per layer: weights row-major [out][in], then bias [out]";
  return j;
}

namespace {

// Bounds on a network read from a file, far above what the trainers make (hidden {10} by default,
// a few layers of tens of units): a layer size of 1e9 must be refused before anything is allocated.
constexpr int kMaxLayerUnits = 4096;
constexpr std::size_t kMaxLayers = 64;

std::vector<int> layerSizes(const nlohmann::json& sizes) {
  if (!sizes.is_array() || sizes.size() > kMaxLayers + 1)
    throw std::invalid_argument("network: 'sizes' must be an array of at most " +
                                std::to_string(kMaxLayers + 1) + " layer sizes");
  std::vector<int> out;
  for (const auto& s : sizes) {
    // Checked as a double first: converting 1e300 to int is undefined behaviour.
    const double d = s.is_number() ? s.get<double>() : 0.0;
    if (!(d >= 1 && d <= kMaxLayerUnits) || d != std::floor(d))
      throw std::invalid_argument("network: layer sizes must be whole numbers from 1 to " +
                                  std::to_string(kMaxLayerUnits));
    out.push_back(static_cast<int>(d));
  }
  return out;
}

}  // namespace

Mlp Mlp::fromJson(const nlohmann::json& j) {
  for (const char* key : {"sizes", "activations", "parameters"})
    if (!j.contains(key))
      throw std::invalid_argument(std::string("network: missing '") + key + "'");
  const std::vector<int> sizes = layerSizes(j.at("sizes"));
  std::vector<Activation> acts;
  if (!j.at("activations").is_array())
    throw std::invalid_argument("network: 'activations' must be an array of names");
  for (const auto& a : j.at("activations")) acts.push_back(parseActivation(a.get<std::string>()));
  const auto p = j.at("parameters").get<std::vector<double>>();
  // The layout is checked against the file's parameters before the network is allocated.
  long long needed = 0;
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l)
    needed += static_cast<long long>(sizes[l + 1]) * (sizes[l] + 1);
  if (static_cast<long long>(p.size()) != needed)
    throw std::invalid_argument("network: " + std::to_string(p.size()) +
                                " parameters, layout needs " + std::to_string(needed));
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!std::isfinite(p[i]))
      throw std::invalid_argument("network: parameter " + std::to_string(i) + " is not finite");
  Mlp m(sizes, acts, 0);
  m.params_ = Eigen::Map<const Eigen::VectorXd>(p.data(), long(p.size()));
  return m;
}

}  // namespace magcal::neural
