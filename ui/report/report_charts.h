#pragma once
// The report's vector charts, drawn with QPainter into any rectangle (PDF page or SVG): the |B|
// histogram before and after, one 2-D projection of raw and calibrated samples, heading error
// against heading. Labels come in already translated.
#include <QColor>
#include <QString>
#include <array>
#include <optional>
#include <vector>

#include "ui/report/report_document.h"

namespace magcal::report {

inline const QColor kRawColor{224, 123, 0};         ///< raw samples (orange)
inline const QColor kCalibratedColor{31, 95, 191};  ///< calibrated samples (blue)

struct Series2D {
  QString name;
  QColor color;
  std::vector<std::array<double, 2>> points;
  bool lines = false;  ///< join the points (heading error) or scatter them (projections)
};

struct Axes {
  QString x, y;
  bool equalScale = false;                      ///< same mm per unit on both axes (projections)
  std::optional<double> circleRadius;           ///< a dashed circle of this radius about the origin
  std::optional<std::array<double, 2>> xRange;  ///< fixed x range (heading 0..360)
  double xTick = 0;                             ///< fixed x tick step (0: automatic)
  bool yFromZero = false;  ///< y starts at 0 (a loss, which cannot be negative)
};

/// Histograms of two sets of values on shared bins (counts), legend with the names.
Chart histogramChart(const QString& caption, const QString& xLabel, const QString& yLabel,
                     const std::vector<double>& first, const QString& firstName,
                     const std::vector<double>& second, const QString& secondName);
/// Scatter or line plot of series; the first series colour is the one tests look for.
Chart plotChart(const QString& caption, const Axes& axes, std::vector<Series2D> series,
                double aspect);

}  // namespace magcal::report
