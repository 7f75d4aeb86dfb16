#include <QCheckBox>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QProgressBar>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <limits>

#include "ui/wizard/figure_table.h"
#include "ui/wizard/pages.h"
#include "ui/worker_priority.h"

namespace magcal::ui {
namespace {

QTableWidgetItem* cell(const QString& text) {
  auto* item = new QTableWidgetItem(text);
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

}  // namespace

MagValidatePage::MagValidatePage(WizardState& state)
    : s_(state),
      verdict_(new QLabel(this)),
      figures_(new QTableWidget(6, 2, this)),
      busy_(new QProgressBar(this)),
      override_(new QCheckBox(
          tr("Write although validation failed (needs confirmation, recorded in the report)"),
          this)) {
  setTitle(tr("Validate on held-out samples"));
  setSubTitle(
      tr("Without a reference IMU the calibration is checked on samples the fit never saw: the "
         "fit is repeated on 80 % of them and judged on the other 20 %. Nothing is written to "
         "the device before this page passes."));
  verdict_->setObjectName(QStringLiteral("magVerdict"));
  verdict_->setWordWrap(true);
  verdict_->setTextFormat(Qt::RichText);
  verdict_->setMinimumHeight(5 * verdict_->fontMetrics().lineSpacing() + 4);
  busy_->setRange(0, 0);
  figures_->setHorizontalHeaderLabels({tr("before calibration (raw)"), tr("after calibration")});
  figures_->setVerticalHeaderLabels(
      {tr("|B| spread, held-out (std / mean)"), tr("residual about the sphere, held-out RMS"),
       tr("heading error, level, RMS (predicted)"), tr("heading noise of one reading (held-out)"),
       tr("coverage of the sphere (all samples)"), tr("samples (training / held-out)")});
  setUpFigureTable(figures_, true);
  auto* note =
      new QLabel(tr("The heading pages are skipped on this path: with no reference heading, no "
                    "heading correction can be trained or judged. The heading figures here are "
                    "predicted from the magnetometer alone (level unit, expected dip)."),
                 this);
  note->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(busy_);
  layout->addWidget(verdict_);
  layout->addWidget(figures_);
  layout->addWidget(note);
  layout->addWidget(override_);
  layout->addStretch(1);
  connect(override_, &QCheckBox::clicked, this, [this](bool on) {
    if (on && QMessageBox::question(
                  this, tr("Write a calibration that failed validation?"),
                  tr("The held-out check is outside its limits. Write it to the device anyway? "
                     "The report will say so.")) != QMessageBox::Yes)
      override_->setChecked(false);
    s_.validationOverridden = override_->isChecked();
    emit completeChanged();
  });
  connect(&watcher_, &QFutureWatcher<void>::finished, this, &MagValidatePage::finished);
}

void MagValidatePage::initializePage() {
  s_.magValidation.reset();
  s_.validationPassed = s_.validationOverridden = false;
  s_.chosenMethod = QStringLiteral("none");  // no heading correction without a reference
  override_->setChecked(false);
  override_->setEnabled(false);
  if (!s_.fit || watcher_.isRunning()) return;
  busy_->show();
  verdict_->setText(tr("Fitting %1 training samples and checking the held-out ones...")
                        .arg(s_.raw.size() - s_.raw.size() / 5));
  pending_ = std::make_shared<MagnetometerValidation>();
  error_ = std::make_shared<QString>();
  MagnetometerValidationLimits limits;
  // The collect page already held collection to the coverage gate (from a rough live centre);
  // the fitted coverage differs from it by a few %, so it gates again only when the operator
  // finished collection early.
  limits.gapsLimitPercent =
      s_.collectionForced ? s_.settings.gapsLimitPercent : std::numeric_limits<double>::infinity();
  limits.headingLimitDeg = s_.settings.validateRmsLimitDeg;
  const FitOptions options =
      wizardFitOptions(s_.expected.totalUt, s_.expected.dipDeg, s_.acc, s_.stream);
  watcher_.setFuture(QtConcurrent::run(
      [raw = s_.raw, acc = s_.acc, all = *s_.fit, options, limits, out = pending_, err = error_] {
        lowerCurrentThreadPriority();
        try {
          *out = validateOnHeldOutSamples(raw, acc, all, options, limits);
        } catch (const std::exception& e) {
          *err = QString::fromStdString(e.what());
        }
      }));
}

void MagValidatePage::cleanupPage() { watcher_.waitForFinished(); }

void MagValidatePage::finished() {
  busy_->hide();
  if (!error_->isEmpty()) {
    verdict_->setText(tr("<b style='color:#d62728'>The held-out check failed to run:</b> %1")
                          .arg(error_->toHtmlEscaped()));
    emit completeChanged();
    return;
  }
  const MagnetometerValidation& v = *pending_;
  s_.magValidation = v;
  s_.validationPassed = v.pass;
  auto pct = [](double x) { return QStringLiteral("%1 %").arg(x, 0, 'f', 2); };
  auto ut = [](double x) { return QStringLiteral("%1 uT").arg(x, 0, 'f', 3); };
  auto deg = [](double x) { return QStringLiteral("%1 deg").arg(x, 0, 'f', 2); };
  const QString pm = QStringLiteral(" \u00b1 ");
  figures_->setItem(0, 0, cell(pct(v.spreadBeforePercent)));
  figures_->setItem(0, 1, cell(pct(v.spreadAfterPercent)));
  figures_->setItem(1, 0, cell(QStringLiteral("-")));
  figures_->setItem(1, 1,
                    cell(ut(v.heldOutResidualRms) + QStringLiteral(" (") +
                         pct(v.heldOutResidualPercent) + QStringLiteral(")")));
  figures_->setItem(2, 0, cell(deg(v.headingBeforeDeg)));
  figures_->setItem(2, 1,
                    cell(tr("%1 (1 sigma)").arg(deg(v.headingAfterDeg)) + pm +
                         deg(v.headingAfterUncertaintyDeg)));
  figures_->setItem(3, 0, cell(QStringLiteral("-")));
  figures_->setItem(3, 1, cell(deg(v.readingHeadingDeg) + pm + deg(v.readingHeadingSigmaDeg)));
  figures_->setItem(4, 0, cell(QStringLiteral("-")));
  figures_->setItem(4, 1,
                    cell(tr("%1 % of regions, gaps %2 %")
                             .arg(v.coverage.fraction * 100, 0, 'f', 0)
                             .arg(v.coverage.gapsPercent, 0, 'f', 1)));
  figures_->setItem(5, 0, cell(QString()));
  figures_->setItem(5, 1, cell(QStringLiteral("%1 / %2").arg(v.trainCount).arg(v.heldOutCount)));
  QString text =
      v.pass ? tr("<b style='color:#2ca02c'>PASS</b>") : tr("<b style='color:#d62728'>FAIL</b>");
  text += tr(" held-out residual %1 uT (training %2 uT), predicted heading error %3 deg "
             "(1 sigma; limits: residual %4 % of R, heading %5 deg).")
              .arg(v.heldOutResidualRms, 0, 'f', 3)
              .arg(v.trainResidualRms, 0, 'f', 3)
              .arg(v.headingAfterDeg, 0, 'f', 2)
              .arg(MagnetometerValidationLimits{}.residualLimitPercent, 0, 'f', 1)
              .arg(s_.settings.validateRmsLimitDeg, 0, 'f', 2);
  for (const auto& f : v.failures)
    text += QStringLiteral("<br><span style='color:#d62728'>- %1</span>")
                .arg(QString::fromStdString(f).toHtmlEscaped());
  verdict_->setText(text);
  override_->setEnabled(!v.pass);
  emit completeChanged();
}

bool MagValidatePage::isComplete() const {
  return s_.magValidation && (s_.validationPassed || s_.validationOverridden);
}

}  // namespace magcal::ui
