// Speed of the 3-D view (issue 5: >= 30 fps with 100k points, new samples visible within 50 ms):
// the exact VTK scene of PointCloudView rendered in an offscreen 900x700 window. Run it under
// Xvfb (`xvfb-run -a -s "-screen 0 1600x1000x24" bench_view`); the figures are Mesa llvmpipe
// (software OpenGL on the CPU), not a GPU. CPU time is the whole process (llvmpipe draws on its
// own threads), so it is the frame's cost even when the shared machine delays the wall clock.
#include <benchmark/benchmark.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkProp.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <chrono>
#include <random>

#include "core/calibration/coverage.h"
#include "ui/point_cloud_view_scene.h"

namespace {

using magcal::Calibration;
using magcal::ui::PointCloudScene;

Calibration truth() {
  Calibration c;
  c.hardIron = Eigen::Vector3d(12.0, -7.0, 20.0);
  c.softIron << 1.10, 0.05, -0.02, 0.05, 0.92, 0.03, -0.02, 0.03, 1.04;
  c.fieldStrength = 50.0;
  return c;
}

// Raw samples on the distorted sphere, in random orientations, with 0.2 uT noise.
std::vector<Eigen::Vector3d> rawCloud(std::size_t n, unsigned seed) {
  const Calibration c = truth();
  const Eigen::Matrix3d inv = c.softIron.inverse();
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Eigen::Vector3d> out(n);
  for (auto& p : out) {
    const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    p = inv * (c.fieldStrength * u) + c.hardIron + 0.2 * Eigen::Vector3d(g(rng), g(rng), g(rng));
  }
  return out;
}

// A window with the scene as the wizard's Fit page shows it: 100k raw points, the ellipsoid,
// the coverage sphere and the current sample.
struct Fixture {
  // vtkRenderWindow::New() gives the platform's OpenGL window (X11 here), drawn offscreen.
  vtkSmartPointer<vtkRenderWindow> window =
      vtkSmartPointer<vtkRenderWindow>::Take(vtkRenderWindow::New());
  PointCloudScene scene;

  explicit Fixture(std::size_t points) {
    window->SetOffScreenRendering(1);
    window->SetSize(900, 700);
    scene.attach(window);
    const auto raw = rawCloud(points, 1);
    scene.appendRaw(raw.data(), raw.size());
    const Calibration c = truth();
    scene.setCalibration(c);
    std::array<int, 100> counts{};
    for (const auto& r : raw)
      counts[static_cast<std::size_t>(magcal::coverageRegion(c.apply(r)))]++;
    counts[3] = 0;  // one red and one yellow region, so all three colours are drawn
    counts[4] = 1;
    scene.setCoverage(counts, c.fieldStrength, c.hardIron);
    scene.setCurrent(raw.back());
    frame();
  }
  void frame() {
    scene.prepareFrame();
    window->Render();
    vtkOpenGLRenderWindow::SafeDownCast(window)
        ->WaitForCompletion();  // llvmpipe may defer work; count a frame only when drawn
  }
};

void reportFps(benchmark::State& state) {
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderStill(benchmark::State& state) {
  Fixture f(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) f.frame();
  reportFps(state);
}
BENCHMARK(BM_RenderStill)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

void BM_RenderOrbit(benchmark::State& state) {
  Fixture f(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    f.scene.renderer()->GetActiveCamera()->Azimuth(2.0);
    f.frame();
  }
  reportFps(state);
  state.counters["drawn"] = static_cast<double>(f.scene.drawnPointCount());
}
BENCHMARK(BM_RenderOrbit)
    ->Arg(100000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// A batch of new samples on a 100k cloud until it is drawn: what the view's 30 Hz timer does on a
// tick (4 samples = a 120 Hz stream). Arrival-to-visible adds up to one timer interval (33 ms).
void BM_AppendLatency(benchmark::State& state) {
  Fixture f(100000);
  const auto batch = rawCloud(static_cast<std::size_t>(state.range(0)), 2);
  for (auto _ : state) {
    f.scene.appendRaw(batch.data(), batch.size());
    f.scene.setCurrent(batch.back());
    f.frame();
  }
  state.counters["points"] = static_cast<double>(f.scene.pointCount());
}
BENCHMARK(BM_AppendLatency)
    ->Arg(4)
    ->Arg(100)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

// Where an orbiting frame's time goes: the same frame with one prop of the scene hidden.
void BM_RenderOrbitWithout(benchmark::State& state) {
  Fixture f(100000);
  vtkPropCollection* props = f.scene.renderer()->GetViewProps();
  vtkProp* hidden = vtkProp::SafeDownCast(props->GetItemAsObject(static_cast<int>(state.range(0))));
  if (!hidden) {
    state.SkipWithError("no such prop");
    return;
  }
  hidden->VisibilityOff();
  state.SetLabel(std::string("without prop ") + std::to_string(state.range(0)) + " " +
                 hidden->GetClassName());
  for (auto _ : state) {
    f.scene.renderer()->GetActiveCamera()->Azimuth(2.0);
    f.frame();
  }
  reportFps(state);
}
BENCHMARK(BM_RenderOrbitWithout)
    ->DenseRange(0, 5)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

}  // namespace

namespace {

// Live mode's 3-D view while the cloud first grows: 10 new samples per frame (100 Hz at the
// dashboard's 10 Hz frame clock), on a random walk over the sphere as a hand turns the unit, from
// an empty scene to 3000 samples. The longest frame is what a person sees as a hitch: with
// vtkCubeAxesActor it was a frame that rebuilt the axes' labels as the bounds moved, 45-180 ms
// (ui/box_axes.h replaced it; ui/axes_grid.h keeps the box from moving every frame).
void BM_GrowingCloudFrames(benchmark::State& state) {
  const Calibration c = truth();
  const Eigen::Matrix3d inv = c.softIron.inverse();
  for (auto _ : state) {
    vtkSmartPointer<vtkRenderWindow> window =
        vtkSmartPointer<vtkRenderWindow>::Take(vtkRenderWindow::New());
    window->SetOffScreenRendering(1);
    window->SetSize(900, 700);
    PointCloudScene scene;
    scene.attach(window);
    std::mt19937 rng(3);
    std::normal_distribution<double> turn(0.0, 0.03);
    Eigen::Vector3d u = Eigen::Vector3d::UnitX();
    double longestMs = 0, totalMs = 0;
    constexpr int kFrames = 300, kPerFrame = 10;
    for (int f = 0; f < kFrames; ++f) {
      std::vector<Eigen::Vector3d> batch(kPerFrame);
      for (auto& p : batch) {
        u = (u + Eigen::Vector3d(turn(rng), turn(rng), turn(rng))).normalized();
        p = inv * (c.fieldStrength * u) + c.hardIron;
      }
      const auto start = std::chrono::steady_clock::now();
      scene.appendRaw(batch.data(), batch.size());
      scene.setCurrent(batch.back());
      scene.prepareFrame();
      window->Render();
      vtkOpenGLRenderWindow::SafeDownCast(window)->WaitForCompletion();
      const double ms =
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count();
      if (f > 0) longestMs = std::max(longestMs, ms);  // the first frame builds the GL context
      totalMs += ms;
    }
    state.counters["longest_frame_ms"] = longestMs;
    state.counters["mean_frame_ms"] = totalMs / kFrames;
  }
}
BENCHMARK(BM_GrowingCloudFrames)->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
