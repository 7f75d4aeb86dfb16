#pragma once
// The VTK scene behind PointCloudView, without any Qt widget: the raw and calibrated clouds, the
// ellipsoid, the coverage sphere, the current sample and the axes, in one vtkRenderer. Split from
// the widget so bench/bench_view.cpp can render exactly this scene in an offscreen window.
// VTK types are only forward-declared here.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/calibration/calibration.h"

class vtkRenderer;
class vtkRenderWindow;

namespace magcal::ui {

class PointCloudScene {
 public:
  PointCloudScene();
  ~PointCloudScene();
  PointCloudScene(const PointCloudScene&) = delete;
  PointCloudScene& operator=(const PointCloudScene&) = delete;

  /// Adds the renderer to `window` and sets the window up for a cheap, readable frame.
  void attach(vtkRenderWindow* window);
  [[nodiscard]] vtkRenderer* renderer() const;

  void appendRaw(const Eigen::Vector3d* raw, std::size_t count);
  void clear();
  void setCalibration(const std::optional<Calibration>& calibration);
  void setCoverage(const std::array<int, 100>& regionCounts, double radius,
                   const Eigen::Vector3d& centre);
  void setCurrent(const std::optional<Eigen::Vector3d>& raw);
  void setUnit(const std::string& unit);
  void setWireframe(bool wireframe);
  void setShowCalibrated(bool show);
  /// The next prepareFrame() fits the camera to the scene again.
  void resetCamera();

  /// Uploads what changed since the last frame, fits axes (and the camera while the cloud still
  /// grows); call right before Render().
  void prepareFrame();
  /// Samples appended since clear() (the scene keeps a bounded, thinned copy of them).
  [[nodiscard]] std::size_t pointCount() const;
  /// Points of the shown cloud actually drawn: all up to a budget, then one per occupied voxel.
  [[nodiscard]] std::size_t drawnPointCount() const;

 private:
  void halveRawValues();
  struct Internals;
  std::unique_ptr<Internals> d_;
};

}  // namespace magcal::ui
