// VTK scene of the 3-D view (see point_cloud_view_scene.h).
#include "ui/point_cloud_view_scene.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "core/calibration/coverage.h"
#include "ui/axes_grid.h"
#include "ui/box_axes.h"

namespace magcal::ui {

namespace {

// A growing cloud of vertices: points and one vertex cell each, appended in place. Software
// OpenGL spends ~0.6 us per drawn point per frame, so past kBudget points the cloud draws only
// points that land in an empty voxel (1/64 of the cloud's extent): on screen that still reads as
// a dense cloud, and every newly covered region appears at once.
struct Cloud {
  static constexpr vtkIdType kBudget = 12000;
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkPolyData> poly;
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  double voxel = 0;  // 0 while every point is drawn
  std::unordered_set<std::uint64_t> occupied;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(HUGE_VAL), hi = -lo;

  Cloud(double r, double g, double b, float size) {
    points->SetDataTypeToFloat();  // what OpenGL takes: no conversion on upload
    poly->SetPoints(points);
    poly->SetVerts(verts);
    mapper->SetInputData(poly);
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(r, g, b);
    actor->GetProperty()->SetPointSize(size);
    actor->GetProperty()->SetRenderPointsAsSpheres(false);
  }
  std::uint64_t key(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d q = ((p - lo) / voxel).array().floor();
    auto c = [](double v) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(v) & 0x1fffff);
    };
    return c(q.x()) | c(q.y()) << 21 | c(q.z()) << 42;
  }
  void add(const Eigen::Vector3d& p) {
    if (voxel > 0) {
      if (!occupied.insert(key(p)).second) return;
    } else {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    vtkIdType id = points->InsertNextPoint(p.x(), p.y(), p.z());
    verts->InsertNextCell(1, &id);
    grown = true;
    if (voxel == 0 && id + 1 >= kBudget) startThinning();
  }
  void startThinning() {
    voxel = std::max(1e-9, (hi - lo).maxCoeff() / 64.0);
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
      double x[3];
      points->GetPoint(i, x);
      occupied.insert(key(Eigen::Vector3d(x[0], x[1], x[2])));
    }
  }
  void reset() {
    points->Reset();
    verts->Reset();
    voxel = 0;
    occupied.clear();
    lo = Eigen::Vector3d::Constant(HUGE_VAL);
    hi = -lo;
    changed();
  }
  [[nodiscard]] bool thinned() const { return voxel > 0; }
  // The mapper re-uploads the whole cloud when it is modified, so only say so when it grew.
  void changed() {
    points->Modified();
    verts->Modified();
    poly->Modified();
    grown = false;
  }
  void uploadIfGrown() {
    if (grown) changed();
  }
  bool grown = false;
};

// Colour of a coverage region by its count, as MotionCal weighs gaps: empty, one sample, enough.
void regionColour(int count, unsigned char* rgb) {
  if (count == 0) {
    rgb[0] = 214, rgb[1] = 39, rgb[2] = 40;
  } else if (count == 1) {
    rgb[0] = 255, rgb[1] = 191, rgb[2] = 0;
  } else {
    rgb[0] = 44, rgb[1] = 160, rgb[2] = 44;
  }
}

}  // namespace

struct PointCloudScene::Internals {
  vtkNew<vtkRenderer> renderer;
  Cloud raw{0.25, 0.45, 0.85, 3.0f};
  Cloud calibrated{0.1, 0.6, 0.2, 3.0f};
  vtkNew<vtkSphereSource> ellipsoidSource;
  vtkNew<vtkPolyDataMapper> ellipsoidMapper;
  vtkNew<vtkActor> ellipsoid;
  vtkNew<vtkSphereSource> coverageSource;
  vtkNew<vtkPolyDataMapper> coverageMapper;
  vtkNew<vtkActor> coverage;
  vtkNew<vtkSphereSource> currentSource;
  vtkNew<vtkPolyDataMapper> currentMapper;
  vtkNew<vtkActor> current;
  BoxAxes axes{renderer};
  vtkNew<vtkTextActor> unitNote;  // the axes' titles get lost in small views; this does not
  // Kept to recompute the calibrated cloud when the calibration changes. Bounded for long live
  // sessions (an hour at 100 Hz is 360 000 samples): past kMaxRawValues every second value is
  // dropped, so the kept ones still span the whole session at half the density. The calibrated
  // cloud draws at most a few thousand of them anyway (Cloud::kBudget and its voxels).
  static constexpr std::size_t kMaxRawValues = 200000;  // 4.6 MiB of Eigen::Vector3d
  std::vector<Eigen::Vector3d> rawValues;
  std::size_t appended = 0;  // every sample appended since clear(), kept or dropped
  std::optional<Calibration> calibration;
  bool cameraPlaced = false;
  bool cameraOriented = false;  // looking from the default direction once since clear()
  bool showCalibrated = false;  // raw cloud + ellipsoid, or calibrated cloud on its sphere
  Bounds placedBox{};           // the axes' box when the camera was last fitted to it
};

PointCloudScene::PointCloudScene() : d_(std::make_unique<Internals>()) {
  d_->renderer->SetBackground(0.97, 0.97, 0.98);
  d_->renderer->SetBackground2(0.82, 0.86, 0.92);
  d_->renderer->GradientBackgroundOn();

  d_->renderer->AddActor(d_->raw.actor);
  d_->renderer->AddActor(d_->calibrated.actor);
  d_->calibrated.actor->SetVisibility(false);

  d_->ellipsoidSource->SetRadius(1.0);
  d_->ellipsoidSource->SetThetaResolution(48);
  d_->ellipsoidSource->SetPhiResolution(24);
  d_->ellipsoidMapper->SetInputConnection(d_->ellipsoidSource->GetOutputPort());
  d_->ellipsoid->SetMapper(d_->ellipsoidMapper);
  d_->ellipsoid->GetProperty()->SetColor(0.3, 0.5, 0.95);
  d_->ellipsoid->GetProperty()->SetOpacity(0.18);
  d_->ellipsoid->SetVisibility(false);
  d_->renderer->AddActor(d_->ellipsoid);

  // Coverage sphere: fine enough that every one of the 100 regions gets several cells.
  d_->coverageSource->SetRadius(1.0);
  d_->coverageSource->SetThetaResolution(60);
  d_->coverageSource->SetPhiResolution(30);
  d_->coverageSource->Update();
  d_->coverageMapper->SetInputData(d_->coverageSource->GetOutput());
  d_->coverage->SetMapper(d_->coverageMapper);
  d_->coverage->GetProperty()->SetOpacity(0.35);
  d_->coverage->SetVisibility(false);
  d_->renderer->AddActor(d_->coverage);

  d_->currentSource->SetRadius(1.0);
  d_->currentMapper->SetInputConnection(d_->currentSource->GetOutputPort());
  d_->current->SetMapper(d_->currentMapper);
  d_->current->GetProperty()->SetColor(0.9, 0.1, 0.1);
  d_->current->SetVisibility(false);
  d_->renderer->AddActor(d_->current);

  d_->unitNote->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  d_->unitNote->SetPosition(0.98, 0.02);
  d_->unitNote->GetTextProperty()->SetJustificationToRight();
  d_->unitNote->GetTextProperty()->SetFontSize(14);
  d_->unitNote->GetTextProperty()->SetColor(0.15, 0.15, 0.15);
  d_->renderer->AddActor2D(d_->unitNote);
  setUnit("uT");
}

PointCloudScene::~PointCloudScene() = default;

void PointCloudScene::attach(vtkRenderWindow* window) {
  window->AddRenderer(d_->renderer);
  // Software OpenGL (llvmpipe) pays per pixel and per sample: 8x MSAA (VTK's default) alone cost
  // most of the frame, and 3-pixel points need no antialiasing to be readable.
  window->SetMultiSamples(0);
  window->SetPointSmoothing(0);
  window->SetLineSmoothing(0);
  window->SetPolygonSmoothing(0);
  d_->renderer->SetUseDepthPeeling(0);
}

vtkRenderer* PointCloudScene::renderer() const { return d_->renderer; }

void PointCloudScene::appendRaw(const Eigen::Vector3d* raw, std::size_t count) {
  for (std::size_t i = 0; i < count; ++i) {
    if (d_->rawValues.size() >= Internals::kMaxRawValues) halveRawValues();
    d_->rawValues.push_back(raw[i]);
    ++d_->appended;
    d_->raw.add(raw[i]);
    if (d_->calibration) d_->calibrated.add(d_->calibration->apply(raw[i]));
  }
}

void PointCloudScene::halveRawValues() {
  auto& v = d_->rawValues;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < v.size(); i += 2) v[kept++] = v[i];
  v.resize(kept);
}

void PointCloudScene::clear() {
  d_->rawValues.clear();
  d_->appended = 0;
  d_->raw.reset();
  d_->calibrated.reset();
  d_->cameraPlaced = d_->cameraOriented = false;
}

void PointCloudScene::setCalibration(const std::optional<Calibration>& calibration) {
  d_->calibration = calibration;
  d_->calibrated.reset();
  d_->ellipsoid->SetVisibility(calibration.has_value() && !d_->showCalibrated);
  d_->calibrated.actor->SetVisibility(calibration.has_value() && d_->showCalibrated);
  if (calibration) {
    for (const auto& r : d_->rawValues) d_->calibrated.add(calibration->apply(r));
    // raw = b + W^-1 R u maps the unit sphere u onto the ellipsoid the samples lie on.
    Eigen::Matrix3d shape = calibration->softIron.inverse() * calibration->fieldStrength;
    vtkNew<vtkMatrix4x4> m;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) m->SetElement(i, j, shape(i, j));
      m->SetElement(i, 3, calibration->hardIron(i));
    }
    d_->ellipsoid->SetUserMatrix(m);
  }
  d_->calibrated.changed();
}

void PointCloudScene::setCoverage(const std::array<int, 100>& regionCounts, double radius,
                                  const Eigen::Vector3d& centre) {
  vtkPolyData* sphere = d_->coverageSource->GetOutput();
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(sphere->GetNumberOfCells());
  for (vtkIdType c = 0; c < sphere->GetNumberOfCells(); ++c) {
    double bounds[6];
    sphere->GetCellBounds(c, bounds);
    Eigen::Vector3d middle((bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2,
                           (bounds[4] + bounds[5]) / 2);
    unsigned char rgb[3];
    regionColour(regionCounts[static_cast<std::size_t>(coverageRegion(middle))], rgb);
    colours->SetTypedTuple(c, rgb);
  }
  sphere->GetCellData()->SetScalars(colours);
  d_->coverageMapper->SetScalarModeToUseCellData();
  d_->coverage->SetScale(radius);
  d_->coverage->SetPosition(centre.x(), centre.y(), centre.z());
  d_->coverage->SetVisibility(true);
  sphere->Modified();
}

void PointCloudScene::setCurrent(const std::optional<Eigen::Vector3d>& raw) {
  d_->current->SetVisibility(raw.has_value());
  if (raw) {
    Eigen::Vector3d p = *raw;
    if (d_->calibration && d_->calibrated.actor->GetVisibility() && !d_->raw.actor->GetVisibility())
      p = d_->calibration->apply(p);
    d_->current->SetPosition(p.x(), p.y(), p.z());
  }
}

void PointCloudScene::setUnit(const std::string& unit) {
  d_->axes.setUnit(unit);
  d_->unitNote->SetInput(("x, y, z in " + unit).c_str());
}

void PointCloudScene::setWireframe(bool wireframe) {
  if (wireframe) {
    d_->ellipsoid->GetProperty()->SetRepresentationToWireframe();
    d_->ellipsoid->GetProperty()->SetOpacity(0.5);
  } else {
    d_->ellipsoid->GetProperty()->SetRepresentationToSurface();
    d_->ellipsoid->GetProperty()->SetOpacity(0.18);
  }
}

void PointCloudScene::setShowCalibrated(bool show) {
  d_->showCalibrated = show;
  d_->raw.actor->SetVisibility(!show);
  d_->ellipsoid->SetVisibility(!show && d_->calibration.has_value());
  d_->calibrated.actor->SetVisibility(show && d_->calibration.has_value());
  d_->cameraPlaced = false;
}

void PointCloudScene::resetCamera() { d_->cameraPlaced = d_->cameraOriented = false; }

std::size_t PointCloudScene::pointCount() const { return d_->appended; }

std::size_t PointCloudScene::drawnPointCount() const {
  const Cloud& shown = d_->showCalibrated && d_->calibration ? d_->calibrated : d_->raw;
  return static_cast<std::size_t>(shown.points->GetNumberOfPoints());
}

void PointCloudScene::prepareFrame() {
  d_->raw.uploadIfGrown();
  d_->calibrated.uploadIfGrown();
  // Axes span what is shown: the cloud and the spheres, so units and scale are always readable.
  // On a grid, not the exact bounds: the box and its labels move only when the cloud crosses a
  // grid line (axes_grid.h).
  double bounds[6];
  d_->renderer->ComputeVisiblePropBounds(bounds);
  if (!(bounds[0] <= bounds[1])) return;
  Bounds box =
      snappedAxesBounds({bounds[0], bounds[1], bounds[2], bounds[3], bounds[4], bounds[5]});
  d_->axes.setBounds(box);
  // Refit the camera whenever the box grew out of the one it was fitted to (a few times while the
  // cloud first grows, on the grid), then leave the user's view alone.
  const bool grewOut = box[0] < d_->placedBox[0] || box[1] > d_->placedBox[1] ||
                       box[2] < d_->placedBox[2] || box[3] > d_->placedBox[3] ||
                       box[4] < d_->placedBox[4] || box[5] > d_->placedBox[5];
  if (d_->cameraPlaced && grewOut) d_->cameraPlaced = false;
  if (!d_->cameraPlaced &&
      (d_->raw.points->GetNumberOfPoints() > 20 || d_->coverage->GetVisibility())) {
    vtkCamera* camera = d_->renderer->GetActiveCamera();
    if (!d_->cameraOriented) {
      // From the default direction once; a refit as the cloud grows keeps the direction (turning
      // by 20 and 30 deg on every refit had left the view looking along an axis).
      camera->SetFocalPoint(0, 0, 0);
      camera->SetPosition(0, 0, 1);
      camera->SetViewUp(0, 1, 0);
      camera->Elevation(20);
      camera->Azimuth(30);
      camera->OrthogonalizeViewUp();
      d_->cameraOriented = true;
    }
    d_->renderer->ResetCamera(box.data());  // the box too, so its labels are in view
    d_->cameraPlaced = true;
    d_->placedBox = box;
  }
  d_->current->SetScale(std::max(1e-3, 0.02 * (bounds[1] - bounds[0])));
  d_->axes.followCamera(d_->renderer);
}

}  // namespace magcal::ui
