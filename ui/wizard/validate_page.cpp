#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QTextEdit>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>

#include "core/heading/angles.h"
#include "ui/time_chart.h"
#include "ui/wizard/pages.h"

namespace magcal::ui {

ValidatePage::ValidatePage(WizardState& state)
    : s_(state),
      table_(new QTextEdit(this)),
      errorPlot_(new TimeChart(tr("Held-out heading error against reference heading"),
                               tr("reference heading (deg)"), tr("error (deg)"), this)),
      rmsLimit_(new QDoubleSpinBox(this)),
      maxLimit_(new QDoubleSpinBox(this)),
      verdict_(new QLabel(this)),
      override_(new QCheckBox(
          tr("Write although validation failed (needs confirmation, recorded in the report)"),
          this)) {
  setTitle(tr("6. Validate"));
  setSubTitle(tr(
      "Held-out data only, in the layout of the paper's Table 1. Nothing is written to the device "
      "before this page passes."));
  table_->setReadOnly(true);
  table_->setFont(QFont(QStringLiteral("monospace"), 8));
  errorPlot_->addSeries(tr("no correction"), true);
  errorPlot_->addSeries(tr("chosen correction"), true);
  errorPlot_->setFixedX(0, 360);
  errorPlot_->setMinimumSize(460, 320);
  for (auto* spin : {rmsLimit_, maxLimit_}) {
    spin->setRange(0.05, 45);
    spin->setDecimals(2);
    spin->setSuffix(tr(" deg"));
  }
  rmsLimit_->setValue(s_.settings.validateRmsLimitDeg);
  maxLimit_->setValue(s_.settings.validateMaxLimitDeg);
  verdict_->setWordWrap(true);
  verdict_->setTextFormat(Qt::RichText);
  auto* limits = new QFormLayout;
  limits->addRow(tr("Limit, RMS of 1 s block means"), rmsLimit_);
  limits->addRow(tr("Limit, max |error| of block means"), maxLimit_);
  auto* right = new QVBoxLayout;
  right->addLayout(limits);
  right->addWidget(verdict_);
  right->addWidget(table_, 1);
  right->addWidget(override_);
  auto* layout = new QHBoxLayout(this);
  layout->addWidget(errorPlot_, 1);
  layout->addLayout(right, 1);
  connect(rmsLimit_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &ValidatePage::evaluate);
  connect(maxLimit_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          &ValidatePage::evaluate);
  connect(override_, &QCheckBox::clicked, this, [this](bool on) {
    if (on && QMessageBox::question(
                  this, tr("Write a calibration that failed validation?"),
                  tr("The held-out heading error is outside the limits. Write it to the device "
                     "anyway? The report will say so.")) != QMessageBox::Yes)
      override_->setChecked(false);
    s_.validationOverridden = override_->isChecked();
    emit completeChanged();
  });
}

void ValidatePage::initializePage() {
  if (!s_.comparison || !s_.models || !s_.headingData) return;
  // The method is chosen on the validation blocks (never on the test blocks it is judged on):
  // the network unless a simpler one, or no correction at all, does better there.
  const auto& c = *s_.comparison;
  std::string chosen = "network";
  if (s_.selection)
    for (const auto& m : s_.selection->methods)
      if (m.metrics.blocks.rmsDeg < s_.selection->of(chosen).blocks.rmsDeg) chosen = m.name;
  s_.chosenMethod = QString::fromStdString(chosen);
  table_->setPlainText(QString::fromStdString(evaluation::formatComparison(c)));
  const auto& data = *s_.headingData;
  const auto none = evaluation::correctedHeadingDeg(data, *s_.models, "none");
  const auto best = evaluation::correctedHeadingDeg(data, *s_.models, chosen);
  QVector<QPointF> a, b;
  for (std::size_t k = 0; k < s_.split.test.size(); k += 3) {
    const std::size_t i = s_.split.test[k];
    if (!std::isfinite(data.referenceDeg[i])) continue;
    a.push_back(QPointF(data.referenceDeg[i], heading::wrap180(none[i] - data.referenceDeg[i])));
    b.push_back(QPointF(data.referenceDeg[i], heading::wrap180(best[i] - data.referenceDeg[i])));
  }
  errorPlot_->setPoints(0, a);
  errorPlot_->setPoints(1, b);
  evaluate();
}

void ValidatePage::evaluate() {
  if (!s_.comparison) return;
  const auto& m = s_.comparison->of(s_.chosenMethod.toStdString());
  s_.validationPassed =
      m.blocks.rmsDeg <= rmsLimit_->value() && m.blocks.maxAbsDeg <= maxLimit_->value();
  const auto& none = s_.comparison->of("none");
  verdict_->setText(
      tr("%1 chosen correction <b>%2</b>: held-out RMS %3 deg (limit %4), max %5 deg (limit %6); "
         "without correction RMS %7 deg, max %8 deg.")
          .arg(s_.validationPassed ? tr("<b style='color:#2ca02c'>PASS</b>")
                                   : tr("<b style='color:#d62728'>FAIL</b>"))
          .arg(s_.chosenMethod)
          .arg(m.blocks.rmsDeg, 0, 'f', 2)
          .arg(rmsLimit_->value(), 0, 'f', 2)
          .arg(m.blocks.maxAbsDeg, 0, 'f', 2)
          .arg(maxLimit_->value(), 0, 'f', 2)
          .arg(none.blocks.rmsDeg, 0, 'f', 2)
          .arg(none.blocks.maxAbsDeg, 0, 'f', 2));
  override_->setEnabled(!s_.validationPassed);
  QTimer::singleShot(300, this, [this] { s_.errorImage = errorPlot_->grab().toImage(); });
  if (s_.validationPassed) override_->setChecked(false), s_.validationOverridden = false;
  emit completeChanged();
}

bool ValidatePage::isComplete() const { return s_.validationPassed || s_.validationOverridden; }

}  // namespace magcal::ui
