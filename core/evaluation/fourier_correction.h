#pragma once
// Linear baselines for heading correction: the classic compass deviation table
// d(h) = A + B sin h + C cos h + D sin 2h + E cos 2h (order 2, five coefficients) and higher-order
// Fourier series in the magnetic heading h. Fitted by least squares to the wrapped difference
// reference - magnetic heading; corrected heading = h + d(h).
#include <nlohmann/json.hpp>
#include <vector>

namespace magcal::evaluation {

class FourierCorrection {
 public:
  FourierCorrection() = default;
  /// Fits an order-`order` series (1 + 2 order coefficients); `ridge` regularises the harmonics
  /// (not the constant) so sparse heading coverage cannot make them explode. Throws
  /// std::invalid_argument when there are fewer samples than coefficients.
  static FourierCorrection fit(const std::vector<double>& magneticHeadingDeg,
                               const std::vector<double>& correctionDeg, int order,
                               double ridge = 0.0);
  /// The five-coefficient deviation table (order 2, no regularisation).
  static FourierCorrection deviationTable(const std::vector<double>& magneticHeadingDeg,
                                          const std::vector<double>& correctionDeg) {
    return fit(magneticHeadingDeg, correctionDeg, 2);
  }

  [[nodiscard]] int order() const { return order_; }
  /// A, then (B_k sin k h, C_k cos k h) for k = 1..order: for order 2 that is A, B, C, D, E.
  [[nodiscard]] const std::vector<double>& coefficients() const { return coef_; }
  [[nodiscard]] double correctionDeg(double magneticHeadingDeg) const;

  [[nodiscard]] nlohmann::json toJson() const;
  /// Throws std::invalid_argument when "order" or "coefficients" is missing or inconsistent.
  [[nodiscard]] static FourierCorrection fromJson(const nlohmann::json& j);

 private:
  int order_ = 0;
  std::vector<double> coef_{0.0};
};

}  // namespace magcal::evaluation
