#include <QCheckBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QTextEdit>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QValueAxis>
#include <QtConcurrent>

#include "ui/point_cloud_view.h"
#include "ui/time_chart.h"
#include "ui/wizard/figure_table.h"
#include "ui/wizard/pages.h"
#include "ui/worker_priority.h"

namespace magcal::ui {

FitPage::FitPage(WizardState& state)
    : s_(state),
      view_(new PointCloudView(this)),
      residuals_(new TimeChart(tr("Residuals |W(m - b)| - R (uT)"), tr("sample"), tr("uT"), this)),
      report_(new QTextEdit(this)),
      models_(new QTableWidget(0, 4, this)),
      verdict_(new QLabel(this)),
      busy_(new QProgressBar(this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      retry_(new QPushButton(tr("Fit again"), this)),
      override_(
          new QCheckBox(tr("Continue although the verdict failed (recorded in the report)"), this)),
      showCalibrated_(new QCheckBox(tr("Show calibrated samples on their sphere"), this)) {
  setTitle(tr("3. Fit"));
  setSubTitle(
      tr("The automatic model choice by cross-validation, refined by a maximum-likelihood fit; "
         "the ellipsoid is drawn over the raw samples."));
  residuals_->addSeries(tr("residual"), true);
  report_->setReadOnly(true);
  report_->setFont(QFont(QStringLiteral("monospace"), 8));
  models_->setHorizontalHeaderLabels(
      {tr("model"), tr("held-out RMS (uT)"), tr("train RMS (uT)"), tr("chosen")});
  setUpFigureTable(models_, false);
  verdict_->setWordWrap(true);
  verdict_->setTextFormat(Qt::RichText);
  busy_->setRange(0, 0);
  // The 3-D view gets the whole left column: its axis labels keep a fixed screen size, so a
  // short view crowds them into each other.
  view_->setMinimumSize(420, 420);
  residuals_->setMinimumHeight(230);

  auto* left = new QVBoxLayout;
  left->addWidget(view_, 1);
  left->addWidget(showCalibrated_);
  auto* right = new QVBoxLayout;
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(busy_, 1);
  buttons->addWidget(cancel_);
  buttons->addWidget(retry_);
  right->addLayout(buttons);
  right->addWidget(verdict_);
  right->addWidget(models_);
  right->addWidget(residuals_, 2);
  right->addWidget(report_, 3);
  right->addWidget(override_);
  auto* layout = new QHBoxLayout(this);
  layout->addLayout(left, 1);
  layout->addLayout(right, 1);

  connect(cancel_, &QPushButton::clicked, this, [this] {
    if (cancelFlag_) *cancelFlag_ = true;
  });
  connect(retry_, &QPushButton::clicked, this, &FitPage::start);
  connect(override_, &QCheckBox::toggled, this, [this](bool on) {
    s_.fitVerdictOverridden = on;
    emit completeChanged();
  });
  connect(showCalibrated_, &QCheckBox::toggled, view_, &PointCloudView::setShowCalibrated);
  connect(&watcher_, &QFutureWatcher<void>::finished, this, &FitPage::finished);
}

void FitPage::initializePage() {
  view_->setRaw(s_.raw);
  view_->setCalibration(std::nullopt);
  start();
}

void FitPage::cleanupPage() {
  if (cancelFlag_) *cancelFlag_ = true;
  watcher_.waitForFinished();
}

void FitPage::start() {
  if (watcher_.isRunning()) return;
  s_.fit.reset();
  override_->setChecked(false);
  override_->setEnabled(false);
  busy_->show();
  cancel_->setEnabled(true);
  retry_->setEnabled(false);
  verdict_->setText(tr("Fitting %1 samples in the background...").arg(s_.raw.size()));
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  pending_ = std::make_shared<FitResult>();
  error_ = std::make_shared<QString>();
  // The held-out check (magnetometer only) repeats this fit with the same options.
  FitOptions options = wizardFitOptions(s_.expected.totalUt, s_.expected.dipDeg, s_.acc, s_.stream);
  auto flag = cancelFlag_;
  options.cancelled = [flag] { return flag->load(); };
  // The worker gets copies only: the page may be left (and cancel) while it runs.
  watcher_.setFuture(QtConcurrent::run([raw = s_.raw, options, out = pending_, err = error_] {
    lowerCurrentThreadPriority();
    try {
      *out = fitCalibration(raw, options);
    } catch (const std::exception& e) {
      *err = QString::fromStdString(e.what());
    }
  }));
}

void FitPage::finished() {
  emit workerFinished();
  busy_->hide();
  cancel_->setEnabled(false);
  retry_->setEnabled(true);
  if (!error_->isEmpty()) {
    verdict_->setText(
        tr("<b style='color:#d62728'>Fit failed:</b> %1").arg(error_->toHtmlEscaped()));
    emit completeChanged();
    return;
  }
  const FitResult& r = *pending_;
  s_.fit = r;
  view_->setCalibration(r.calibration);
  QVector<QPointF> res;
  for (std::size_t i = 0; i < s_.raw.size(); ++i)
    res.push_back(QPointF(i, r.calibration.apply(s_.raw[i]).norm() - r.calibration.fieldStrength));
  residuals_->setPoints(0, res);
  // Whole-number ticks: at most 8 intervals of a round step.
  const double n = double(std::max<std::size_t>(s_.raw.size(), 1));
  const double step = 50.0 * std::ceil(n / 400.0);
  const int intervals = int(std::ceil(n / step));
  residuals_->setFixedX(0, step * intervals);
  if (auto* x =
          qobject_cast<QtCharts::QValueAxis*>(residuals_->chart()->axes(Qt::Horizontal).value(0)))
    x->setTickCount(intervals + 1);
  models_->setRowCount(static_cast<int>(r.candidates.size()));
  fitFigureTableToRows(models_);
  for (int i = 0; i < models_->rowCount(); ++i) {
    const auto& c = r.candidates[static_cast<std::size_t>(i)];
    models_->setItem(i, 0, new QTableWidgetItem(QString::fromStdString(toString(c.model))));
    models_->setItem(i, 1, new QTableWidgetItem(QString::number(c.heldOutRms, 'f', 3)));
    models_->setItem(i, 2, new QTableWidgetItem(QString::number(c.trainRms, 'f', 3)));
    models_->setItem(i, 3, new QTableWidgetItem(c.chosen ? tr("yes") : QString()));
  }
  report_->setPlainText(QString::fromStdString(r.report()));
  QString text = r.verdict.pass ? tr("<b style='color:#2ca02c'>PASS</b>")
                                : tr("<b style='color:#d62728'>FAIL</b>");
  if (r.verdict.pass && r.model == FitModel::Keep)
    text += tr(" - no recalibration needed: keep the current calibration.");
  text += tr(" model %1, residual RMS %2 uT (%3 %), |B| %4 uT, predicted heading error %5 deg (1 "
             "sigma)")
              .arg(QString::fromStdString(toString(r.model)))
              .arg(r.residualRms, 0, 'f', 3)
              .arg(r.residualRmsPercent, 0, 'f', 2)
              .arg(r.calibration.fieldStrength, 0, 'f', 2)
              .arg(r.predictedHeadingErrorDeg, 0, 'f', 3);
  for (const auto& reason : r.verdict.reasons)
    text += QStringLiteral("<br>- ") + QString::fromStdString(reason).toHtmlEscaped();
  for (const auto& w : r.verdict.warnings)
    text += QStringLiteral("<br><span style='color:#b07000'>warning: %1</span>")
                .arg(QString::fromStdString(w).toHtmlEscaped());
  if (s_.collectionForced)
    text +=
        tr("<br><span style='color:#b07000'>warning: collection was finished before the coverage "
           "target</span>");
  verdict_->setText(text);
  override_->setEnabled(!r.verdict.pass);
  s_.cloudImage = view_->renderImage();
  emit completeChanged();
}

bool FitPage::isComplete() const {
  return s_.fit && (s_.fit->verdict.pass || s_.fitVerdictOverridden);
}

}  // namespace magcal::ui
