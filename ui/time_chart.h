#pragma once
// A Qt Charts line chart with titled axes in real units and a rolling time window, for |B|,
// heading, heading error and dip. Points are buffered and handed to the series at most 20 times
// a second, so a 100 Hz stream does not re-layout the chart per sample.
#include <QPointF>
#include <QString>
#include <QVector>
#include <QWidget>
#include <optional>

class QTimer;
namespace QtCharts {
class QChart;
class QChartView;
class QXYSeries;
class QValueAxis;
}  // namespace QtCharts

namespace magcal::ui {

class TimeChart : public QWidget {
  Q_OBJECT
 public:
  TimeChart(const QString& title, const QString& xTitle, const QString& yTitle,
            QWidget* parent = nullptr);

  /// Adds a series; returns its index. Scatter series suit "error against heading".
  int addSeries(const QString& name, bool scatter = false);
  void append(int series, double x, double y);
  void setPoints(int series, const QVector<QPointF>& points);
  /// Makes `series` a horizontal line at `y` across the x range the other series cover (an
  /// expected value): two points, where appending one per sample would cost as much to draw as
  /// the measured series.
  void setLevel(int series, double y);
  void clearAll();
  /// Rolling window on x (seconds); 0 shows everything.
  void setWindow(double width) { window_ = width; }
  /// Keeps at most about `count` points per series (the newest; 0: no limit), for charts whose x
  /// is not time, which a rolling window cannot bound.
  void setMaxPoints(int count) { maxPoints_ = count; }
  /// Drops a point closer than `dx` in x to the one before it (0: keeps all), so a fast stream
  /// is drawn at what the chart's pixels can show.
  void setMinSpacing(double dx) { minSpacing_ = dx; }
  void setFixedX(double minimum, double maximum);
  void setFixedY(double minimum, double maximum);
  void setTitles(const QString& title, const QString& xTitle, const QString& yTitle);
  /// Off: the chart no longer refreshes on its own 20 Hz timer and its owner calls refresh() on
  /// a frame clock it shares with other views (the live dashboard).
  void setAutoRefresh(bool on);
  /// Hands buffered points to the series when the chart is on screen (a hidden one catches up
  /// when shown).
  void refresh();
  [[nodiscard]] int pointCount(int series) const;
  [[nodiscard]] QtCharts::QChart* chart() const { return chart_; }

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void flush();
  struct Series {
    QtCharts::QXYSeries* xy = nullptr;  // line or scatter
    QVector<QPointF> points;
    bool dirty = false;
    std::optional<double> level;  // setLevel(): points are derived in flush()
  };
  QtCharts::QChart* chart_;
  QtCharts::QChartView* view_;
  QtCharts::QValueAxis* axisX_;
  QtCharts::QValueAxis* axisY_;
  QVector<Series> series_;
  QTimer* timer_;
  double window_ = 0.0;
  int maxPoints_ = 0;
  double minSpacing_ = 0.0;
  bool fixedX_ = false, fixedY_ = false;
};

}  // namespace magcal::ui
