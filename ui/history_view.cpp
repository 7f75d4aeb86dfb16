#include "ui/history_view.h"

#include <QComboBox>
#include <QDateTime>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QDateTimeAxis>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <QtConcurrent>
#include <cmath>
#include <limits>
#include <set>

#include "ui/device_link.h"
#include "ui/device_session.h"
#include "ui/history_recording.h"

using namespace QtCharts;

namespace magcal::ui {

namespace {

// A read-back differing from what was written by more than this (uT for b and R, none for W)
// is a failed rollback. The devices store single-precision floats: rounding a 50 uT value
// changes it by ~4e-6, so 1e-3 passes every honest read-back and catches any wrong value.
constexpr double kReadBackTolerance = 1e-3;

enum Column {
  kDate,
  kKind,
  kOperator,
  kStation,
  kModel,
  kVerdict,
  kResidual,
  kField,
  kHardIron,
  kWriteBack,
  kColumns
};

qint64 msSinceEpoch(const std::string& utc) {
  return QDateTime::fromString(QString::fromStdString(utc), Qt::ISODate).toMSecsSinceEpoch();
}

double largestDifference(const Calibration& a, const Calibration& b) {
  double d = (a.hardIron - b.hardIron).cwiseAbs().maxCoeff();
  d = std::max(d, (a.softIron - b.softIron).cwiseAbs().maxCoeff());
  return std::max(d, std::abs(a.fieldStrength - b.fieldStrength));
}

QChartView* makeChart(const QString& title, const QString& yTitle, QWidget* parent) {
  auto* chart = new QChart;
  chart->setTitle(title);
  chart->legend()->setAlignment(Qt::AlignBottom);
  auto* x = new QDateTimeAxis;
  x->setFormat(QStringLiteral("yyyy-MM-dd"));
  x->setTitleText(HistoryView::tr("recorded (UTC)"));
  auto* y = new QValueAxis;
  y->setTitleText(yTitle);
  chart->addAxis(x, Qt::AlignBottom);
  chart->addAxis(y, Qt::AlignLeft);
  auto* view = new QChartView(chart, parent);
  view->setRenderHint(QPainter::Antialiasing);
  view->setMinimumHeight(240);
  return view;
}

QLineSeries* addSeries(QChartView* view, const QString& name, QAbstractAxis* y) {
  auto* s = new QLineSeries;
  s->setName(name);
  s->setPointsVisible(true);
  view->chart()->addSeries(s);
  s->attachAxis(view->chart()->axes(Qt::Horizontal).value(0));
  s->attachAxis(y);
  return s;
}

}  // namespace

struct HistoryView::Outcome {
  history::HistoryRecord original;
  DeviceLink* link = nullptr;
  device::WriteResult result;
  std::optional<Calibration> readBack;
  std::string readBackWhy, error;
};

HistoryView::HistoryView(const QString& database, DeviceSession* session, QWidget* parent)
    : QDialog(parent),
      database_(database),
      session_(session),
      databaseLabel_(new QLabel(this)),
      device_(new QComboBox(this)),
      table_(new QTableWidget(0, kColumns, this)),
      driftView_(makeChart(tr("Hard iron and field strength"), tr("hard iron (uT)"), this)),
      headingView_(makeChart(tr("Heading error figures"), tr("heading error (deg)"), this)),
      rollback_(new QPushButton(tr("Roll back to the selected calibration..."), this)),
      status_(new QLabel(this)) {
  setObjectName(QStringLiteral("historyView"));
  setWindowTitle(tr("Calibration history"));
  databaseLabel_->setText(tr("Database: %1").arg(database_));
  databaseLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  device_->setObjectName(QStringLiteral("historyDevice"));
  device_->setMinimumContentsLength(24);
  table_->setHorizontalHeaderLabels({tr("Date (UTC)"), tr("Kind"), tr("Operator"), tr("Station"),
                                     tr("Model"), tr("Verdict"), tr("Residual"), tr("|B|"),
                                     tr("Hard iron (x, y, z)"), tr("Write-back")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->setSelectionBehavior(QAbstractItemView::SelectRows);
  table_->setSelectionMode(QAbstractItemView::SingleSelection);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->horizontalHeader()->setStretchLastSection(true);
  table_->verticalHeader()->hide();
  // |B| (near 50 uT) gets an axis of its own on the right, so the hard iron's drift of a
  // fraction of a uT is not flattened by the axis spanning both.
  auto* fieldAxis = new QValueAxis;
  fieldAxis->setTitleText(tr("|B| (uT)"));
  driftView_->chart()->addAxis(fieldAxis, Qt::AlignRight);
  QAbstractAxis* hardIronAxis = driftView_->chart()->axes(Qt::Vertical).value(0);
  QAbstractAxis* headingAxis = headingView_->chart()->axes(Qt::Vertical).value(0);
  for (const QString& name : {tr("hard iron x"), tr("hard iron y"), tr("hard iron z")})
    series_.push_back(addSeries(driftView_, name, hardIronAxis));
  series_.push_back(addSeries(driftView_, tr("|B|"), fieldAxis));
  for (const QString& name :
       {tr("predicted error"), tr("RMS against reference"), tr("max against reference")})
    series_.push_back(addSeries(headingView_, name, headingAxis));
  axes_ = {hardIronAxis, fieldAxis, headingAxis};
  status_->setWordWrap(true);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* top = new QHBoxLayout;
  top->addWidget(new QLabel(tr("Device (serial)"), this));
  top->addWidget(device_);
  top->addStretch(1);
  top->addWidget(databaseLabel_);
  auto* charts = new QSplitter(Qt::Horizontal, this);
  charts->addWidget(driftView_);
  charts->addWidget(headingView_);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->addWidget(table_);
  split->addWidget(charts);
  split->setStretchFactor(1, 2);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top);
  layout->addWidget(split, 1);
  auto* bottom = new QHBoxLayout;
  bottom->addWidget(rollback_);
  bottom->addWidget(status_, 1);
  layout->addLayout(bottom);
  split->setSizes({300, 460});
  resize(1200, 800);

  connect(device_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] { showDevice(); });
  connect(table_, &QTableWidget::itemSelectionChanged, this, [this] { updateRollbackButton(); });
  connect(rollback_, &QPushButton::clicked, this, &HistoryView::rollback);
  connect(&watcher_, &QFutureWatcher<void>::finished, this, &HistoryView::rollbackDone);
  reload();
}

HistoryView::~HistoryView() { watcher_.waitForFinished(); }

void HistoryView::reload() {
  const QString keep = device_->currentData().toString();
  std::vector<history::HistoryRecord> all;
  try {
    // Reading never creates a database under a mistyped name.
    auto store = history::HistoryStore::open(database_.toStdString(), false);
    all = store.list();
    status_->setText(all.empty() ? tr("No calibrations recorded yet.")
                                 : tr("%1 record(s) in the history.").arg(all.size()));
  } catch (const std::exception& e) {
    status_->setText(tr("No history to show: %1").arg(QString::fromStdString(e.what())));
  }
  // One entry per serial, in the order the devices were first calibrated.
  QSignalBlocker block(device_);
  device_->clear();
  std::set<std::string> seen;
  for (const auto& r : all) {
    if (!seen.insert(r.device.serial).second) continue;
    const QString serial = QString::fromStdString(r.device.serial);
    QString label = serial.isEmpty() ? tr("(no serial)") : serial;
    if (!r.device.model.empty())
      label += QStringLiteral(" (%1)").arg(QString::fromStdString(r.device.model));
    device_->addItem(label, serial);
  }
  const int index = device_->findData(keep);
  device_->setCurrentIndex(index >= 0 ? index : 0);
  showDevice();
}

bool HistoryView::selectSerial(const QString& serial) {
  const int index = device_->findData(serial);
  if (index < 0) return false;
  device_->setCurrentIndex(index);
  return true;
}

void HistoryView::showDevice() {
  records_.clear();
  if (device_->currentIndex() >= 0) {
    try {
      auto store = history::HistoryStore::open(database_.toStdString(), false);
      records_ = store.list(device_->currentData().toString().toStdString());
    } catch (const std::exception& e) {
      status_->setText(tr("No history to show: %1").arg(QString::fromStdString(e.what())));
    }
  }
  fillTable();
  fillCharts();
  updateRollbackButton();
}

void HistoryView::fillTable() {
  table_->clearContents();
  table_->setRowCount(static_cast<int>(records_.size()));
  for (int row = 0; row < static_cast<int>(records_.size()); ++row) {
    const auto& r = records_[row];
    const Calibration& c = r.calibration.fit.calibration;
    const QString unit = QString::fromStdString(r.calibration.outputUnit);
    const QStringList cells{QString::fromStdString(r.recordedUtc),
                            QString::fromStdString(r.kind),
                            QString::fromStdString(r.operatorName),
                            QString::fromStdString(r.station),
                            QString::fromStdString(r.device.model),
                            r.validation.pass ? tr("pass") : tr("fail"),
                            QStringLiteral("%1 (%2 %)")
                                .arg(r.validation.residualRms, 0, 'f', 3)
                                .arg(r.validation.residualRmsPercent, 0, 'f', 2),
                            QStringLiteral("%1 %2").arg(c.fieldStrength, 0, 'f', 2).arg(unit),
                            QStringLiteral("%1, %2, %3")
                                .arg(c.hardIron.x(), 0, 'f', 2)
                                .arg(c.hardIron.y(), 0, 'f', 2)
                                .arg(c.hardIron.z(), 0, 'f', 2),
                            QString::fromStdString(r.writeBack)};
    for (int col = 0; col < kColumns; ++col) {
      auto* item = new QTableWidgetItem(cells[col]);
      if (col == kVerdict)
        item->setForeground(r.validation.pass ? QColor(0x2c, 0xa0, 0x2c)
                                              : QColor(0xd6, 0x27, 0x28));
      if (col == kVerdict && !r.validation.reasons.empty()) {
        QStringList reasons;
        for (const auto& why : r.validation.reasons) reasons << QString::fromStdString(why);
        item->setToolTip(reasons.join(QLatin1Char('\n')));
      }
      table_->setItem(row, col, item);
    }
  }
}

void HistoryView::fillCharts() {
  const auto drift = history::driftOf(records_);
  for (auto* s : series_) s->clear();
  constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo[3] = {kInf, kInf, kInf}, hi[3] = {-kInf, -kInf, -kInf};  // per value axis
  qint64 first = std::numeric_limits<qint64>::max(), last = std::numeric_limits<qint64>::min();
  auto add = [&](int series, int axis, qint64 t, double v) {
    series_[series]->append(static_cast<double>(t), v);
    lo[axis] = std::min(lo[axis], v);
    hi[axis] = std::max(hi[axis], v);
  };
  for (const auto& p : drift) {
    const qint64 t = msSinceEpoch(p.recordedUtc);
    first = std::min(first, t);
    last = std::max(last, t);
    for (int axis = 0; axis < 3; ++axis) add(axis, 0, t, p.hardIron(axis));
    add(3, 1, t, p.fieldStrength);
    add(4, 2, t, p.predictedHeadingErrorDeg);
    if (p.headingRmsDeg) add(5, 2, t, *p.headingRmsDeg);
    if (p.headingMaxDeg) add(6, 2, t, *p.headingMaxDeg);
  }
  if (drift.empty()) return;
  // A day either side, so one record or records of one day still get a readable axis.
  constexpr qint64 kDayMs = 24 * 3600 * 1000LL;
  for (QChartView* view : {driftView_, headingView_}) {
    if (auto* x = qobject_cast<QDateTimeAxis*>(view->chart()->axes(Qt::Horizontal).value(0)))
      x->setRange(QDateTime::fromMSecsSinceEpoch(first - kDayMs, Qt::UTC),
                  QDateTime::fromMSecsSinceEpoch(last + kDayMs, Qt::UTC));
  }
  for (int axis = 0; axis < 3; ++axis) {
    auto* y = qobject_cast<QValueAxis*>(axes_[axis]);
    if (!y || !(lo[axis] <= hi[axis])) continue;
    const double pad = std::max(0.1, 0.08 * (hi[axis] - lo[axis]));
    y->setRange(lo[axis] - pad, hi[axis] + pad);
    y->applyNiceNumbers();
  }
}

QXYSeries* HistoryView::series(const QString& name) const {
  for (auto* s : series_)
    if (s->name() == name) return s;
  return nullptr;
}

QString HistoryView::statusText() const { return status_->text(); }

void HistoryView::updateRollbackButton() {
  const int row = table_->currentRow();
  const bool selected =
      row >= 0 && row < static_cast<int>(records_.size()) && !table_->selectedItems().isEmpty();
  const bool linked = session_ && session_->link(DeviceRole::Ahrs);
  rollback_->setEnabled(selected && linked && !watcher_.isRunning() &&
                        records_[row].validation.pass);
  if (!selected)
    rollback_->setToolTip(tr("Select the record whose calibration to restore."));
  else if (!records_[row].validation.pass)
    rollback_->setToolTip(tr("This calibration did not pass validation: it is never written."));
  else if (!linked)
    rollback_->setToolTip(tr("Connect the AHRS first."));
  else
    rollback_->setToolTip(QString());
}

void HistoryView::rollback() {
  const int row = table_->currentRow();
  DeviceLink* link = session_ ? session_->link(DeviceRole::Ahrs) : nullptr;
  if (watcher_.isRunning() || row < 0 || row >= static_cast<int>(records_.size()) || !link) return;
  const auto& record = records_[row];
  const auto answer = QMessageBox::question(
      this, tr("Roll back"),
      tr("Write the calibration of record %1 (%2) to %3? The device's present calibration is "
         "replaced once the written one reads back correctly.")
          .arg(record.id)
          .arg(QString::fromStdString(record.recordedUtc))
          .arg(QString::fromStdString(link->identity())));
  if (answer != QMessageBox::Yes) return;
  pending_ = std::make_shared<Outcome>();
  pending_->original = record;
  pending_->link = link;
  rollback_->setEnabled(false);
  status_->setText(tr("Writing record %1 to the device...").arg(record.id));
  watcher_.setFuture(QtConcurrent::run([out = pending_] {
    try {
      out->result = out->link->writeCalibration(out->original.calibration.fit.calibration, true);
      out->readBack = out->link->readCalibration(out->readBackWhy);
    } catch (const std::exception& e) {
      out->error = e.what();
    }
  }));
}

void HistoryView::rollbackDone() {
  const Outcome& o = *pending_;
  device::WriteResult result = o.result;
  if (!o.error.empty()) {
    result.failure = device::WriteFailure::LinkError;
    result.reason = o.error;
  }
  const Calibration& written = o.original.calibration.fit.calibration;
  double difference = 0;
  if (result.ok() && o.readBack) {
    difference = largestDifference(written, *o.readBack);
    if (difference > kReadBackTolerance) {
      result.failure = device::WriteFailure::ReadBackMismatch;
      result.reason = "read back differs from the record by " + std::to_string(difference);
    }
  }
  history::HistoryRecord r = o.original;
  r.kind = "rollback";
  r.recordedUtc.clear();
  r.rollbackOf = o.original.id;
  r.device.protocol = o.link->choice().protocol.toStdString();
  takeWrittenIdentity(result.steps, r.device);
  r.operatorName = QSettings().value(QStringLiteral("report/operator")).toString().toStdString();
  r.station = historyStation().toStdString();
  r.report = "rollback of record " + std::to_string(o.original.id) + " to " + o.link->identity();
  r.writeBack = result.ok() ? "verified"
                            : std::string("failed: ") + device::failureName(result.failure) + ": " +
                                  result.reason;
  r.writeBackTrace.clear();
  for (const auto& step : result.steps)
    r.writeBackTrace += (r.writeBackTrace.empty() ? "" : "\n") + step;
  if (o.readBack)
    r.writeBackTrace += "\nread back: largest difference " + std::to_string(difference);
  else
    r.writeBackTrace += "\nread back: not available (" + o.readBackWhy + ")";
  QString recorded;
  try {
    auto store = history::HistoryStore::open(database_.toStdString(), true);
    recorded = tr("recorded as record %1").arg(store.add(r));
  } catch (const std::exception& e) {
    recorded = tr("not recorded: %1").arg(QString::fromStdString(e.what()));
  }
  reload();
  selectSerial(QString::fromStdString(o.original.device.serial));
  status_->setText(result.ok()
                       ? tr("<b style='color:#2ca02c'>Rolled back to record %1: written and "
                            "verified</b>; %2.")
                             .arg(o.original.id)
                             .arg(recorded)
                       : tr("<b style='color:#d62728'>Rollback failed (%1):</b> %2. The device "
                            "keeps its previous calibration; %3.")
                             .arg(QString::fromLatin1(device::failureName(result.failure)),
                                  QString::fromStdString(result.reason).toHtmlEscaped(), recorded));
  emit rollbackFinished(result.ok());
}

}  // namespace magcal::ui
