#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <QtConcurrent>
#include <cmath>

#include "ui/report/core_messages.h"
#include "ui/time_chart.h"
#include "ui/wizard/pages.h"
#include "ui/worker_priority.h"

namespace magcal::ui {

TrainPage::TrainPage(WizardState& state)
    : s_(state),
      // The trainer's loss is on the residual its first stage leaves, scaled by its RMS: 1 means no
      // better than the first stage alone.
      loss_(new TimeChart(
          tr("Training loss (network MSE relative to the error its first stage leaves)"),
          tr("epoch"), tr("relative MSE (1 = first stage alone)"), this)),
      table_(new QTableWidget(0, 5, this)),
      status_(new QLabel(this)),
      progress_(new QProgressBar(this)),
      cancel_(new QPushButton(tr("Cancel"), this)),
      retry_(new QPushButton(tr("Train again"), this)) {
  setTitle(tr("5. Train"));
  setSubTitle(
      tr("A BP network learns the heading error the ellipsoid fit leaves; it is compared with "
         "the deviation table and with no correction on held-out time blocks (validation blocks "
         "choose, test blocks judge)."));
  trainSeries_ = loss_->addSeries(tr("training"));
  validationSeries_ = loss_->addSeries(tr("early-stopping blocks"));
  loss_->setMinimumHeight(300);
  table_->setHorizontalHeaderLabels({tr("method"), tr("validation RMS (deg)"), tr("test RMS (deg)"),
                                     tr("test max |error| (deg)"),
                                     tr("test per-sample RMS (deg)")});
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  table_->verticalHeader()->hide();
  table_->setMaximumHeight(170);
  status_->setWordWrap(true);
  auto* row = new QHBoxLayout;
  row->addWidget(progress_, 1);
  row->addWidget(cancel_);
  row->addWidget(retry_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(loss_, 1);
  layout->addWidget(table_);
  layout->addWidget(status_);
  connect(cancel_, &QPushButton::clicked, this, &TrainPage::cancel);
  connect(retry_, &QPushButton::clicked, this, &TrainPage::start);
  connect(&watcher_, &QFutureWatcher<void>::finished, this, &TrainPage::finished);
}

void TrainPage::initializePage() { start(); }

void TrainPage::cleanupPage() {
  cancel();
  watcher_.waitForFinished();
}

void TrainPage::cancel() {
  if (cancelFlag_) *cancelFlag_ = true;
}

void TrainPage::start() {
  if (watcher_.isRunning() || !s_.headingData) return;
  s_.models.reset();
  s_.trainingLoss.clear();
  s_.trainingWarnings.clear();
  s_.comparison.reset();
  s_.selection.reset();
  s_.choice.reset();
  loss_->clearAll();
  table_->setRowCount(0);
  progress_->setRange(0, s_.settings.maxEpochs);
  progress_->setValue(0);
  progress_->setFormat(tr("epoch %v of at most %m"));
  cancel_->setEnabled(true);
  retry_->setEnabled(false);
  status_->setText(tr("Training in the background..."));
  neural::SplitOptions split;
  split.blockS = s_.settings.splitBlockS;
  split.guardS = std::min(0.5, split.blockS / 10);
  split.trainBlocks = s_.settings.splitTrainBlocks;
  split.validationBlocks = s_.settings.splitValidationBlocks;
  split.testBlocks = s_.settings.splitTestBlocks;
  s_.split = neural::splitByTimeBlocks(s_.headingData->t, s_.headingData->usable, split);
  // The network stops early on blocks carved out of the training blocks (1 in 4), so the
  // validation blocks that choose the method were seen by no fit and favour no method.
  std::vector<bool> trainOnly(s_.headingData->t.size(), false);
  for (std::size_t i : s_.split.train) trainOnly[i] = true;
  neural::SplitOptions inner = split;
  inner.trainBlocks = 3;
  inner.validationBlocks = 1;
  inner.testBlocks = 0;
  inner.seed = split.seed + 1;
  const neural::TimeSplit fitSplit = neural::splitByTimeBlocks(s_.headingData->t, trainOnly, inner);
  earlyStopSamples_ = fitSplit.validation.size();
  trainSamples_ = fitSplit.train.size();
  cancelFlag_ = std::make_shared<std::atomic<bool>>(false);
  pending_ = std::make_shared<evaluation::HeadingModels>();
  pendingComparison_ = std::make_shared<evaluation::HeadingComparison>();
  pendingSelection_ = std::make_shared<evaluation::HeadingComparison>();
  error_ = std::make_shared<QString>();
  evaluation::ComparisonOptions options;
  options.split = split;
  options.network.training.maxEpochs = s_.settings.maxEpochs;
  options.network.training.cancel = cancelFlag_.get();
  // Progress arrives on the training thread; it is posted to the page, which draws it.
  QPointer<TrainPage> self(this);
  // Kept on the training thread too, and read only once it has finished: the report's chart.
  lossHistory_ = std::make_shared<std::vector<neural::TrainProgress>>();
  // The ensemble's networks train one after another, each from epoch 1: the chart and the history
  // show the network in training (the last one's is the report's), never lines drawn back.
  const int networks = options.network.hidden.size() == 1 ? options.network.ensembleSize : 1;
  auto member = std::make_shared<int>(0);
  options.network.training.progress = [self, history = lossHistory_, member,
                                       networks](const neural::TrainProgress& p) {
    const bool restarted = !history->empty() && p.epoch <= history->back().epoch;
    if (restarted || history->empty()) ++*member;
    if (restarted) history->clear();
    history->push_back(p);
    QMetaObject::invokeMethod(
        qApp,
        [self, p, restarted, k = *member, networks] {
          if (!self) return;
          if (restarted) self->loss_->clearAll();
          if (networks > 1)
            self->progress_->setFormat(
                tr("network %1 of %2: epoch %v of at most %m").arg(k).arg(networks));
          self->loss_->append(self->trainSeries_, p.epoch, p.trainMse);
          if (std::isfinite(p.validationMse))
            self->loss_->append(self->validationSeries_, p.epoch, p.validationMse);
          self->progress_->setValue(p.epoch);
        },
        Qt::QueuedConnection);
  };
  watcher_.setFuture(QtConcurrent::run(
      [data = *s_.headingData, splitResult = s_.split, fitSplit, options, flag = cancelFlag_,
       out = pending_, cmp = pendingComparison_, sel = pendingSelection_, err = error_] {
        lowerCurrentThreadPriority();
        try {
          *out = evaluation::trainHeadingModels(data, fitSplit, options);
          if (out->report.cancelled || flag->load()) {
            *err = QStringLiteral("cancelled");
            return;
          }
          *sel = evaluation::compareHeadingMethods(data, *out, splitResult.validation, 1.0);
          *cmp = evaluation::compareHeadingMethods(data, *out, splitResult.test, 1.0);
        } catch (const std::exception& e) {
          *err = QString::fromStdString(e.what());
        }
      }));
}

void TrainPage::finished() {
  emit workerFinished();
  cancel_->setEnabled(false);
  retry_->setEnabled(true);
  if (!error_->isEmpty()) {
    status_->setText(
        tr("<b style='color:#d62728'>Training stopped:</b> %1. Press \"Train again\" to retry.")
            .arg(error_->toHtmlEscaped()));
    emit completeChanged();
    return;
  }
  s_.models = *pending_;
  s_.trainingLoss = *lossHistory_;
  s_.trainingWarnings = s_.models->warnings;
  s_.comparison = *pendingComparison_;
  s_.selection = *pendingSelection_;
  // The three methods the wizard can write (the Fourier series stays in the report's table).
  const std::array<const char*, 3> methods{"network", "deviation_table", "none"};
  table_->setRowCount(static_cast<int>(methods.size()));
  for (int i = 0; i < table_->rowCount(); ++i) {
    const std::string name = methods[static_cast<std::size_t>(i)];
    const auto& test = s_.comparison->of(name);
    const double figures[] = {s_.selection->of(name).blocks.rmsDeg, test.blocks.rmsDeg,
                              test.blocks.maxAbsDeg, test.samples.rmsDeg};
    table_->setItem(i, 0, new QTableWidgetItem(QString::fromStdString(name)));
    for (int col = 1; col <= 4; ++col)
      table_->setItem(i, col, new QTableWidgetItem(QString::number(figures[col - 1], 'f', 3)));
  }
  evaluation::ChoiceOptions choice;
  choice.marginDeg = s_.settings.choiceMarginDeg;
  choice.rmsLimitDeg = s_.settings.validateRmsLimitDeg;
  choice.maxLimitDeg = s_.settings.validateMaxLimitDeg;
  s_.choice = evaluation::chooseHeadingMethod(*s_.selection, *s_.comparison, choice);
  const auto& r = s_.models->report;
  const QString summary =
      tr("Trained %1 epochs (%2): relative MSE %3 on training, %4 on the early-stopping blocks. "
         "Samples: %6 in all, %7 train, %9 early stopping (both from the training blocks), %8 "
         "validation (choose), %5 test (judge). %10.")
          .arg(r.epochs)
          .arg(QString::fromStdString(r.stopReason))
          .arg(r.trainMse, 0, 'g', 3)
          .arg(r.validationMse, 0, 'g', 3)
          .arg(s_.split.test.size())
          .arg(s_.headingData->t.size())
          .arg(trainSamples_)
          .arg(s_.split.validation.size())
          .arg(earlyStopSamples_)
          .arg(QString::fromStdString(s_.choice->why));
  // Rich text only for the warnings' emphasis; the summary is escaped into it.
  QString warnings;
  for (const std::string& w : s_.models->warnings)
    warnings += tr("<br><b style='color:#b35900'>Warning:</b> %1")
                    .arg(report::translateCoreMessage(w).toHtmlEscaped());
  status_->setText(warnings.isEmpty() ? summary : summary.toHtmlEscaped() + warnings);
  s_.lossImage = loss_->grab().toImage();
  emit completeChanged();
}

bool TrainPage::isComplete() const { return s_.models.has_value() && s_.comparison.has_value(); }

}  // namespace magcal::ui
