#include <QDateTime>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

#include "core/calibration/coverage.h"
#include "ui/device_link.h"
#include "ui/device_session.h"
#include "ui/point_cloud_view.h"
#include "ui/wizard/pages.h"

namespace magcal::ui {

namespace {

// Quick centre and radius of the raw cloud for live coverage: the real fit comes on the next page.
void roughSphere(const std::vector<Eigen::Vector3d>& raw, Eigen::Vector3d& centre, double& radius) {
  Eigen::Vector3d lo = raw.front(), hi = raw.front();
  for (const auto& r : raw) {
    lo = lo.cwiseMin(r);
    hi = hi.cwiseMax(r);
  }
  centre = (lo + hi) / 2;
  radius = 0;
  for (const auto& r : raw) radius += (r - centre).norm();
  radius /= raw.size();
}

// Which way the unit's body direction `d` points, in words a technician can follow.
QString describe(const Eigen::Vector3d& d) {
  QStringList parts;
  if (d.x() > 0.35) parts << CollectPage::tr("front");
  if (d.x() < -0.35) parts << CollectPage::tr("back");
  if (d.y() > 0.35) parts << CollectPage::tr("right side");
  if (d.y() < -0.35) parts << CollectPage::tr("left side");
  if (d.z() > 0.35) parts << CollectPage::tr("bottom");
  if (d.z() < -0.35) parts << CollectPage::tr("top");
  return parts.join(QStringLiteral(" + "));
}

}  // namespace

CollectPage::CollectPage(WizardState& state)
    : s_(state),
      view_(new PointCloudView(this)),
      figures_(new QLabel(this)),
      hint_(new QLabel(this)),
      deviceState_(new QLabel(this)),
      progress_(new QProgressBar(this)),
      forceButton_(new QPushButton(tr("Finish collection now"), this)),
      reconnect_(new QPushButton(tr("Reconnect AHRS"), this)) {
  setTitle(tr("2. Collect"));
  setSubTitle(
      tr("Rotate the unit slowly through every orientation. Red regions of the sphere have no "
         "samples yet, yellow one, green enough."));
  view_->setMinimumSize(560, 420);
  hint_->setWordWrap(true);
  figures_->setTextFormat(Qt::RichText);
  auto* side = new QVBoxLayout;
  side->addWidget(figures_);
  side->addWidget(progress_);
  side->addWidget(hint_);
  side->addWidget(deviceState_);
  side->addWidget(reconnect_);
  side->addWidget(forceButton_);
  side->addStretch(1);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(view_, 3);
  layout->addLayout(side, 2);
  reconnect_->hide();
  deviceState_->setWordWrap(true);
  deviceState_->setTextFormat(Qt::RichText);
  progress_->setFormat(tr("%p % of the target count"));
  connect(forceButton_, &QPushButton::clicked, this, &CollectPage::forceRequested);
  connect(reconnect_, &QPushButton::clicked, this, [this] {
    // The same device as before, also after an explicit disconnect (the link is gone then).
    if (auto c = s_.session->lastChoice(DeviceRole::Ahrs))
      s_.session->connectDevice(DeviceRole::Ahrs, *c);
  });
  auto* timer = new QTimer(this);
  timer->setInterval(250);
  connect(timer, &QTimer::timeout, this, &CollectPage::refreshFigures);
  timer->start();
}

void CollectPage::initializePage() {
  if (s_.session->simulatedScenario() != sim::Scenario::Tumble)
    s_.session->setSimulatedScenario(sim::Scenario::Tumble);
  acceptance_ = SampleAcceptance(s_.settings.collectTarget, s_.expected.totalUt);
  acc_.clear();
  stream_ = {};
  view_->clear();
  view_->setUnit(QStringLiteral("uT"));
  targetReached_ = forced_ = false;
  progress_->setRange(0, static_cast<int>(s_.settings.collectTarget));
  samplesConn_ = connect(s_.session, &DeviceSession::samplesArrived, this,
                         [this](DeviceRole role, const std::vector<Sample>& samples) {
                           if (role == DeviceRole::Ahrs) onSamples(samples);
                         });
  statusConn_ = connect(s_.session, &DeviceSession::statusChanged, this,
                        [this](DeviceRole role, const LinkStatus& st) {
                          if (role == DeviceRole::Ahrs) showDeviceState(st);
                        });
  lostAt_.clear();
  showDeviceState(s_.session->status(DeviceRole::Ahrs));
  refreshFigures();
}

void CollectPage::showDeviceState(const LinkStatus& st) {
  const bool lost = st.state == LinkState::Lost || st.state == LinkState::Disconnected;
  reconnect_->setVisible(lost);
  if (lost) {
    // The moment and the count are taken when the loss is first seen, so the text stays true.
    if (lostAt_.isEmpty()) {
      lostAt_ = QTime::currentTime().toString(QStringLiteral("HH:mm:ss"));
      keptAtLoss_ = accepted();
    }
    const QString what =
        st.state == LinkState::Lost ? tr("disconnected") : tr("closed (not connected)");
    QString text = tr("<b style='color:#d62728'>AHRS %1 at %2, %3 samples kept.</b> Reconnect "
                      "to go on; the count continues from %3.")
                       .arg(what, lostAt_)
                       .arg(keptAtLoss_);
    if (!st.detail.isEmpty())
      text += QStringLiteral("<br><small>%1</small>").arg(st.detail.toHtmlEscaped());
    deviceState_->setText(text);
  } else if (!lostAt_.isEmpty() &&
             (st.state == LinkState::Streaming || st.state == LinkState::ChecksumErrors)) {
    deviceState_->setText(tr("<span style='color:#2ca02c'>AHRS reconnected at %1; collection "
                             "resumed at %2 samples.</span>")
                              .arg(QTime::currentTime().toString(QStringLiteral("HH:mm:ss")))
                              .arg(keptAtLoss_));
    lostAt_.clear();
  } else if (lostAt_.isEmpty() && st.state != LinkState::Streaming &&
             st.state != LinkState::ChecksumErrors) {
    deviceState_->setText(tr("AHRS: %1").arg(toText(st.state)));
  } else if (st.state == LinkState::Streaming && deviceState_->text().startsWith(tr("AHRS: "))) {
    deviceState_->clear();
  }
}

QString CollectPage::deviceStateText() const { return deviceState_->text(); }

void CollectPage::cleanupPage() {
  disconnect(samplesConn_);
  disconnect(statusConn_);
}

void CollectPage::onSamples(const std::vector<Sample>& samples) {
  for (const auto& s : samples) {
    if (!s.mag) continue;
    // 20 min at 50 Hz: the gyroscope check's pairs need no more, and memory stays bounded.
    constexpr std::size_t kMaxStreamSamples = 60000;
    if (s.acc && s.gyr && std::isfinite(s.deviceTime) && stream_.time.size() < kMaxStreamSamples) {
      stream_.mag.push_back(*s.mag);
      stream_.accelerometer.push_back(*s.acc);
      stream_.gyroscope.push_back(*s.gyr);
      stream_.time.push_back(s.deviceTime);
    }
    view_->setCurrent(*s.mag);
    if (acceptance_.offer(*s.mag)) {
      view_->appendRaw(*s.mag);
      acc_.push_back(s.acc.value_or(Eigen::Vector3d::Constant(std::nan(""))));
    }
  }
}

void CollectPage::refreshFigures() {
  const auto& raw = acceptance_.accepted();
  progress_->setValue(static_cast<int>(std::min(raw.size(), s_.settings.collectTarget)));
  if (raw.size() < 10) {
    figures_->setText(tr("Accepted <b>%1</b> spaced samples (target %2, minimum spacing %3 uT). "
                         "Start rotating the unit.")
                          .arg(raw.size())
                          .arg(s_.settings.collectTarget)
                          .arg(acceptance_.minimumSpacing(), 0, 'f', 1));
    return;
  }
  Eigen::Vector3d centre;
  double radius;
  roughSphere(raw, centre, radius);
  std::vector<Eigen::Vector3d> centred;
  centred.reserve(raw.size());
  for (const auto& r : raw) centred.push_back(r - centre);
  const CoverageReport c = computeCoverage(centred, radius);
  gaps_ = c.gapsPercent;
  view_->setCoverage(c.regionCounts, radius, centre);
  auto mark = [](double v, double limit) {
    return QStringLiteral("<span style='color:%1'>%2 %</span>")
        .arg(v < limit ? QStringLiteral("#2ca02c") : QStringLiteral("#d62728"))
        .arg(v, 0, 'f', 1);
  };
  // One progress statement: what is counted, against which target, and the coverage gate; the
  // finer quality figures follow below it.
  figures_->setText(
      tr("Accepted <b>%1</b> spaced samples (target %2) - coverage <b>%3 %</b> of regions, "
         "gaps %4 (limit %5 %)<br><small>spacing %6 uT; variance %7 (limit 4.5 %), wobble %8 "
         "(limit 4 %), fit error %9 (limit 5 %), rough |B| %10 uT</small>")
          .arg(raw.size())
          .arg(s_.settings.collectTarget)
          .arg(c.fraction * 100, 0, 'f', 0)
          .arg(mark(c.gapsPercent, s_.settings.gapsLimitPercent))
          .arg(s_.settings.gapsLimitPercent, 0, 'f', 0)
          .arg(acceptance_.minimumSpacing(), 0, 'f', 1)
          .arg(mark(c.variancePercent, 4.5))
          .arg(mark(c.wobblePercent, 4.0))
          .arg(mark(c.fitErrorPercent, 5.0))
          .arg(radius, 0, 'f', 1));
  // Where to turn next: the empty region closest to the current direction needs the least motion.
  const Eigen::Vector3d now = centred.back().normalized();
  double best = -2;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  const int n = 400;
  for (int i = 0; i < n; ++i) {  // Fibonacci directions cover the sphere evenly
    const double z = 1 - 2 * (i + 0.5) / n, r = std::sqrt(1 - z * z), phi = i * 2.399963229728653;
    const Eigen::Vector3d d(r * std::cos(phi), r * std::sin(phi), z);
    if (c.regionCounts[static_cast<std::size_t>(coverageRegion(d))] > 0) continue;
    if (d.dot(now) > best) best = d.dot(now), target = d;
  }
  const bool wasReached = targetReached_;
  targetReached_ =
      raw.size() >= s_.settings.collectTarget && c.gapsPercent < s_.settings.gapsLimitPercent;
  if (targetReached_)
    hint_->setText(tr("<b style='color:#2ca02c'>Coverage target reached.</b> Press Next to fit."));
  else if (best > -2)
    hint_->setText(
        tr("<b>Turn next:</b> point the unit's %1 toward the field (north, %2 deg below the "
           "horizon); the red regions are missing.")
            .arg(describe(target))
            .arg(s_.expected.dipDeg, 0, 'f', 0));
  else
    hint_->setText(tr("Every region has samples; keep rotating until %1 samples are accepted.")
                       .arg(s_.settings.collectTarget));
  if (wasReached != targetReached_) emit completeChanged();
}

void CollectPage::forceRequested() {
  if (accepted() < 40) {
    QMessageBox::warning(
        this, tr("Too few samples"),
        tr("At least 40 samples are needed for any fit; %1 so far.").arg(accepted()));
    return;
  }
  forced_ = true;
  emit completeChanged();
}

bool CollectPage::isComplete() const { return targetReached_ || forced_; }

bool CollectPage::validatePage() {
  s_.raw = acceptance_.accepted();
  s_.acc = acc_;
  s_.acc.resize(s_.raw.size(), Eigen::Vector3d::Constant(std::nan("")));
  s_.collectionForced = forced_ && !targetReached_;
  s_.stream = stream_.time.empty() ? std::nullopt : std::optional(stream_);
  return true;
}

}  // namespace magcal::ui
