#pragma once
// The 3-D view: raw samples as a point cloud, the fitted ellipsoid, the calibrated samples on their
// sphere, axes in the sample unit, the 100-region coverage sphere and the current sample.
// VTK lives only in point_cloud_view_vtk.cpp (pimpl), so including this header stays cheap.
// New points are buffered and drawn by a 30 Hz timer, so feeding 1 kHz streams costs no renders;
// past 12k points only points in still-empty voxels are drawn (see point_cloud_view_scene.cpp).
#include <Eigen/Core>
#include <QWidget>
#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "core/calibration/calibration.h"

namespace magcal::ui {

/// Must run before QApplication is constructed: VTK needs an OpenGL 3.2 core profile context.
void prepareOpenGlFormat();

class PointCloudView : public QWidget {
  Q_OBJECT
 public:
  explicit PointCloudView(QWidget* parent = nullptr);
  ~PointCloudView() override;

  void appendRaw(const Eigen::Vector3d& raw);  ///< raw sample in `unit`
  void setRaw(const std::vector<Eigen::Vector3d>& raw);
  void clear();
  /// Shows the ellipsoid the calibration maps onto its sphere, and the calibrated points.
  void setCalibration(const std::optional<Calibration>& calibration);
  /// Per-region sample counts (0..99, core coverageRegion order) drawn on a sphere of `radius`
  /// around `centre` (the hard-iron estimate when raw samples are shown, 0 for calibrated ones).
  void setCoverage(const std::array<int, 100>& regionCounts, double radius,
                   const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());
  void setCurrent(const std::optional<Eigen::Vector3d>& raw);
  void setUnit(const QString& unit);
  void setWireframe(bool wireframe);
  void setShowCalibrated(bool show);
  void resetView();

  [[nodiscard]] std::size_t pointCount() const;
  /// Points handed to VTK by the last timer tick: all up to a budget, then one per voxel.
  [[nodiscard]] std::size_t drawnPointCount() const;
  /// Renders now (normally the timer does) and returns the frame; used for screenshots.
  [[nodiscard]] QImage renderImage();
  /// Seconds per frame of the last `frames` synchronous renders (benchmarks the >= 30 fps goal).
  [[nodiscard]] double measureRenderSeconds(int frames);
  /// With `external` on, changes only mark the view for rendering and the owner renders it with
  /// renderPending() on its own frame clock (the live dashboard, so the 3-D view and the charts
  /// land in one window repaint); off (the default), the view renders itself at up to ~30 fps.
  void setExternalFrameClock(bool external);
  /// Hands pending samples to the scene and renders if anything changed and the view is shown.
  void renderPending();

 private:
  void flush();
  struct Internals;
  std::unique_ptr<Internals> d_;
};

}  // namespace magcal::ui
