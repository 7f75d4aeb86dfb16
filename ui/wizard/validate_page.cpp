#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QSettings>
#include <QSignalBlocker>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QtCharts/QChart>
#include <QtCharts/QScatterSeries>
#include <cmath>

#include "core/evaluation/method_choice.h"
#include "core/heading/angles.h"
#include "ui/time_chart.h"
#include "ui/wizard/figure_table.h"
#include "ui/wizard/pages.h"

namespace magcal::ui {
namespace {

// The three methods shown side by side, in the order of the table rows and columns.
const std::array<const char*, 3> kMethods{"network", "deviation_table", "none"};
// Plot series order: drawn in this order, so the network's points lie on top.
const std::array<const char*, 3> kPlotOrder{"none", "deviation_table", "network"};

QString methodLabel(const std::string& m) {
  if (m == "deviation_table") return ValidatePage::tr("deviation table");
  if (m == "none") return ValidatePage::tr("no correction");
  return QString::fromStdString(m);
}

// Narrow column headers of the bin table.
QString shortLabel(const std::string& m) {
  if (m == "deviation_table") return ValidatePage::tr("dev. table");
  if (m == "none") return ValidatePage::tr("none");
  return QString::fromStdString(m);
}

QTableWidgetItem* number(double v) {
  auto* item = new QTableWidgetItem(std::isfinite(v) ? QString::number(v, 'f', 2) : "-");
  item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
  return item;
}

// Limits persist in QSettings, so a site's stricter limits need setting once.
const char* kRmsKey = "validation/rms_limit_deg";
const char* kMaxKey = "validation/max_limit_deg";
const char* kMarginKey = "validation/margin_deg";

}  // namespace

ValidatePage::ValidatePage(WizardState& state)
    : s_(state),
      bins_(new QTableWidget(12, 2 + 3 * int(kMethods.size()), this)),
      summary_(new QTableWidget(int(kMethods.size()), 5, this)),
      errorPlot_(new TimeChart(tr("Held-out heading error against reference heading"),
                               tr("reference heading (deg)"), tr("error (deg)"), this)),
      rmsLimit_(new QDoubleSpinBox(this)),
      maxLimit_(new QDoubleSpinBox(this)),
      margin_(new QDoubleSpinBox(this)),
      verdict_(new QLabel(this)),
      override_(new QCheckBox(
          tr("Write although validation failed (needs confirmation, recorded in the report)"),
          this)) {
  setTitle(tr("6. Validate"));
  setSubTitle(
      tr("The correction is chosen on the validation blocks and judged on the separate test "
         "blocks. Nothing is written to the device before this page passes."));
  QSettings settings;
  s_.settings.validateRmsLimitDeg =
      settings.value(kRmsKey, s_.settings.validateRmsLimitDeg).toDouble();
  s_.settings.validateMaxLimitDeg =
      settings.value(kMaxKey, s_.settings.validateMaxLimitDeg).toDouble();
  s_.settings.choiceMarginDeg = settings.value(kMarginKey, s_.settings.choiceMarginDeg).toDouble();

  for (const char* m : kPlotOrder) errorPlot_->addSeries(methodLabel(m), true);
  errorPlot_->setFixedX(0, 360);
  errorPlot_->setMinimumSize(420, 250);
  for (auto* spin : {rmsLimit_, maxLimit_, margin_}) {
    spin->setDecimals(2);
    spin->setSingleStep(0.05);
    spin->setSuffix(tr(" deg"));
  }
  rmsLimit_->setRange(0.05, 45);
  maxLimit_->setRange(0.05, 45);
  margin_->setRange(0.0, 5);
  verdict_->setWordWrap(true);
  verdict_->setTextFormat(Qt::RichText);
  verdict_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
  verdict_->setMinimumHeight(6 * verdict_->fontMetrics().lineSpacing() + 4);

  summary_->setHorizontalHeaderLabels({tr("method"), tr("validation RMS\n(chooses)"),
                                       tr("test RMS\n(judges)"), tr("test max\n|error|"),
                                       tr("chosen")});
  // Two-line headers: their height is set, not left to a size hint taken before the page shows.
  const int header = 2 * fontMetrics().lineSpacing() + 10;
  setUpFigureTable(summary_, false, kFigureRowHeight, header);

  QStringList head{tr("heading\n(deg)"), tr("N\n(blocks)")};
  for (const char* m : kMethods)
    for (const QString& f : {tr("mean"), tr("RMS"), tr("max")})
      head << shortLabel(m) + QLatin1Char('\n') + f;
  bins_->setHorizontalHeaderLabels(head);
  constexpr int kBinRowHeight = 21;  // 12 bins of 30 deg: a little tighter than other tables
  setUpFigureTable(bins_, false, kBinRowHeight, header);

  auto* limits = new QFormLayout;
  limits->addRow(tr("Limit, RMS of 1 s block means"), rmsLimit_);
  limits->addRow(tr("Limit, max |error| of block means"), maxLimit_);
  limits->addRow(tr("A correction must beat none by"), margin_);
  auto* right = new QVBoxLayout;
  right->addLayout(limits);
  right->addWidget(summary_);
  right->addWidget(verdict_, 1);
  auto* top = new QHBoxLayout;
  top->addWidget(errorPlot_, 1);
  top->addLayout(right, 1);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(top, 1);
  layout->addWidget(new QLabel(
      tr("Held-out test blocks by 30 deg bin of reference heading: 1 s block means of the error "
         "(deg)"),
      this));
  layout->addWidget(bins_);
  layout->addWidget(override_);

  for (auto* spin : {rmsLimit_, maxLimit_, margin_})
    connect(spin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this] {
      s_.settings.validateRmsLimitDeg = rmsLimit_->value();
      s_.settings.validateMaxLimitDeg = maxLimit_->value();
      s_.settings.choiceMarginDeg = margin_->value();
      QSettings settings;
      settings.setValue(kRmsKey, rmsLimit_->value());
      settings.setValue(kMaxKey, maxLimit_->value());
      settings.setValue(kMarginKey, margin_->value());
      evaluate();
    });
  connect(override_, &QCheckBox::clicked, this, [this](bool on) {
    if (on && QMessageBox::question(
                  this, tr("Write a calibration that failed validation?"),
                  tr("The held-out heading error is outside the limits or worse than no "
                     "correction. Write it to the device anyway? The report will say so.")) !=
                  QMessageBox::Yes)
      override_->setChecked(false);
    s_.validationOverridden = override_->isChecked();
    emit completeChanged();
  });
}

void ValidatePage::initializePage() {
  {
    const QSignalBlocker a(rmsLimit_), b(maxLimit_), c(margin_);
    rmsLimit_->setValue(s_.settings.validateRmsLimitDeg);
    maxLimit_->setValue(s_.settings.validateMaxLimitDeg);
    margin_->setValue(s_.settings.choiceMarginDeg);
  }
  if (!s_.comparison || !s_.models || !s_.headingData) return;
  fillBins();
  const auto& data = *s_.headingData;
  for (std::size_t k = 0; k < kPlotOrder.size(); ++k) {
    const auto corrected = evaluation::correctedHeadingDeg(data, *s_.models, kPlotOrder[k]);
    QVector<QPointF> points;
    for (std::size_t j = 0; j < s_.split.test.size(); j += 3) {
      const std::size_t i = s_.split.test[j];
      if (!std::isfinite(data.referenceDeg[i])) continue;
      points.push_back(
          QPointF(data.referenceDeg[i], heading::wrap180(corrected[i] - data.referenceDeg[i])));
    }
    errorPlot_->setPoints(int(k), points);
  }
  evaluate();
}

void ValidatePage::fillBins() {
  const auto& c = *s_.comparison;
  bins_->clearSpans();
  for (int b = 0; b < 12; ++b) {
    const std::size_t n = c.of("none").bins[std::size_t(b)].count;
    for (int col : {0, 1}) {
      auto* item = new QTableWidgetItem(QString::number(col == 0 ? 30 * b : int(n)));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      bins_->setItem(b, col, item);
    }
    if (n == 0) {
      for (int col = 2; col < bins_->columnCount(); ++col) bins_->setItem(b, col, nullptr);
      auto* empty = new QTableWidgetItem(tr("no held-out data in this bin"));
      empty->setTextAlignment(Qt::AlignCenter);
      empty->setForeground(QColor(120, 120, 120));
      bins_->setItem(b, 2, empty);
      bins_->setSpan(b, 2, 1, bins_->columnCount() - 2);
      continue;
    }
    for (std::size_t k = 0; k < kMethods.size(); ++k) {
      const auto& bin = c.of(kMethods[k]).bins[std::size_t(b)];
      const int col = 2 + 3 * int(k);
      bins_->setItem(b, col, number(bin.meanDeg));
      bins_->setItem(b, col + 1, number(bin.rmsDeg));
      bins_->setItem(b, col + 2, number(bin.maxAbsDeg));
    }
  }
}

void ValidatePage::evaluate() {
  if (!s_.comparison) return;
  evaluation::ChoiceOptions o;
  o.marginDeg = margin_->value();
  o.rmsLimitDeg = rmsLimit_->value();
  o.maxLimitDeg = maxLimit_->value();
  // Without validation figures there is nothing honest to choose on.
  evaluation::MethodChoice choice;
  if (s_.selection)
    choice = evaluation::chooseHeadingMethod(*s_.selection, *s_.comparison, o);
  else
    choice.failures.push_back("no validation figures: the correction cannot be chosen");
  s_.choice = choice;
  s_.chosenMethod = QString::fromStdString(choice.method);
  s_.validationPassed = choice.pass;

  for (std::size_t k = 0; k < kMethods.size(); ++k) {
    const int row = int(k);
    const auto& test = s_.comparison->of(kMethods[k]).blocks;
    summary_->setItem(row, 0, new QTableWidgetItem(methodLabel(kMethods[k])));
    summary_->setItem(row, 1,
                      number(s_.selection ? s_.selection->of(kMethods[k]).blocks.rmsDeg : NAN));
    summary_->setItem(row, 2, number(test.rmsDeg));
    summary_->setItem(row, 3, number(test.maxAbsDeg));
    const bool chosen = choice.method == kMethods[k];
    summary_->setItem(row, 4, new QTableWidgetItem(chosen ? tr("yes") : QString()));
    for (int col = 0; col < 5; ++col) {
      QFont f = summary_->item(row, col)->font();
      f.setBold(chosen);
      summary_->item(row, col)->setFont(f);
    }
  }
  // The chosen method's points stand out; the others stay visible but pale.
  for (std::size_t k = 0; k < kPlotOrder.size(); ++k) {
    const bool chosen = choice.method == kPlotOrder[k];
    auto* series =
        qobject_cast<QtCharts::QScatterSeries*>(errorPlot_->chart()->series().value(int(k)));
    if (!series) continue;
    series->setName(methodLabel(kPlotOrder[k]) + (chosen ? tr(" (chosen)") : QString()));
    series->setMarkerSize(chosen ? 7.0 : 5.0);
    QColor colour = series->color();
    colour.setAlpha(chosen ? 255 : 90);
    series->setColor(colour);
    series->setBorderColor(colour);
  }

  QString text = choice.pass ? tr("<b style='color:#2ca02c'>PASS</b>")
                             : tr("<b style='color:#d62728'>FAIL</b>");
  text += tr(" chosen: <b>%1</b>; on the test blocks RMS %2 deg, max %3 deg (limits %4 / %5 "
             "deg); no correction RMS %6 deg, max %7 deg.")
              .arg(methodLabel(choice.method))
              .arg(choice.testRmsDeg, 0, 'f', 2)
              .arg(choice.testMaxDeg, 0, 'f', 2)
              .arg(rmsLimit_->value(), 0, 'f', 2)
              .arg(maxLimit_->value(), 0, 'f', 2)
              .arg(choice.testNoneRmsDeg, 0, 'f', 2)
              .arg(choice.testNoneMaxDeg, 0, 'f', 2);
  text += QStringLiteral("<br>") + QString::fromStdString(choice.why).toHtmlEscaped() + '.';
  for (const auto& f : choice.failures)
    text += QStringLiteral("<br><span style='color:#d62728'>- %1</span>")
                .arg(QString::fromStdString(f).toHtmlEscaped());
  verdict_->setText(text);
  override_->setEnabled(!s_.validationPassed);
  QTimer::singleShot(300, this, [this] { s_.errorImage = errorPlot_->grab().toImage(); });
  if (s_.validationPassed) override_->setChecked(false), s_.validationOverridden = false;
  emit completeChanged();
}

bool ValidatePage::isComplete() const { return s_.validationPassed || s_.validationOverridden; }

}  // namespace magcal::ui
