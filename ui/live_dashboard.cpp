#include "ui/live_dashboard.h"

#include <cmath>

#include <QAbstractButton>
#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSplitter>
#include <QStandardPaths>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include "core/heading/angles.h"
#include "ui/device_session.h"
#include "ui/point_cloud_view.h"
#include "ui/recording_summary.h"
#include "ui/sample_math.h"
#include "ui/time_chart.h"

namespace magcal::ui {

namespace {
constexpr double kChartWindow = 60.0;   // s of history in the time charts
constexpr double kPairTolerance = 0.1;  // s: reference samples further apart are not interpolated
// The time charts draw at most one point per kChartSpacing per series: a 60 s window is then
// 600 points, one per pixel of a 600 px wide chart. Qt Charts recomputes every point of a series
// (and a stroked outline of a line) at each update, so a refresh costs in proportion: with 0.05 s
// (two points per pixel) one pass refreshing and painting the |B| and dip charts took 12.3 ms
// mean, 18.9 ms p99 and 25.4 ms at most, with 0.1 s 6.9 / 9.4 / 13.7 ms (bench_charts,
// BM_ChartPass, on a core of its own).
constexpr double kChartSpacing = 1.0 / 10.0;  // s
// "Error against heading" has heading, not time, on x: the newest kErrorScatterPoints pairs stay
// and older ones are dropped. 5000 pairs are 100 s at the 50 Hz the pairing produces: more than
// one full turntable sweep (12 steps of 5 s). Qt Charts draws each scatter point as its own
// graphics item, so the bound is also what that tab costs to redraw.
constexpr int kErrorScatterPoints = 5000;
// One frame clock for the 3-D view and the charts, kLiveFrameMs apart each: a pass renders the
// view or refreshes one visible chart (a tab shows at most two), never two of them, so the
// longest pass is the costliest single one. Measured in ui_live_soak_test (Xvfb + llvmpipe,
// docs/workstation.md "One-hour live run"): the rare passes over 45 ms were chart refreshes whose
// axis range change re-laid out the chart (tick labels, every series' geometry and outline).
// Refreshing the |B| and dip charts one per pass instead of both together: mean 3.4 ms, p99 5.1,
// at most 11.4 ms with kChartSpacing 0.1 s (bench_charts). 10 frames a second still shows a 100 Hz
// stream moving smoothly enough to read |B|, dip and heading; dragging the 3-D view renders
// through VTK's interactor at its own rate.
constexpr int kLiveFrameMs = 100;
constexpr int kFramePasses = 3;  // the view, then each of the (at most two) charts on screen
}  // namespace

LiveDashboard::LiveDashboard(QWidget* parent) : QWidget(parent), pairing_(kPairTolerance) {
  view_ = new PointCloudView(this);
  field_ = new TimeChart(tr("Field magnitude |B|"), tr("time (s)"), tr("|B| (uT)"), this);
  dip_ = new TimeChart(tr("Dip angle"), tr("time (s)"), tr("dip (deg)"), this);
  heading_ = new TimeChart(tr("Heading"), tr("time (s)"), tr("heading (deg)"), this);
  error_ = new TimeChart(tr("Heading error (AHRS - reference)"), tr("time (s)"), tr("error (deg)"),
                         this);
  errorVsHeading_ = new TimeChart(tr("Heading error against heading"),
                                  tr("reference heading (deg)"), tr("error (deg)"), this);
  fieldSeries_ = field_->addSeries(tr("calibrated |B|"));
  fieldExpected_ = field_->addSeries(tr("expected (WMM)"));
  dipSeries_ = dip_->addSeries(tr("dip"));
  dipExpected_ = dip_->addSeries(tr("expected (WMM)"));
  headAhrs_ = heading_->addSeries(tr("AHRS (calibrated)"));
  headRef_ = heading_->addSeries(tr("reference"));
  errSeries_ = error_->addSeries(tr("error"));
  errVsHead_ = errorVsHeading_->addSeries(tr("error"), true);
  for (auto* c : {field_, dip_, heading_, error_}) {
    c->setWindow(kChartWindow);
    c->setMinSpacing(kChartSpacing);
  }
  setExpectedField(expected_);  // the WMM lines, once there is data to span
  heading_->setFixedY(0, 360);
  errorVsHeading_->setFixedX(0, 360);
  errorVsHeading_->setMaxPoints(kErrorScatterPoints);

  tabs_ = new QTabWidget(this);
  for (auto* c : {field_, dip_, heading_, error_}) c->setMinimumHeight(200);
  auto* fieldTab = new QSplitter(Qt::Vertical);
  fieldTab->addWidget(field_);
  fieldTab->addWidget(dip_);
  auto* headingTab = new QSplitter(Qt::Vertical);
  headingTab->addWidget(heading_);
  headingTab->addWidget(error_);
  tabs_->addTab(fieldTab, tr("|B| and dip"));
  tabs_->addTab(headingTab, tr("Heading"));
  tabs_->addTab(errorVsHeading_, tr("Error vs heading"));

  summary_ = new QLabel(this);
  summary_->setTextFormat(Qt::RichText);
  calibrationLabel_ = new QLabel(this);
  calibrationLabel_->setWordWrap(true);
  window_ = new QDoubleSpinBox(this);
  window_->setRange(1, 3600);
  window_->setValue(30);
  window_->setSuffix(tr(" s"));
  connect(window_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double v) { stats_.setWindow(v); });
  // Error binned by reference heading: one column per 30 deg bin keeps the table short.
  bins_ = new QTableWidget(3, LiveStatistics::kBins, this);
  bins_->setVerticalHeaderLabels({tr("n"), tr("mean (deg)"), tr("RMS (deg)")});
  QStringList headings;
  for (int b = 0; b < LiveStatistics::kBins; ++b)
    headings << QString::number(b * 30) + QChar(0x00B0);
  bins_->setHorizontalHeaderLabels(headings);
  bins_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  bins_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  bins_->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  bins_->setFixedHeight(bins_->horizontalHeader()->sizeHint().height() +
                        3 * bins_->verticalHeader()->defaultSectionSize() + 6);
  bins_->setToolTip(tr("Heading error binned by reference heading (bin centres)"));

  // Record / replay: one line, so a field engineer sees which file and how much is in it.
  record_ = new QPushButton(tr("Record..."), this);
  record_->setCheckable(true);
  record_->setToolTip(tr("Record both raw streams into a crash-safe recording file"));
  replay_ = new QPushButton(tr("Replay..."), this);
  replay_->setToolTip(tr("Play a recording back into the dashboard instead of the devices"));
  speed_ = new QComboBox(this);
  speed_->addItem(tr("real time"), 1.0);
  speed_->addItem(tr("4x"), 4.0);
  speed_->addItem(tr("16x"), 16.0);
  speed_->addItem(tr("as fast as possible"), 0.0);
  speed_->setToolTip(tr("Replay speed"));
  recordStatus_ = new QLabel(this);
  recordStatus_->setTextFormat(Qt::RichText);
  recordStatus_->setWordWrap(true);
  connect(record_, &QPushButton::clicked, this, &LiveDashboard::recordClicked);
  connect(replay_, &QPushButton::clicked, this, &LiveDashboard::replayClicked);
  auto* recordRow = new QHBoxLayout;
  recordRow->addWidget(record_);
  recordRow->addWidget(replay_);
  recordRow->addWidget(speed_);
  recordRow->addWidget(recordStatus_, 1);

  auto* statsBox = new QWidget(this);
  auto* statsLayout = new QGridLayout(statsBox);
  statsLayout->addLayout(recordRow, 0, 0, 1, 2);
  statsLayout->addWidget(new QLabel(tr("Statistics window"), statsBox), 1, 0);
  statsLayout->addWidget(window_, 1, 1);
  statsLayout->addWidget(summary_, 2, 0, 1, 2);
  statsLayout->addWidget(calibrationLabel_, 3, 0, 1, 2);
  statsLayout->addWidget(bins_, 4, 0, 1, 2);

  statsBox->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Maximum);
  auto* right = new QWidget;
  auto* rightLayout = new QVBoxLayout(right);
  rightLayout->setContentsMargins(0, 0, 0, 0);
  rightLayout->addWidget(tabs_, 1);
  rightLayout->addWidget(statsBox);
  right->setMinimumWidth(520);
  view_->setMinimumSize(420, 360);
  auto* split = new QSplitter(Qt::Horizontal, this);
  split->addWidget(view_);
  split->addWidget(right);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  split->setChildrenCollapsible(false);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(split);

  auto* timer = new QTimer(this);
  timer->setInterval(250);
  connect(timer, &QTimer::timeout, this, &LiveDashboard::refreshStatistics);
  connect(timer, &QTimer::timeout, this, &LiveDashboard::refreshRecordStatus);
  timer->start();
  view_->setExternalFrameClock(true);
  for (auto* c : allCharts()) c->setAutoRefresh(false);
  auto* frame = new QTimer(this);
  frame->setInterval(kLiveFrameMs / kFramePasses);
  connect(frame, &QTimer::timeout, this, [this, pass = 0]() mutable {
    pass = (pass + 1) % kFramePasses;
    if (pass == 0) {
      view_->renderPending();
      return;
    }
    int shown = 0;  // the pass-th chart on screen, if there is one
    for (auto* c : allCharts())
      if (c->isVisible() && ++shown == pass) return c->refresh();
  });
  frame->start();
  setCalibration(calibration_, tr("none (identity)"));
  view_->setCalibration(std::nullopt);  // nothing fitted yet: no ellipsoid to draw
  refreshStatistics();
}

void LiveDashboard::setHeadingCorrection(std::optional<neural::HeadingModel> model) {
  liveHeading_.setCorrection(std::move(model));
}

void LiveDashboard::setCalibration(const Calibration& calibration, const QString& source) {
  calibration_ = calibration;
  liveHeading_.setCalibration(calibration);
  liveHeading_.setCorrection(
      std::nullopt);  // a correction belongs to the calibration it was trained on
  view_->setUnit(QString::fromStdString(calibration.unit));
  view_->setCalibration(calibration);
  const auto& b = calibration.hardIron;
  calibrationLabel_->setText(tr("Calibration: %1. Hard iron (%2, %3, %4) %5, R = %6 %5")
                                 .arg(source)
                                 .arg(b.x(), 0, 'f', 2)
                                 .arg(b.y(), 0, 'f', 2)
                                 .arg(b.z(), 0, 'f', 2)
                                 .arg(QString::fromStdString(calibration.unit))
                                 .arg(calibration.fieldStrength, 0, 'f', 2));
}

void LiveDashboard::setExpectedField(const ExpectedField& field) {
  expected_ = field;
  field_->setLevel(fieldExpected_, expected_.totalUt);
  dip_->setLevel(dipExpected_, expected_.dipDeg);
  liveHeading_.setDeclination(field.declinationDeg);
}

void LiveDashboard::clear() {
  view_->clear();
  for (auto* c : allCharts()) c->clearAll();
  stats_.clear();
  t0_ = -1.0;
  ahrsCount_ = pairedCount_ = refCount_ = decimate_ = 0;
  pairing_.clear();
  liveHeading_.reset();
}

void LiveDashboard::addSamples(DeviceRole role, const std::vector<Sample>& samples) {
  for (const auto& s : samples) {
    if (t0_ < 0) t0_ = s.hostTime;
    const double t = s.hostTime - t0_;
    if (role == DeviceRole::Reference) {
      ++refCount_;
      if (auto h = reportedHeading(s)) {
        pairing_.addReference(s.hostTime, *h);
        heading_->append(headRef_, t, *h);
      }
      continue;
    }
    ++ahrsCount_;
    if (s.mag) {
      // The cloud keeps every sample; charts take every 2nd so 100 Hz stays cheap to draw.
      view_->appendRaw(*s.mag);
      view_->setCurrent(*s.mag);
    }
    // Every sample goes through the tilt filter; the charts take every 2nd.
    std::optional<double> h;
    if (s.mag && s.acc)
      if (auto live = liveHeading_.update(std::isfinite(s.deviceTime) ? s.deviceTime : s.hostTime,
                                          *s.mag, *s.acc, s.gyr))
        h = live->correctedDeg;
    if (++decimate_ % 2) continue;
    if (auto f = fieldMagnitude(s, calibration_)) field_->append(fieldSeries_, t, *f);
    if (auto d = dipDeg(s, calibration_)) dip_->append(dipSeries_, t, *d);
    if (!h) h = reportedHeading(s);
    if (!h) continue;
    heading_->append(headAhrs_, t, *h);
    pairing_.addAhrs(s.hostTime, *h);
  }
  for (const auto& p : pairing_.take()) {
    const double t = p.time - t0_;
    error_->append(errSeries_, t, p.errorDeg);
    errorVsHeading_->append(errVsHead_, p.refDeg, p.errorDeg);
    stats_.add(t, p.refDeg, p.errorDeg);
    ++pairedCount_;
  }
}

void LiveDashboard::refreshStatistics() {
  const ErrorStats w = stats_.windowStats();
  summary_->setText(
      tr("<b>Heading error over the last %1 s</b>: mean %2 deg, RMS %3 deg, max %4 deg "
         "(%5 paired samples)")
          .arg(stats_.window(), 0, 'f', 0)
          .arg(w.mean, 0, 'f', 2)
          .arg(w.rms, 0, 'f', 2)
          .arg(w.maxAbs, 0, 'f', 2)
          .arg(w.count));
  for (int b = 0; b < LiveStatistics::kBins; ++b) {
    const ErrorStats s = stats_.binStats(b);
    auto set = [&](int col, const QString& text) {
      auto* item = bins_->item(col - 1, b);
      if (!item) bins_->setItem(col - 1, b, item = new QTableWidgetItem);
      item->setText(text);
    };
    set(1, QString::number(s.count));
    set(2, s.count ? QString::number(s.mean, 'f', 2) : QStringLiteral("-"));
    set(3, s.count ? QString::number(s.rms, 'f', 2) : QStringLiteral("-"));
  }
}

}  // namespace magcal::ui

namespace magcal::ui {

void LiveDashboard::attachSession(DeviceSession* session) {
  session_ = session;
  refreshRecordStatus();
}

void LiveDashboard::startRecording(const QString& path) {
  if (!session_) return;
  // Samples read before the recorder is attached are shown first and then cleared, so the
  // dashboard's counts and statistics describe what the file holds.
  session_->flush();
  clear();
  recordedSummary_.clear();
  session_->startRecording(path);
  refreshRecordStatus();
}

void LiveDashboard::stopRecording() {
  if (!session_ || !session_->recording()) return;
  const QString path = session_->recordingPath();
  session_->stopRecording();
  session_->flush();  // what was recorded but not yet shown
  try {
    const RecordingSummary r = summarizeRecording(path.toStdString());
    const double seconds = r.ports.empty() ? 0.0 : r.ports[0].lastTime - r.ports[0].firstTime;
    recordedSummary_ = tr("Recorded <b>%1</b>: AHRS %2 samples, reference %3 samples (%4 s)")
                           .arg(QFileInfo(path).fileName().toHtmlEscaped())
                           .arg(r.ports.size() > 0 ? r.ports[0].samples : 0)
                           .arg(r.ports.size() > 1 ? r.ports[1].samples : 0)
                           .arg(seconds, 0, 'f', 1);
  } catch (const std::exception& e) {
    recordedSummary_ =
        tr("Recording %1 cannot be read back: %2")
            .arg(path.toHtmlEscaped(), QString::fromStdString(e.what()).toHtmlEscaped());
  }
  refreshRecordStatus();
}

void LiveDashboard::startReplay(const QString& path, double speed) {
  if (!session_) return;
  if (session_->recording()) stopRecording();
  clear();
  recordedSummary_.clear();
  const int i = speed_->findData(speed);
  if (i >= 0) speed_->setCurrentIndex(i);  // the combo shows the speed actually used
  session_->startReplay(path, speed);
  refreshRecordStatus();
}

QString LiveDashboard::recordStatusText() const { return recordStatus_->text(); }

void LiveDashboard::recordingFailed(const QString& message) {
  stopRecording();  // the file keeps what was written; the dashboard keeps what it shows
  recordedSummary_ =
      tr("<b style='color:#d62728'>Recording stopped</b>: %1").arg(message.toHtmlEscaped()) +
      (recordedSummary_.isEmpty() ? QString() : QStringLiteral("<br>") + recordedSummary_);
  refreshRecordStatus();
  // Not modal: streaming and the 3-D view go on while the message is up.
  auto* box = new QMessageBox(QMessageBox::Warning, tr("Recording stopped"), message,
                              QMessageBox::Close, this);
  auto* elsewhere = box->addButton(tr("Record to another file..."), QMessageBox::AcceptRole);
  box->setAttribute(Qt::WA_DeleteOnClose);
  connect(box, &QMessageBox::buttonClicked, this, [this, elsewhere](QAbstractButton* b) {
    if (b == elsewhere) recordClicked();
  });
  box->setModal(false);  // open() would make it window-modal: the window would take no input
  box->show();
}

void LiveDashboard::refreshRecordStatus() {
  if (session_ && session_->recording()) {
    const QString failure = session_->recordingFailure();
    if (!failure.isEmpty()) {
      recordingFailed(failure);
      return;
    }
  }
  const bool recording = session_ && session_->recording();
  record_->setEnabled(session_ != nullptr);
  replay_->setEnabled(session_ != nullptr && !recording);
  record_->setChecked(recording);
  record_->setText(recording ? tr("Stop recording") : tr("Record..."));
  if (recording) {
    recordStatus_->setText(
        tr("<b style='color:#d62728'>&#9679; Recording</b> to <b>%1</b>: AHRS %2, reference %3 "
           "samples")
            .arg(QFileInfo(session_->recordingPath()).fileName().toHtmlEscaped())
            .arg(ahrsCount_)
            .arg(refCount_));
  } else if (session_ && session_->replaying()) {
    const QString file = QFileInfo(session_->replayPath()).fileName().toHtmlEscaped();
    recordStatus_->setText(
        session_->replayFinished()
            ? tr("Replay of <b>%1</b> finished: AHRS %2, reference %3 samples").arg(file)
            : tr("<b style='color:#1f77b4'>&#9654; Replaying</b> <b>%1</b>: AHRS %2, reference "
                 "%3 samples")
                  .arg(file));
    recordStatus_->setText(recordStatus_->text().arg(ahrsCount_).arg(refCount_));
  } else {
    recordStatus_->setText(recordedSummary_.isEmpty() ? tr("Not recording") : recordedSummary_);
  }
}

void LiveDashboard::recordClicked() {
  if (!session_) return;
  if (session_->recording()) {
    stopRecording();
    return;
  }
  const QString dir = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  const QString name = QStringLiteral("magcal-") +
                       QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss")) +
                       QStringLiteral(".magrec");
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Record both streams to"), QDir(dir).filePath(name),
                                   tr("MagCal recordings (*.magrec)"));
  if (path.isEmpty()) {
    refreshRecordStatus();
    return;
  }
  try {
    startRecording(path);
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot record"), QString::fromStdString(e.what()));
  }
  refreshRecordStatus();
}

void LiveDashboard::replayClicked() {
  if (!session_) return;
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Replay a recording"),
      QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation),
      tr("MagCal recordings (*.magrec);;All files (*)"));
  if (path.isEmpty()) return;
  try {
    startReplay(path, speed_->currentData().toDouble());
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot replay"), QString::fromStdString(e.what()));
  }
}

}  // namespace magcal::ui
