#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "ui/device_link.h"
#include "ui/device_session.h"
#include "ui/live_statistics.h"
#include "ui/sample_math.h"
#include "ui/time_chart.h"
#include "ui/wizard/pages.h"
#include "ui/worker_priority.h"

namespace magcal::ui {

HeadingDataPage::HeadingDataPage(WizardState& state)
    : s_(state),
      motion_(new QComboBox(this)),
      progress_(new QProgressBar(this)),
      bins_(new QTableWidget(1, 12, this)),
      status_(new QLabel(this)),
      startStop_(new QPushButton(tr("Start recording"), this)),
      headings_(
          new TimeChart(tr("Heading while recording"), tr("time (s)"), tr("heading (deg)"), this)),
      timer_(new QTimer(this)) {
  setTitle(tr("4. Heading data"));
  setSubTitle(
      tr("Record the AHRS and the reference while the unit turns through every heading: "
         "turntable steps of 30 deg, or a walk with turns."));
  motion_->addItem(tr("Turntable steps"), static_cast<int>(sim::Scenario::Turntable));
  motion_->addItem(tr("Walk with turns"), static_cast<int>(sim::Scenario::Walk));
  QStringList labels;
  for (int b = 0; b < 12; ++b) labels << QString::number(b * 30) + QChar(0x00B0);
  bins_->setHorizontalHeaderLabels(labels);
  bins_->setVerticalHeaderLabels({tr("samples")});
  bins_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  bins_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  bins_->setFixedHeight(bins_->horizontalHeader()->sizeHint().height() +
                        bins_->verticalHeader()->defaultSectionSize() + 6);
  status_->setWordWrap(true);
  status_->setTextFormat(Qt::RichText);
  status_->setMinimumHeight(2 * status_->fontMetrics().lineSpacing() + 4);
  headings_->addSeries(tr("AHRS (calibrated, magnetic)"));
  headings_->addSeries(tr("reference"));
  headings_->setFixedY(0, 360);
  headings_->setMinimumHeight(240);

  auto* row = new QHBoxLayout;
  row->addWidget(new QLabel(tr("Motion"), this));
  row->addWidget(motion_);
  row->addWidget(startStop_);
  row->addWidget(progress_, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(new QLabel(tr("Heading-bin coverage (reference heading, 30 deg bins):"), this));
  layout->addWidget(bins_);
  layout->addWidget(headings_, 1);
  layout->addWidget(status_);
  connect(startStop_, &QPushButton::clicked, this, [this] {
    if (recording_)
      stopRecording();
    else
      initializePage();
  });
  connect(motion_, qOverload<int>(&QComboBox::activated), this, [this] {
    if (!recording_) return;
    s_.session->setSimulatedScenario(static_cast<sim::Scenario>(motion_->currentData().toInt()));
  });
  timer_->setInterval(200);
  connect(timer_, &QTimer::timeout, this, &HeadingDataPage::tick);
  connect(&watcher_, &QFutureWatcher<void>::finished, this, [this] {
    if (!error_->isEmpty()) {
      status_->setText(tr("<b style='color:#d62728'>Cannot use this recording:</b> %1")
                           .arg(error_->toHtmlEscaped()));
    } else {
      s_.headingData = *pending_;
      const auto& a = s_.headingData->alignment;
      status_->setText(
          tr("<b>%1 s recorded</b>, %2 AHRS and %3 reference samples. Time offset between the "
             "streams: %4 ms (correlation %5, confidence %6%7).")
              .arg(lastTime_ - startTime_, 0, 'f', 1)
              .arg(s_.recording.t.size())
              .arg(s_.recording.tRef.size())
              .arg(a.offsetS * 1e3, 0, 'f', 1)
              .arg(a.correlation, 0, 'f', 3)
              .arg(a.confidence, 0, 'f', 2)
              .arg(a.valid ? QString() : tr(", not valid: no offset applied")));
    }
    emit completeChanged();
  });
}

void HeadingDataPage::initializePage() {
  if (watcher_.isRunning()) return;
  if (!recording_ && startTime_ < 0)
    motion_->setCurrentIndex(
        std::max(0, motion_->findData(static_cast<int>(s_.settings.headingMotion))));
  s_.recording = {};
  s_.recording.source = "wizard recording";
  s_.headingData.reset();
  binCounts_.fill(0);
  headings_->clearAll();
  headings_->setFixedX(0, s_.settings.headingSeconds);
  startTime_ = -1;
  recording_ = true;
  preview_ = evaluation::LiveHeading({}, s_.expected.declinationDeg);
  startStop_->setText(tr("Stop recording"));
  progress_->setRange(0, static_cast<int>(s_.settings.headingSeconds));
  progress_->setFormat(tr("%v of %m s"));
  status_->setText(tr("Recording... turn through every heading."));
  if (auto* l = s_.session->link(DeviceRole::Ahrs); l && l->simulated())
    s_.session->setSimulatedScenario(static_cast<sim::Scenario>(motion_->currentData().toInt()));
  disconnect(samplesConn_);
  samplesConn_ =
      connect(s_.session, &DeviceSession::samplesArrived, this, &HeadingDataPage::onSamples);
  timer_->start();
  emit completeChanged();
}

void HeadingDataPage::cleanupPage() {
  recording_ = false;
  disconnect(samplesConn_);
  timer_->stop();
  watcher_.waitForFinished();
}

void HeadingDataPage::onSamples(DeviceRole role, const std::vector<Sample>& samples) {
  if (!recording_) return;
  auto& rec = s_.recording;
  const Calibration cal = s_.fit ? s_.fit->calibration : Calibration{};
  for (const auto& s : samples) {
    // The first second is dropped: the rig (or the technician) has just changed its motion, and
    // the attitude filter would start on a jump.
    if (startTime_ < 0) startTime_ = s.hostTime + 1.0;
    lastTime_ = std::max(lastTime_, s.hostTime);
    const double t = s.hostTime - startTime_;
    if (t < 0) continue;
    if (role == DeviceRole::Reference) {
      const auto h = reportedHeading(s);
      if (!h || (!rec.tRef.empty() && t <= rec.tRef.back())) continue;
      rec.tRef.push_back(t);
      rec.refHeadingDeg.push_back(*h);
      ++binCounts_[static_cast<std::size_t>(LiveStatistics::binOf(*h))];
      if (rec.tRef.size() % 5 == 0) headings_->append(1, t, *h);
    } else {
      if (!s.mag || !s.acc || (!rec.t.empty() && t <= rec.t.back())) continue;
      rec.t.push_back(t);
      rec.mag.push_back(*s.mag);
      rec.acc.push_back(*s.acc);
      if (s.gyr) rec.gyr.push_back(*s.gyr);
      // The preview goes through the same steps as the dashboard and `magcal evaluate`.
      preview_.setCalibration(cal);
      const auto h = preview_.update(t, *s.mag, *s.acc, s.gyr);
      if (h && rec.t.size() % 5 == 0) headings_->append(0, t, h->magneticDeg);
    }
  }
}

void HeadingDataPage::tick() {
  for (int b = 0; b < 12; ++b) {
    auto* item = bins_->item(0, b);
    if (!item) bins_->setItem(0, b, item = new QTableWidgetItem);
    item->setText(QString::number(binCounts_[static_cast<std::size_t>(b)]));
    item->setBackground(binCounts_[static_cast<std::size_t>(b)] > 20 ? QColor(200, 235, 200)
                                                                     : QColor(245, 200, 200));
  }
  if (!recording_) return;
  const double elapsed = startTime_ < 0 ? 0 : std::max(0.0, lastTime_ - startTime_);
  progress_->setValue(static_cast<int>(elapsed));
  if (elapsed >= s_.settings.headingSeconds) stopRecording();
}

void HeadingDataPage::stopRecording() {
  if (!recording_) return;
  recording_ = false;
  timer_->stop();
  tick();
  disconnect(samplesConn_);
  startStop_->setText(tr("Record again"));
  auto& rec = s_.recording;
  if (rec.gyr.size() != rec.t.size()) rec.gyr.clear();
  status_->setText(tr("Aligning the streams and running the attitude filter..."));
  pending_ = std::make_shared<evaluation::HeadingData>();
  error_ = std::make_shared<QString>();
  evaluation::HeadingDataOptions options;
  options.declinationDeg = s_.expected.declinationDeg;
  const Calibration cal = s_.fit ? s_.fit->calibration : Calibration{};
  watcher_.setFuture(QtConcurrent::run([rec, cal, options, out = pending_, err = error_] {
    lowerCurrentThreadPriority();
    try {
      *out = evaluation::prepareHeadingData(rec, cal, options);
    } catch (const std::exception& e) {
      *err = QString::fromStdString(e.what());
    }
  }));
}

bool HeadingDataPage::isComplete() const {
  if (recording_ || !s_.headingData) return false;
  int filled = 0;
  for (int c : binCounts_) filled += c > 20;
  return filled >= s_.settings.headingBinsRequired;
}

}  // namespace magcal::ui
