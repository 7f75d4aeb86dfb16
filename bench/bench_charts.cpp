// Cost of one refresh of the live dashboard's time charts (issue 12: no GUI stall over 50 ms in
// live mode). The "|B| and dip" tab as the dashboard builds it: two TimeCharts stacked in a
// 760x700 window, a 60 s rolling window, one measured series and one expected level each, fed
// at the dashboard's 50 Hz (every 2nd AHRS sample) with the window already full. One pass is
// what the GUI thread does on a frame tick: refresh() the chart(s), then paint them
// (QWidget::repaint, synchronous). Run under Xvfb like bench_view
// (`xvfb-run -a -s "-screen 0 1600x1000x24" bench_charts`).
//
// Arguments: minimum spacing of the points in ms (the dashboard's kChartSpacing), and how many
// charts a pass refreshes (2: both in one pass; 1: one chart per pass, alternating).
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QSplitter>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <vector>

#include "ui/time_chart.h"

namespace {

using magcal::ui::TimeChart;

constexpr double kWindowS = 60.0;    // the dashboard's kChartWindow
constexpr double kFeedHz = 50.0;     // every 2nd sample of the 100 Hz AHRS
constexpr double kChartHz = 10.0;    // refreshes per chart per second (the dashboard's frame clock)
constexpr double kMeasureS = 120.0;  // after the window has filled

QApplication& app() {
  static int argc = 1;
  static char name[] = "bench_charts";
  static char* argv[] = {name, nullptr};
  static QApplication instance(argc, argv);
  return instance;
}

void BM_ChartPass(benchmark::State& state) {
  app();
  const double spacingS = state.range(0) / 1000.0;
  const bool bothPerPass = state.range(1) == 2;
  for (auto _ : state) {
    QSplitter tab(Qt::Vertical);
    auto* field = new TimeChart("Field magnitude |B|", "time (s)", "|B| (uT)", &tab);
    auto* dip = new TimeChart("Dip angle", "time (s)", "dip (deg)", &tab);
    const int fieldSeries = field->addSeries("calibrated |B|");
    const int fieldLevel = field->addSeries("expected (WMM)");
    const int dipSeries = dip->addSeries("dip");
    const int dipLevel = dip->addSeries("expected (WMM)");
    TimeChart* charts[] = {field, dip};
    for (auto* c : charts) {
      c->setWindow(kWindowS);
      c->setMinSpacing(spacingS);
      c->setAutoRefresh(false);
    }
    field->setLevel(fieldLevel, 49.6);
    dip->setLevel(dipLevel, 68.7);
    tab.resize(760, 700);
    tab.show();
    QApplication::processEvents();

    // A hand turning the unit: |B| and dip wander with the calibration's residual and noise.
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.3);
    double t = 0;
    auto feedUntil = [&](double end) {
      for (; t < end; t += 1.0 / kFeedHz) {
        field->append(fieldSeries, t, 49.6 + 1.5 * std::sin(0.7 * t) + noise(rng));
        dip->append(dipSeries, t, 68.7 + 2.0 * std::sin(0.45 * t) + noise(rng));
      }
    };
    feedUntil(kWindowS);
    for (auto* c : charts) c->refresh(), c->repaint();

    std::vector<double> passMs;
    int turn = 0;
    // Both charts at once every 1/kChartHz, or one chart per pass twice as often.
    const double passS = 1.0 / (kChartHz * (bothPerPass ? 1 : 2));
    for (double end = kWindowS; end < kWindowS + kMeasureS; end += passS) {
      feedUntil(end);
      const auto start = std::chrono::steady_clock::now();
      for (int i = 0; i < 2; ++i) {
        if (!bothPerPass && i != turn) continue;
        charts[i]->refresh();
        charts[i]->repaint();
      }
      turn = 1 - turn;
      passMs.push_back(
          std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
              .count());
    }
    std::sort(passMs.begin(), passMs.end());
    double sum = 0;
    for (double ms : passMs) sum += ms;
    state.counters["mean_pass_ms"] = sum / passMs.size();
    state.counters["p99_pass_ms"] = passMs[passMs.size() * 99 / 100];
    state.counters["longest_pass_ms"] = passMs.back();
    state.counters["points_per_series"] = field->pointCount(fieldSeries);
  }
}
BENCHMARK(BM_ChartPass)
    ->ArgsProduct({{50, 100}, {2, 1}})
    ->ArgNames({"spacing_ms", "charts_per_pass"})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
