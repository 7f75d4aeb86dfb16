#include "ui/report/report_charts.h"

#include <QFont>
#include <QFontMetricsF>
#include <QPaintDevice>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>

namespace magcal::report {

namespace {

// 8 pt: the smallest text the report prints (axis ticks, legends, captions).
constexpr double kChartPt = 8.0;
constexpr int kHistogramBins = 30;

QFont chartFont() {
  QFont f;
  f.setFamilies({QStringLiteral("DejaVu Sans"), QStringLiteral("WenQuanYi Micro Hei")});
  f.setPointSizeF(kChartPt);
  return f;
}

// Device pixels per mm, so pens and markers have the same physical size in PDF and SVG.
double pxPerMm(const QPainter& p) { return p.device()->logicalDpiX() / 25.4; }

double niceStep(double span, int targetTicks) {
  if (!(span > 0)) return 1.0;
  const double raw = span / targetTicks;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

// As many decimals as the step needs (0.25 needs two: with one, 0.25 and 0.75 would print as
// 0.3 and 0.8).
QString tickText(double v, double step) {
  int decimals = 0;
  for (double scaled = step; decimals < 6 && std::abs(scaled - std::round(scaled)) > 1e-6 * scaled;
       scaled *= 10)
    ++decimals;
  return QString::number(std::abs(v) < step * 1e-6 ? 0.0 : v, 'f', decimals);
}

struct Range {
  double lo = 0, hi = 1;
  void include(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

// The frame, ticks and labels; returns the plot rectangle and maps data to it.
class Frame {
 public:
  Frame(QPainter& p, const QRectF& area, Range x, Range y, const QString& xLabel,
        const QString& yLabel, bool equalScale, double xTick = 0)
      : p_(p), mm_(pxPerMm(p)), font_(chartFont()) {
    const QFontMetricsF fm(font_, p.device());
    if (x.hi - x.lo <= 0) x.hi = x.lo + 1;
    if (y.hi - y.lo <= 0) y.hi = y.lo + 1;
    xStep_ = xTick > 0 ? xTick : niceStep(x.hi - x.lo, 5);
    yStep_ = niceStep(y.hi - y.lo, 5);
    x.lo = std::floor(x.lo / xStep_) * xStep_;
    x.hi = std::ceil(x.hi / xStep_) * xStep_;
    y.lo = std::floor(y.lo / yStep_) * yStep_;
    y.hi = std::ceil(y.hi / yStep_) * yStep_;
    double labelW = 0;
    for (double v = y.lo; v <= y.hi + yStep_ * 1e-6; v += yStep_)
      labelW = std::max(labelW, fm.horizontalAdvance(tickText(v, yStep_)));
    const double halfLastX = 0.5 * fm.horizontalAdvance(tickText(x.hi, xStep_));
    const double line = fm.height();
    // Left: the rotated y label, then the tick labels; top: the legend row; right: half of the
    // last x tick label (it is centred on the frame's edge); bottom: tick labels and x label.
    yLabelCentreX_ = area.left() + 0.5 * line;
    plot_ = area.adjusted(line + labelW + 1.5 * mm_, line + 1.5 * mm_, -(halfLastX + 0.5 * mm_),
                          -(2 * line + 1.5 * mm_));
    if (equalScale) {
      // Same units per mm on both axes: widen the narrower range about its centre.
      const double sx = (x.hi - x.lo) / plot_.width(), sy = (y.hi - y.lo) / plot_.height();
      if (sx > sy) {
        const double c = 0.5 * (y.lo + y.hi), half = 0.5 * sx * plot_.height();
        y = {c - half, c + half};
      } else {
        const double c = 0.5 * (x.lo + x.hi), half = 0.5 * sy * plot_.width();
        x = {c - half, c + half};
      }
    }
    x_ = x;
    y_ = y;
    draw(fm, xLabel, yLabel);
  }

  QPointF map(double x, double y) const {
    return {plot_.left() + (x - x_.lo) / (x_.hi - x_.lo) * plot_.width(),
            plot_.bottom() - (y - y_.lo) / (y_.hi - y_.lo) * plot_.height()};
  }
  const QRectF& plot() const { return plot_; }
  double mm() const { return mm_; }

  // One row above the plot, right-aligned, so it never hides data.
  void legend(const std::vector<std::pair<QString, QColor>>& entries) {
    const QFontMetricsF fm(font_, p_.device());
    const double line = fm.height(), box = 2.2 * mm_, gap = 3 * mm_;
    double x = plot_.right();
    p_.setFont(font_);
    for (auto it = entries.rbegin(); it != entries.rend(); ++it) {
      const double w = fm.horizontalAdvance(it->first);
      x -= w;
      p_.setPen(Qt::black);
      p_.drawText(QRectF(x, plot_.top() - line - mm_, w + 1, line),
                  Qt::AlignLeft | Qt::AlignVCenter, it->first);
      x -= box + 1 * mm_;
      p_.fillRect(QRectF(x, plot_.top() - mm_ - 0.5 * (line + box), box, box), it->second);
      x -= gap;
    }
  }

 private:
  void draw(const QFontMetricsF& fm, const QString& xLabel, const QString& yLabel) {
    p_.setFont(font_);
    const double line = fm.height();
    const QPen grid(QColor(225, 225, 225), 0.15 * mm_);
    const QPen axis(QColor(80, 80, 80), 0.25 * mm_);
    // Ticks on multiples of the step (the equal-scale widening moves the range ends off them).
    for (double v = std::ceil(x_.lo / xStep_ - 1e-9) * xStep_; v <= x_.hi + xStep_ * 1e-6;
         v += xStep_) {
      const QPointF a = map(v, y_.lo);
      p_.setPen(grid);
      p_.drawLine(a, QPointF(a.x(), plot_.top()));
      p_.setPen(Qt::black);
      p_.drawText(QRectF(a.x() - 10 * mm_, plot_.bottom() + 0.5 * mm_, 20 * mm_, line),
                  Qt::AlignHCenter | Qt::AlignTop, tickText(v, xStep_));
    }
    for (double v = std::ceil(y_.lo / yStep_ - 1e-9) * yStep_; v <= y_.hi + yStep_ * 1e-6;
         v += yStep_) {
      const QPointF a = map(x_.lo, v);
      p_.setPen(grid);
      p_.drawLine(a, QPointF(plot_.right(), a.y()));
      p_.setPen(Qt::black);
      p_.drawText(QRectF(plot_.left() - 21 * mm_, a.y() - 0.5 * line, 20 * mm_, line),
                  Qt::AlignRight | Qt::AlignVCenter, tickText(v, yStep_));
    }
    p_.setPen(axis);
    p_.setBrush(Qt::NoBrush);
    p_.drawRect(plot_);
    p_.setPen(Qt::black);
    p_.drawText(QRectF(plot_.left(), plot_.bottom() + line + mm_, plot_.width(), line),
                Qt::AlignHCenter | Qt::AlignTop, xLabel);
    p_.save();
    p_.translate(yLabelCentreX_, plot_.center().y());
    p_.rotate(-90);
    p_.drawText(QRectF(-plot_.height() / 2, -0.5 * line, plot_.height(), line),
                Qt::AlignHCenter | Qt::AlignVCenter, yLabel);
    p_.restore();
  }

  QPainter& p_;
  double mm_;
  QFont font_;
  QRectF plot_;
  Range x_, y_;
  double xStep_ = 1, yStep_ = 1;
  double yLabelCentreX_ = 0;
};

std::vector<int> binCounts(const std::vector<double>& v, double lo, double width) {
  std::vector<int> counts(kHistogramBins, 0);
  for (double x : v) {
    const int i = static_cast<int>(std::floor((x - lo) / width));
    if (i >= 0 && i < kHistogramBins) ++counts[i];
  }
  return counts;
}

}  // namespace

Chart histogramChart(const QString& caption, const QString& xLabel, const QString& yLabel,
                     const std::vector<double>& first, const QString& firstName,
                     const std::vector<double>& second, const QString& secondName) {
  Chart c;
  c.caption = caption;
  c.aspect = 0.45;
  c.seriesColor = kCalibratedColor;
  c.draw = [=](QPainter& p, const QRectF& area) {
    Range x{0, 0};
    bool any = false;
    for (const auto* v : {&first, &second})
      for (double d : *v) {
        if (!any) x = {d, d};
        any = true;
        x.include(d);
      }
    const double width = std::max((x.hi - x.lo) / kHistogramBins, 1e-9);
    const auto a = binCounts(first, x.lo, width), b = binCounts(second, x.lo, width);
    int peak = 1;
    for (int i = 0; i < kHistogramBins; ++i) peak = std::max({peak, a[i], b[i]});
    Frame f(p, area, x, Range{0, peak * 1.15}, xLabel, yLabel, false);
    auto bars = [&](const std::vector<int>& counts, QColor color, double shrink) {
      color.setAlpha(200);
      for (int i = 0; i < kHistogramBins; ++i) {
        if (counts[i] == 0) continue;
        const double x0 = x.lo + i * width, pad = width * shrink;
        p.fillRect(QRectF(f.map(x0 + pad, counts[i]), f.map(x0 + width - pad, 0)), color);
      }
    };
    bars(a, kRawColor, 0.05);
    bars(b, kCalibratedColor, 0.25);
    f.legend({{firstName, kRawColor}, {secondName, kCalibratedColor}});
  };
  return c;
}

Chart plotChart(const QString& caption, const Axes& axes, std::vector<Series2D> series,
                double aspect) {
  Chart c;
  c.caption = caption;
  c.aspect = aspect;
  c.seriesColor = series.empty() ? QColor() : series.front().color;
  c.draw = [=](QPainter& p, const QRectF& area) {
    Range x{0, 0}, y{0, 0};
    bool any = false;
    for (const auto& s : series)
      for (const auto& pt : s.points) {
        if (!std::isfinite(pt[0]) || !std::isfinite(pt[1])) continue;
        if (!any) x = {pt[0], pt[0]}, y = {pt[1], pt[1]};
        any = true;
        x.include(pt[0]);
        y.include(pt[1]);
      }
    if (axes.circleRadius) {
      x.include(-*axes.circleRadius), x.include(*axes.circleRadius);
      y.include(-*axes.circleRadius), y.include(*axes.circleRadius);
    }
    if (axes.xRange) x = {(*axes.xRange)[0], (*axes.xRange)[1]};
    if (axes.yFromZero) y.include(0);
    if (!axes.equalScale) {
      const double pad = 0.08 * std::max(y.hi - y.lo, 1e-6);
      y = {axes.yFromZero && y.lo >= 0 ? 0.0 : y.lo - pad, y.hi + pad};
    }
    Frame f(p, area, x, y, axes.x, axes.y, axes.equalScale, axes.xTick);
    p.save();
    p.setClipRect(f.plot());
    const double mm = f.mm();
    if (axes.circleRadius) {
      QPen dashed(QColor(120, 120, 120), 0.25 * mm, Qt::DashLine);
      p.setPen(dashed);
      p.setBrush(Qt::NoBrush);
      const QPointF centre = f.map(0, 0);
      const double rx = f.map(*axes.circleRadius, 0).x() - centre.x();
      const double ry = centre.y() - f.map(0, *axes.circleRadius).y();
      p.drawEllipse(centre, rx, ry);
    }
    if (!axes.equalScale && y.lo < 0 && y.hi > 0) {
      p.setPen(QPen(QColor(120, 120, 120), 0.2 * mm));
      p.drawLine(f.map(x.lo, 0), f.map(x.hi, 0));
    }
    // Draw the first series last, so the colour the caption names stays on top.
    for (auto it = series.rbegin(); it != series.rend(); ++it) {
      const auto& s = *it;
      if (s.lines) {
        QPainterPath path;
        bool started = false;
        for (const auto& pt : s.points) {
          if (!std::isfinite(pt[1])) {
            started = false;
            continue;
          }
          const QPointF q = f.map(pt[0], pt[1]);
          started ? path.lineTo(q) : path.moveTo(q);
          started = true;
        }
        p.setPen(QPen(s.color, 0.45 * mm));
        p.setBrush(Qt::NoBrush);
        p.drawPath(path);
        p.setBrush(s.color);
        for (const auto& pt : s.points)
          if (std::isfinite(pt[1])) p.drawEllipse(f.map(pt[0], pt[1]), 0.6 * mm, 0.6 * mm);
      } else {
        // Translucent dots: where raw and calibrated overlap, both stay visible.
        QColor dot = s.color;
        dot.setAlpha(170);
        p.setPen(Qt::NoPen);
        p.setBrush(dot);
        for (const auto& pt : s.points)
          if (std::isfinite(pt[0]) && std::isfinite(pt[1]))
            p.drawEllipse(f.map(pt[0], pt[1]), 0.35 * mm, 0.35 * mm);
      }
    }
    p.restore();
    std::vector<std::pair<QString, QColor>> entries;
    for (const auto& s : series) entries.emplace_back(s.name, s.color);
    f.legend(entries);
  };
  return c;
}

}  // namespace magcal::report
