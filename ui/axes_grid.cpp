// Cube-axes bounds on a 1-2-5 grid (see axes_grid.h).
#include "ui/axes_grid.h"

#include <algorithm>
#include <cmath>

namespace magcal::ui {

namespace {
// About ten grid cells across the cloud's largest span. On the 1-2-5 ladder the step is 1 to 2.5
// times span/10, so the axes reach at most a quarter span past the cloud on each side (the camera,
// fitted to the cloud, still shows them), while a cloud growing from nothing to a full sphere
// moves them only a few dozen times, all in its first seconds (SnappedAxesBounds test).
constexpr double kAxisDivisions = 10.0;
// A bound already on the grid stays there: the axes' own bounds are part of what the renderer
// reports as visible, so x / step must not round up a whole step by floating-point error.
constexpr double kOnGridTolerance = 1e-9;
}  // namespace

double niceStepAtLeast(double value) {
  const double decade = std::pow(10.0, std::floor(std::log10(value)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * decade >= value * (1 - 1e-12)) return m * decade;
  return 10 * decade;
}

Bounds snappedAxesBounds(const Bounds& visible) {
  for (double b : visible)
    if (!std::isfinite(b)) return visible;
  const double span =
      std::max({visible[1] - visible[0], visible[3] - visible[2], visible[5] - visible[4]});
  if (!(span > 0)) return visible;
  const double step = niceStepAtLeast(span / kAxisDivisions);
  Bounds out;
  for (int axis = 0; axis < 3; ++axis) {
    out[2 * axis] = std::floor(visible[2 * axis] / step + kOnGridTolerance) * step;
    out[2 * axis + 1] = std::ceil(visible[2 * axis + 1] / step - kOnGridTolerance) * step;
    if (out[2 * axis + 1] <= out[2 * axis]) out[2 * axis + 1] = out[2 * axis] + step;
  }
  return out;
}

}  // namespace magcal::ui
