#pragma once
// Light axes for the 3-D view: the outline of a box, each axis labelled with its two end values on
// one edge, and a title with the unit in the middle of that edge. vtkCubeAxesActor, used before,
// rebuilt about a hundred label actors (twelve axes) whenever its bounds moved: 40-70 ms of the
// GUI thread per rebuild under software OpenGL (bench_view BM_GrowingCloudFrames, 17 Dec 2026),
// a visible hitch while the cloud grows. Moving this box re-sets nine short strings.
// VTK types stay in box_axes.cpp.
#include <memory>
#include <string>

#include "ui/axes_grid.h"

class vtkRenderer;

namespace magcal::ui {

class BoxAxes {
 public:
  explicit BoxAxes(vtkRenderer* renderer);
  ~BoxAxes();
  BoxAxes(const BoxAxes&) = delete;
  BoxAxes& operator=(const BoxAxes&) = delete;

  /// Moves the box and its labels; nothing is rebuilt when `bounds` did not change.
  void setBounds(const Bounds& bounds);
  void setUnit(const std::string& unit);
  /// Labels the edges at the box corner lowest on screen in `renderer`'s current view; call before
  /// each render (cheap: the labels move only when that corner changes).
  void followCamera(vtkRenderer* renderer);

 private:
  void placeLabels();
  struct Internals;
  std::unique_ptr<Internals> d_;
};

}  // namespace magcal::ui
