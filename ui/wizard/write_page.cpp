#include <QDateTime>
#include <QDir>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableWidget>
#include <QTextEdit>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <cstring>
#include <nlohmann/json.hpp>

#include "core/io/atomic_write.h"
#include "ui/device_link.h"
#include "ui/device_session.h"
#include "ui/wizard/pages.h"

namespace magcal::ui {

struct WritePage::Outcome {
  std::optional<Calibration> previous, readBack;
  std::string previousWhy, readBackWhy, error;
  device::WriteResult result;
};

namespace {

std::vector<std::uint8_t> networkBlob(const WizardState& s) {
  if (!s.models || s.models->network.empty() || s.chosenMethod != QLatin1String("network"))
    return {};
  const auto values = s.models->network.toDeviceArray().values;
  std::vector<std::uint8_t> bytes(values.size() * sizeof(float));
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}

nlohmann::json toJson(const Calibration& c) {
  nlohmann::json j;
  j["hard_iron"] = {c.hardIron.x(), c.hardIron.y(), c.hardIron.z()};
  j["soft_iron"] = nlohmann::json::array();
  for (int r = 0; r < 3; ++r)
    j["soft_iron"].push_back({c.softIron(r, 0), c.softIron(r, 1), c.softIron(r, 2)});
  j["field_strength"] = c.fieldStrength;
  j["unit"] = c.unit;
  return j;
}

}  // namespace

WritePage::WritePage(WizardState& state)
    : s_(state),
      writeButton_(new QPushButton(tr("Write calibration to the device"), this)),
      busy_(new QProgressBar(this)),
      compare_(new QTableWidget(13, 3, this)),
      log_(new QTextEdit(this)),
      result_(new QLabel(this)) {
  setTitle(tr("7. Write"));
  setSubTitle(tr(
      "Stage the calibration, read it back, compare, then commit. On any failure the device keeps "
      "its previous calibration, which is also saved to a file first."));
  busy_->setRange(0, 0);
  busy_->hide();
  compare_->setHorizontalHeaderLabels({tr("written"), tr("read back"), tr("difference")});
  QStringList rows{tr("hard iron x (uT)"), tr("hard iron y (uT)"), tr("hard iron z (uT)")};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) rows << tr("soft iron W%1%2").arg(r + 1).arg(c + 1);
  rows << tr("|B| R (uT)");
  compare_->setVerticalHeaderLabels(rows);
  compare_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  compare_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  compare_->verticalHeader()->setDefaultSectionSize(22);
  compare_->setMinimumHeight(compare_->horizontalHeader()->sizeHint().height() + 13 * 22 + 6);
  log_->setReadOnly(true);
  result_->setWordWrap(true);
  result_->setTextFormat(Qt::RichText);
  result_->setMinimumHeight(2 * result_->fontMetrics().lineSpacing() + 4);
  log_->setMinimumHeight(5 * log_->fontMetrics().lineSpacing());
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(writeButton_, 0, Qt::AlignLeft);
  layout->addWidget(busy_);
  layout->addWidget(result_);
  layout->addWidget(compare_, 2);
  layout->addWidget(log_, 1);
  connect(writeButton_, &QPushButton::clicked, this, &WritePage::write);
  connect(&watcher_, &QFutureWatcher<void>::finished, this, &WritePage::finished);
}

void WritePage::initializePage() {
  const bool allowed = s_.validationPassed || s_.validationOverridden;
  writeButton_->setEnabled(allowed && s_.fit);
  result_->setText(
      allowed
          ? tr("Ready to write the %1 calibration%2.")
                .arg(QString::fromStdString(toString(s_.fit->model)))
                .arg(s_.path == WizardPath::MagnetometerOnly
                         ? tr(" (magnetometer only: no heading correction without a reference)")
                     : s_.chosenMethod == QLatin1String("network") ? tr(" and the heading network")
                     : s_.chosenMethod == QLatin1String("deviation_table")
                         ? tr("; the chosen deviation table has no place on the device and goes "
                              "into the calibration file")
                         : tr("; validation chose no heading correction"))
          : tr("<b style='color:#d62728'>Validation has not passed: nothing can be written.</b>"));
}

void WritePage::write() {
  if (watcher_.isRunning() || !s_.fit) return;
  DeviceLink* link = s_.session->link(DeviceRole::Ahrs);
  if (!link) {
    result_->setText(tr(
        "<b style='color:#d62728'>The AHRS is not connected.</b> Reconnect it and write again."));
    return;
  }
  s_.deviceIdentity = QString::fromStdString(link->identity());
  writeButton_->setEnabled(false);
  busy_->show();
  result_->setText(tr("Writing..."));
  pending_ = std::make_shared<Outcome>();
  const Calibration cal = s_.fit->calibration;
  const bool allowed = s_.validationPassed || s_.validationOverridden;
  watcher_.setFuture(
      QtConcurrent::run([link, cal, allowed, blob = networkBlob(s_), out = pending_] {
        try {
          out->previous = link->readCalibration(out->previousWhy);
          out->result = link->writeCalibration(cal, allowed, blob);
          out->readBack = link->readCalibration(out->readBackWhy);
        } catch (const std::exception& e) {
          out->error = e.what();
        }
      }));
}

void WritePage::finished() {
  busy_->hide();
  writeButton_->setEnabled(true);
  const Outcome& o = *pending_;
  s_.previousCalibration = o.previous;
  if (o.previous) {
    // Saved before anything else is shown, so the operator can always restore it.
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(dir);
    s_.previousCalibrationFile =
        dir + QStringLiteral("/previous-calibration-%1.json")
                  .arg(QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss")));
    io::writeFileAtomically(s_.previousCalibrationFile.toStdString(), toJson(*o.previous).dump(2));
  }
  if (!o.error.empty()) {
    device::WriteResult r;
    r.failure = device::WriteFailure::LinkError;
    r.reason = o.error;
    s_.writeResult = r;
  } else {
    s_.writeResult = o.result;
  }
  s_.readBack = o.readBack;
  const auto& r = *s_.writeResult;
  QString log;
  for (const auto& step : r.steps) log += QString::fromStdString(step) + QLatin1Char('\n');
  if (!o.previous)
    log += tr("previous calibration could not be read: %1\n")
               .arg(QString::fromStdString(o.previousWhy));
  else
    log += tr("previous calibration saved to %1\n").arg(s_.previousCalibrationFile);
  log_->setPlainText(log);
  const Calibration& w = s_.fit->calibration;
  auto values = [](const Calibration& c) {
    std::vector<double> v{c.hardIron.x(), c.hardIron.y(), c.hardIron.z()};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) v.push_back(c.softIron(i, j));
    v.push_back(c.fieldStrength);
    return v;
  };
  const auto written = values(w);
  const auto back = o.readBack ? values(*o.readBack) : std::vector<double>(13, std::nan(""));
  for (int i = 0; i < 13; ++i) {
    compare_->setItem(i, 0, new QTableWidgetItem(QString::number(written[i], 'f', 5)));
    compare_->setItem(
        i, 1, new QTableWidgetItem(o.readBack ? QString::number(back[i], 'f', 5) : tr("n/a")));
    compare_->setItem(i, 2,
                      new QTableWidgetItem(
                          o.readBack ? QString::number(back[i] - written[i], 'g', 3) : QString()));
  }
  if (r.ok())
    result_->setText(
        tr("<b style='color:#2ca02c'>Written and verified.</b> Active generation %1; the read-back "
           "matches what was sent.")
            .arg(r.generation));
  else
    result_->setText(
        tr("<b style='color:#d62728'>Write failed (%1):</b> %2. The device keeps its previous "
           "calibration.")
            .arg(QString::fromLatin1(device::failureName(r.failure)),
                 QString::fromStdString(r.reason).toHtmlEscaped()));
  emit completeChanged();
}

bool WritePage::isComplete() const { return s_.writeResult && s_.writeResult->ok(); }

}  // namespace magcal::ui
