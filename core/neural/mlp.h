#pragma once
// A multilayer perceptron trained by back-propagation (the paper's "BP network"): fully connected
// layers, one activation per layer, parameters in one flat vector so trainers see a plain
// least-squares problem. Samples are columns (inputs x N), as Eigen likes them.
//
// Flat parameter order (also the device float array order): for each layer, its weight matrix
// row-major [out][in], then its bias [out].
#include <Eigen/Core>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace magcal::neural {

enum class Activation { kTanh, kSigmoid, kRelu, kLinear };

[[nodiscard]] std::string toString(Activation a);
/// "tanh", "sigmoid", "relu", "linear"; throws std::invalid_argument otherwise.
[[nodiscard]] Activation parseActivation(const std::string& name);

class Mlp {
 public:
  Mlp() = default;
  /// sizes: inputs, hidden..., outputs (at least two entries); one activation per layer
  /// (sizes.size() - 1). Weights start Xavier-uniform from `seed`, biases at zero.
  Mlp(std::vector<int> sizes, std::vector<Activation> activations, std::uint64_t seed);

  [[nodiscard]] int inputs() const { return sizes_.empty() ? 0 : sizes_.front(); }
  [[nodiscard]] int outputs() const { return sizes_.empty() ? 0 : sizes_.back(); }
  [[nodiscard]] const std::vector<int>& sizes() const { return sizes_; }
  [[nodiscard]] const std::vector<Activation>& activations() const { return activations_; }
  [[nodiscard]] int parameterCount() const { return int(params_.size()); }
  [[nodiscard]] const Eigen::VectorXd& parameters() const { return params_; }
  void setParameters(const Eigen::VectorXd& p);
  /// 1 for weights, 0 for biases: weight decay applies to weights only.
  [[nodiscard]] Eigen::VectorXd weightMask() const;

  /// Outputs for inputs x (inputs x N) -> (outputs x N).
  [[nodiscard]] Eigen::MatrixXd forward(const Eigen::MatrixXd& x) const;
  /// Outputs y and the Jacobian of every output with respect to the parameters:
  /// row (s * outputs + k) is d y_k(sample s) / d params.
  void jacobian(const Eigen::MatrixXd& x, Eigen::MatrixXd& y, Eigen::MatrixXd& jac) const;
  /// Gradient of 0.5 * sum of squared errors (y - target) over the batch; returns that sum.
  double gradient(const Eigen::MatrixXd& x, const Eigen::MatrixXd& target,
                  Eigen::VectorXd& grad) const;

  [[nodiscard]] nlohmann::json toJson() const;
  /// Throws std::invalid_argument naming the field that is missing or inconsistent.
  [[nodiscard]] static Mlp fromJson(const nlohmann::json& j);

 private:
  struct Forward {
    std::vector<Eigen::MatrixXd> a;   // a[0] = input, a[l+1] = output of layer l
    std::vector<Eigen::MatrixXd> da;  // derivative of layer l's activation at its input
  };
  Forward run(const Eigen::MatrixXd& x, bool withDerivatives) const;
  [[nodiscard]] int offset(int layer) const;

  std::vector<int> sizes_;
  std::vector<Activation> activations_;
  Eigen::VectorXd params_;
};

}  // namespace magcal::neural
