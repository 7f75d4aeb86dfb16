#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent>

#include "ui/device_link.h"
#include "ui/device_session.h"
#include "ui/wizard/figure_table.h"
#include "ui/wizard/pages.h"
#include "ui/worker_priority.h"

namespace magcal::ui {

struct VerifyPage::Outcome {
  std::optional<StoredCalibrationCheck> check;
  std::string readError;  ///< the device did not answer (not: holds no calibration)
  std::string error;      ///< the fit threw
};

namespace {

QTableWidgetItem* cell(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

QString number(double v, int digits) { return QString::number(v, 'f', digits); }

}  // namespace

VerifyPage::VerifyPage(WizardState& state)
    : s_(state),
      verdict_(new QLabel(this)),
      figures_(new QTableWidget(6, 2, this)),
      busy_(new QProgressBar(this)),
      retry_(new QPushButton(tr("Read the device again"), this)) {
  setTitle(tr("Verify the device's calibration"));
  setSubTitle(
      tr("The calibration the device holds is read back and judged on the samples just "
         "recorded, against a fresh fit of them. Nothing is written to the device."));
  verdict_->setObjectName(QStringLiteral("verifyVerdict"));
  verdict_->setWordWrap(true);
  verdict_->setTextFormat(Qt::RichText);
  verdict_->setMinimumHeight(5 * verdict_->fontMetrics().lineSpacing() + 4);
  busy_->setRange(0, 0);
  figures_->setHorizontalHeaderLabels(
      {tr("stored on the device"), tr("fresh fit of these samples")});
  figures_->setVerticalHeaderLabels({tr("hard iron b (uT)"), tr("|B| R (uT)"),
                                     tr("residual on these samples, RMS"),
                                     tr("heading difference, level, RMS"),
                                     tr("predicted heading error (1 sigma)"), tr("samples")});
  setUpFigureTable(figures_, true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(busy_);
  layout->addWidget(verdict_);
  layout->addWidget(figures_);
  layout->addWidget(retry_, 0, Qt::AlignLeft);
  layout->addStretch(1);
  connect(retry_, &QPushButton::clicked, this, &VerifyPage::start);
  connect(&watcher_, &QFutureWatcher<void>::finished, this, &VerifyPage::finished);
}

void VerifyPage::initializePage() { start(); }

void VerifyPage::cleanupPage() { watcher_.waitForFinished(); }

void VerifyPage::start() {
  if (watcher_.isRunning()) return;
  s_.verification.reset();
  s_.verificationError.clear();
  DeviceLink* link = s_.session->link(DeviceRole::Ahrs);
  if (!link) {
    verdict_->setText(
        tr("<b style='color:#d62728'>The AHRS is not connected.</b> Reconnect it "
           "and read again."));
    emit completeChanged();
    return;
  }
  s_.deviceIdentity = QString::fromStdString(link->identity());
  busy_->show();
  retry_->setEnabled(false);
  verdict_->setText(
      tr("Reading the device's calibration and fitting %1 samples...").arg(s_.raw.size()));
  pending_ = std::make_shared<Outcome>();
  const FitOptions options =
      wizardFitOptions(s_.expected.totalUt, s_.expected.dipDeg, s_.acc, s_.stream);
  StoredCalibrationLimits limits;
  limits.headingLimitDeg = s_.settings.validateRmsLimitDeg;
  // The link outlives the worker: the page waits for it before it is left (cleanupPage).
  watcher_.setFuture(QtConcurrent::run(
      [link, raw = s_.raw, options, limits, dip = s_.expected.dipDeg, out = pending_] {
        lowerCurrentThreadPriority();
        try {
          std::string why;
          bool holdsNone = false;
          const auto stored = link->readCalibration(why, &holdsNone);
          if (!stored && !holdsNone) {
            out->readError = why;
            return;
          }
          const FitResult fresh = fitCalibration(raw, options);
          out->check = checkStoredCalibration(stored, raw, fresh, dip, limits);
        } catch (const std::exception& e) {
          out->error = e.what();
        }
      }));
}

void VerifyPage::finished() {
  busy_->hide();
  retry_->setEnabled(true);
  const Outcome& o = *pending_;
  if (!o.readError.empty() || !o.error.empty()) {
    s_.verificationError = QString::fromStdString(o.readError.empty() ? o.error : o.readError);
    verdict_->setText((o.readError.empty()
                           ? tr("<b style='color:#d62728'>The check failed:</b> %1")
                           : tr("<b style='color:#d62728'>The device's calibration could not "
                                "be read:</b> %1"))
                          .arg(s_.verificationError.toHtmlEscaped()));
    emit completeChanged();
    return;
  }
  const StoredCalibrationCheck& c = *o.check;
  s_.verification = c;
  const Calibration& f = c.fresh.calibration;
  auto vec = [](const Eigen::Vector3d& v) {
    return QStringLiteral("(%1, %2, %3)").arg(number(v.x(), 2), number(v.y(), 2), number(v.z(), 2));
  };
  const QString none = tr("none (factory state)");
  figures_->setItem(0, 0, cell(c.stored ? vec(c.stored->hardIron) : none));
  figures_->setItem(0, 1, cell(vec(f.hardIron)));
  figures_->setItem(1, 0, cell(c.stored ? number(c.stored->fieldStrength, 2) : QString()));
  figures_->setItem(1, 1, cell(number(f.fieldStrength, 2)));
  figures_->setItem(
      2, 0,
      cell(c.stored ? QStringLiteral("%1 uT (%2 %)")
                          .arg(number(c.storedResidualRms, 3), number(c.storedResidualPercent, 2))
                    : QString()));
  figures_->setItem(
      2, 1,
      cell(QStringLiteral("%1 uT (%2 %)")
               .arg(number(c.fresh.residualRms, 3), number(c.fresh.residualRmsPercent, 2))));
  figures_->setItem(
      3, 0,
      cell(c.stored ? QStringLiteral("%1 deg").arg(number(c.headingDifferenceDeg, 2)) : QString()));
  figures_->setItem(3, 1, cell(tr("(the comparison)")));
  figures_->setItem(4, 0, cell(QString()));
  figures_->setItem(
      4, 1, cell(QStringLiteral("%1 deg").arg(number(c.fresh.predictedHeadingErrorDeg, 2))));
  figures_->setItem(5, 0, cell(QString()));
  figures_->setItem(5, 1, cell(QString::number(s_.raw.size())));
  QString text;
  switch (c.verdict) {
    case StoredVerdict::Keep:
      text = tr("<b style='color:#2ca02c'>KEEP</b> the calibration the device holds.");
      break;
    case StoredVerdict::Recalibrate:
      text =
          tr("<b style='color:#d62728'>RECALIBRATE</b>: the calibration the device holds no "
             "longer fits this unit.");
      break;
    case StoredVerdict::Undetermined:
      text =
          tr("<b style='color:#b07000'>CANNOT TELL</b>: these samples do not determine a "
             "calibration.");
      break;
  }
  for (const auto& r : c.reasons)
    text += QStringLiteral("<br>- ") + QString::fromStdString(r).toHtmlEscaped();
  text += tr("<br><small>Nothing was written to the device.</small>");
  verdict_->setText(text);
  emit completeChanged();
}

QString VerifyPage::verdictText() const { return verdict_->text(); }

bool VerifyPage::isComplete() const { return s_.verification.has_value(); }

}  // namespace magcal::ui
