#pragma once
// Where the 3-D view's cube axes end. vtkCubeAxesActor rebuilds its ticks, labels and grid lines
// (new text actors, then a garbage collection) whenever its bounds change: with the cloud's exact
// bounds that was every frame while the cloud grew, 30-39 ms of the GUI thread per frame under
// software OpenGL (perf record of ui_live_soak_test, 17 Dec 2026). Snapped outward to a 1-2-5
// grid, the bounds change only when the cloud crosses a grid line or the grid's step changes.
// Plain C++ (no VTK, no Qt) so it is tested directly.
#include <array>

namespace magcal::ui {

using Bounds = std::array<double, 6>;  ///< xmin, xmax, ymin, ymax, zmin, zmax (VTK's order)

/// The smallest 1, 2 or 5 x 10^k not below `value` (> 0).
[[nodiscard]] double niceStepAtLeast(double value);

/// `visible` widened outward to multiples of a nice step of about a tenth of its largest span.
/// Empty or non-finite bounds come back unchanged.
[[nodiscard]] Bounds snappedAxesBounds(const Bounds& visible);

}  // namespace magcal::ui
