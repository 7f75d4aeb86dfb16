// Qt side of PointCloudView: hosts the VTK scene (point_cloud_view_scene.h) in a
// QVTKOpenGLStereoWidget and coalesces updates into at most one render per 33 ms frame,
// rendering at once after an idle frame (or on its owner's frame clock).
//
// QVTKOpenGLStereoWidget, not QVTKOpenGLNativeWidget: the native widget is a QOpenGLWidget, and
// a QOpenGLWidget makes Qt compose its whole top-level window through OpenGL at every repaint of
// any widget in it. In the live dashboard (charts at 10-20 Hz, counters) each such composition
// took 15-90 ms of wall time under Xvfb + llvmpipe with 2-5 ms of CPU, the rest waiting; with the
// stereo widget the scene renders into its own native child window (a QOpenGLWindow) and the
// rest of the window repaints as plain raster (ui_live_soak_test: those events fell from ~20 a
// second over 15 ms to none, RSS -24 MiB).
#include <QVTKOpenGLNativeWidget.h>
#include <QVTKOpenGLStereoWidget.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>
#include <algorithm>

#include "ui/point_cloud_view.h"
#include "ui/point_cloud_view_scene.h"

namespace magcal::ui {

void prepareOpenGlFormat() {
  // No multisampling: see PointCloudScene::attach.
  QSurfaceFormat format = QVTKOpenGLNativeWidget::defaultFormat();
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

struct PointCloudView::Internals {
  QVTKOpenGLStereoWidget* widget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  PointCloudScene scene;
  vtkNew<vtkAxesActor> triad;
  vtkNew<vtkOrientationMarkerWidget> marker;
  std::vector<Eigen::Vector3d> pending;  // raw samples not yet handed to the scene
  QString unit = QStringLiteral("uT");
  bool dirty = false;
  bool externalClock = false;          // the owner calls renderPending(); no timer of our own
  QTimer timer;                        // single shot: the next render, at most one per kFrameMs
  QElapsedTimer lastRender;            // invalid until the first frame
  static constexpr int kFrameMs = 33;  // at most ~30 renders per second

  // Marks the scene changed and arms the next render: at once when the view has been idle for a
  // frame (a new sample then shows after one render, not after a whole timer period), otherwise
  // when the frame period since the last render is over, so bursts still coalesce.
  void scheduleRender() {
    dirty = true;
    if (externalClock || timer.isActive()) return;
    const qint64 since = lastRender.isValid() ? lastRender.elapsed() : kFrameMs;
    timer.start(static_cast<int>(std::max<qint64>(0, kFrameMs - since)));
  }
};

PointCloudView::PointCloudView(QWidget* parent)
    : QWidget(parent), d_(std::make_unique<Internals>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  d_->widget = new QVTKOpenGLStereoWidget(this);
  d_->widget->setRenderWindow(d_->window);
  layout->addWidget(d_->widget);
  d_->scene.attach(d_->window);

  vtkNew<vtkInteractorStyleTrackballCamera> style;
  d_->window->GetInteractor()->SetInteractorStyle(style);
  d_->marker->SetOrientationMarker(d_->triad);
  d_->marker->SetInteractor(d_->window->GetInteractor());
  d_->marker->SetViewport(0.0, 0.0, 0.18, 0.18);
  d_->marker->SetEnabled(1);
  d_->marker->InteractiveOff();

  d_->timer.setSingleShot(true);
  connect(&d_->timer, &QTimer::timeout, this, [this] { flush(); });
}

PointCloudView::~PointCloudView() = default;

void PointCloudView::appendRaw(const Eigen::Vector3d& raw) {
  d_->pending.push_back(raw);
  d_->scheduleRender();
}

void PointCloudView::setRaw(const std::vector<Eigen::Vector3d>& raw) {
  clear();
  d_->pending = raw;
}

void PointCloudView::clear() {
  d_->pending.clear();
  d_->scene.clear();
  d_->scheduleRender();
}

void PointCloudView::setCalibration(const std::optional<Calibration>& calibration) {
  d_->scene.setCalibration(calibration);
  d_->scheduleRender();
}

void PointCloudView::setCoverage(const std::array<int, 100>& regionCounts, double radius,
                                 const Eigen::Vector3d& centre) {
  d_->scene.setCoverage(regionCounts, radius, centre);
  d_->scheduleRender();
}

void PointCloudView::setCurrent(const std::optional<Eigen::Vector3d>& raw) {
  d_->scene.setCurrent(raw);
  d_->scheduleRender();
}

void PointCloudView::setUnit(const QString& unit) {
  d_->unit = unit;
  d_->scene.setUnit(unit.toStdString());
  d_->scheduleRender();
}

void PointCloudView::setWireframe(bool wireframe) {
  d_->scene.setWireframe(wireframe);
  d_->scheduleRender();
}

void PointCloudView::setShowCalibrated(bool show) {
  d_->scene.setShowCalibrated(show);
  d_->scheduleRender();
}

void PointCloudView::resetView() {
  d_->scene.resetCamera();
  d_->scheduleRender();
  flush();
}

std::size_t PointCloudView::pointCount() const {
  return d_->scene.pointCount() + d_->pending.size();
}

std::size_t PointCloudView::drawnPointCount() const { return d_->scene.drawnPointCount(); }

void PointCloudView::setExternalFrameClock(bool external) {
  d_->externalClock = external;
  if (external) d_->timer.stop();
}

void PointCloudView::renderPending() { flush(); }

void PointCloudView::flush() {
  if (!d_->pending.empty()) {
    d_->scene.appendRaw(d_->pending.data(), d_->pending.size());
    d_->pending.clear();
  }
  if (!d_->dirty) return;
  if (!isVisible()) {  // hidden (another page or tab): look again later, render once shown
    if (!d_->externalClock && !d_->timer.isActive()) d_->timer.start(100);
    return;
  }
  d_->dirty = false;
  d_->scene.prepareFrame();
  d_->window->Render();
  d_->lastRender.restart();
}

QImage PointCloudView::renderImage() {
  d_->scheduleRender();
  flush();
  return d_->widget->grabFramebuffer();
}

double PointCloudView::measureRenderSeconds(int frames) {
  QElapsedTimer clock;
  clock.start();
  for (int i = 0; i < frames; ++i) {
    d_->scene.renderer()->GetActiveCamera()->Azimuth(2.0);
    d_->window->Render();
  }
  // Render() may only queue work; grabbing waits for the GPU to finish the frames.
  (void)d_->widget->grabFramebuffer();
  return clock.elapsed() / 1000.0 / std::max(1, frames);
}

}  // namespace magcal::ui
