#pragma once
// Tools > History...: the calibration history of one device at a time (docs/history.md). A table
// of its records (date, kind, operator, station, model, verdict, residual, |B|, hard iron,
// write-back), drift charts over time (hard iron x/y/z and |B|; predicted heading error and the
// heading figures against a reference), and Roll back: the selected record's calibration is
// written to the connected AHRS through the wizard's write path (stage, read back, compare,
// commit), read back, and the outcome recorded as a new "rollback" record.
#include <QDialog>
#include <QFutureWatcher>
#include <array>
#include <memory>
#include <vector>

#include "core/history/history_store.h"

class QComboBox;
class QLabel;
class QPushButton;
class QTableWidget;
namespace QtCharts {
class QAbstractAxis;
class QChart;
class QChartView;
class QDateTimeAxis;
class QLineSeries;
class QValueAxis;
class QXYSeries;
}  // namespace QtCharts

namespace magcal::ui {

class DeviceSession;

class HistoryView : public QDialog {
  Q_OBJECT
 public:
  /// `database`: SQLite path or PostgreSQL connection string; `session` (may be null) holds the
  /// AHRS link a rollback writes to.
  HistoryView(const QString& database, DeviceSession* session, QWidget* parent = nullptr);
  ~HistoryView() override;

  /// Re-reads the devices and the selected device's records.
  void reload();
  /// Shows the device with this serial (as listed in the device box); false when not listed.
  bool selectSerial(const QString& serial);
  [[nodiscard]] const std::vector<history::HistoryRecord>& records() const { return records_; }
  [[nodiscard]] QComboBox* deviceBox() const { return device_; }
  [[nodiscard]] QTableWidget* table() const { return table_; }
  [[nodiscard]] QtCharts::QChartView* driftView() const { return driftView_; }
  [[nodiscard]] QtCharts::QChartView* headingView() const { return headingView_; }
  /// A drift series by its legend name: "hard iron x/y/z", "|B|" (uT); "predicted error",
  /// "RMS against reference", "max against reference" (heading error, deg).
  [[nodiscard]] QtCharts::QXYSeries* series(const QString& name) const;
  [[nodiscard]] QPushButton* rollbackButton() const { return rollback_; }
  [[nodiscard]] QString statusText() const;

 signals:
  void rollbackFinished(bool verified);

 private:
  struct Outcome;
  void showDevice();
  void fillTable();
  void fillCharts();
  void updateRollbackButton();
  void rollback();
  void rollbackDone();
  QString database_;
  DeviceSession* session_;
  QLabel* databaseLabel_;
  QComboBox* device_;
  QTableWidget* table_;
  QtCharts::QChartView* driftView_;
  QtCharts::QChartView* headingView_;
  std::vector<QtCharts::QLineSeries*> series_;
  std::array<QtCharts::QAbstractAxis*, 3> axes_{};  ///< hard iron, |B|, heading figures
  QPushButton* rollback_;
  QLabel* status_;
  std::vector<history::HistoryRecord> records_;
  std::shared_ptr<Outcome> pending_;
  QFutureWatcher<void> watcher_;
};

}  // namespace magcal::ui
