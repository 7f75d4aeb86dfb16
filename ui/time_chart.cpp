#include "ui/time_chart.h"

#include <QTimer>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>
#include <limits>

namespace magcal::ui {
namespace {

// The round step (1, 2 or 5 times a power of ten) nearest above `rough`.
double niceTickStep(double rough) {
  if (!(rough > 0.0)) return 1.0;
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= rough) return m * decade;
  return 10.0 * decade;
}

}  // namespace

using namespace QtCharts;

TimeChart::TimeChart(const QString& title, const QString& xTitle, const QString& yTitle,
                     QWidget* parent)
    : QWidget(parent),
      chart_(new QChart),
      view_(new QChartView(chart_, this)),
      axisX_(new QValueAxis),
      axisY_(new QValueAxis),
      timer_(new QTimer(this)) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(view_);
  view_->setRenderHint(QPainter::Antialiasing);
  chart_->addAxis(axisX_, Qt::AlignBottom);
  chart_->addAxis(axisY_, Qt::AlignLeft);
  chart_->setMargins(QMargins(4, 4, 4, 4));
  chart_->legend()->setAlignment(Qt::AlignTop);
  axisX_->setLabelFormat(QStringLiteral("%.4g"));
  axisY_->setLabelFormat(QStringLiteral("%.4g"));
  setTitles(title, xTitle, yTitle);
  setMinimumSize(260, 180);
  timer_->setInterval(50);
  // Only a chart on screen is handed its points: Qt Charts recomputes the geometry of every
  // point of a replaced series (and a stroked hit-test shape for lines) even when hidden, which
  // for the dashboard's five charts took ~40 % of a core at 100 Hz + 1 kHz (perf, soak test).
  // A hidden chart catches up when it is shown.
  connect(timer_, &QTimer::timeout, this, &TimeChart::refresh);
  timer_->start();
}

void TimeChart::setAutoRefresh(bool on) {
  if (on)
    timer_->start();
  else
    timer_->stop();
}

void TimeChart::refresh() {
  if (isVisible()) flush();
}

void TimeChart::setTitles(const QString& title, const QString& xTitle, const QString& yTitle) {
  chart_->setTitle(title);
  axisX_->setTitleText(xTitle);
  axisY_->setTitleText(yTitle);
}

int TimeChart::addSeries(const QString& name, bool scatter) {
  Series s;
  if (scatter) {
    auto* sc = new QScatterSeries;
    sc->setMarkerSize(5.0);
    sc->setBorderColor(Qt::transparent);
    s.xy = sc;
  } else {
    s.xy = new QLineSeries;
  }
  s.xy->setName(name);
  s.xy->setUseOpenGL(false);
  chart_->addSeries(s.xy);
  s.xy->attachAxis(axisX_);
  s.xy->attachAxis(axisY_);
  series_.push_back(s);
  return series_.size() - 1;
}

void TimeChart::append(int series, double x, double y) {
  auto& s = series_[series];
  if (minSpacing_ > 0 && !s.points.isEmpty()) {
    const double last = s.points.last().x();
    if (x >= last && x - last < minSpacing_) return;  // x going back (a restart) is kept
  }
  s.points.push_back(QPointF(x, y));
  if (window_ > 0.0) {
    // Drop what left the window, in chunks so the vector is not shifted per sample.
    const double cut = x - window_;
    if (!s.points.isEmpty() && s.points.front().x() < cut - window_ * 0.25) {
      auto first = std::lower_bound(s.points.begin(), s.points.end(), cut,
                                    [](const QPointF& p, double v) { return p.x() < v; });
      s.points.erase(s.points.begin(), first);
    }
  }
  // The same in chunks of a quarter: the oldest points go once the series is 25 % over.
  if (maxPoints_ > 0 && s.points.size() > maxPoints_ + maxPoints_ / 4)
    s.points.erase(s.points.begin(), s.points.end() - maxPoints_);
  s.dirty = true;
}

void TimeChart::setPoints(int series, const QVector<QPointF>& points) {
  series_[series].points = points;
  series_[series].dirty = true;
  flush();
}

void TimeChart::setLevel(int series, double y) {
  series_[series].level = y;
  series_[series].dirty = true;
}

void TimeChart::clearAll() {
  for (auto& s : series_) {
    s.points.clear();
    s.dirty = true;
  }
  flush();
}

void TimeChart::setFixedX(double minimum, double maximum) {
  fixedX_ = true;
  axisX_->setRange(minimum, maximum);
}

void TimeChart::setFixedY(double minimum, double maximum) {
  fixedY_ = true;
  axisY_->setRange(minimum, maximum);
}

void TimeChart::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  flush();
}

int TimeChart::pointCount(int series) const { return series_[series].points.size(); }

void TimeChart::flush() {
  bool any = false;
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (auto& s : series_) {
    if (s.level) continue;
    if (s.dirty) {
      s.xy->replace(s.points);
      s.dirty = false;
      any = true;
    }
    for (const auto& p : s.points) {
      xmin = std::min(xmin, p.x());
      xmax = std::max(xmax, p.x());
      ymin = std::min(ymin, p.y());
      ymax = std::max(ymax, p.y());
    }
  }
  for (auto& s : series_) {  // a level spans the others' x range (the window, once it scrolls)
    if (!s.level || !(any || s.dirty)) continue;
    const bool shown = xmin <= xmax;
    const double from = window_ > 0.0 && shown ? std::max(xmin, xmax - window_) : xmin;
    s.points = shown ? QVector<QPointF>{{from, *s.level}, {xmax, *s.level}} : QVector<QPointF>{};
    s.xy->replace(s.points);
    s.dirty = false;
    any = true;
    if (shown) {
      ymin = std::min(ymin, *s.level);
      ymax = std::max(ymax, *s.level);
    }
  }
  if (!any || !(xmin <= xmax)) return;
  if (!fixedX_) {
    if (window_ > 0.0) xmin = std::max(xmin, xmax - window_);
    const double hi = xmax > xmin ? xmax : xmin + 1.0;
    axisX_->setRange(xmin, hi);
    // A scrolling axis keeps its exact range; the ticks sit on round values (1, 2 or 5 x 10^k)
    // instead of splitting the range into equal, odd-looking parts.
    axisX_->setTickType(QValueAxis::TicksDynamic);
    axisX_->setTickAnchor(0.0);
    axisX_->setTickInterval(niceTickStep((hi - xmin) / 5.0));
  }
  if (!fixedY_) {
    const double pad = std::max(1e-6, (ymax - ymin) * 0.08);
    axisY_->setRange(ymin - pad, ymax + pad);
    axisY_->applyNiceNumbers();
  }
}

}  // namespace magcal::ui
