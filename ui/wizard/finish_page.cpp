#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>
#include "core/io/atomic_write.h"
#include "core/io/calibration_file.h"
#include "ui/export_dialog.h"
#include "ui/history_recording.h"
#include "ui/report.h"
#include "ui/session_file.h"
#include "ui/wizard/pages.h"

namespace magcal::ui {

FinishPage::FinishPage(WizardState& state)
    : s_(state),
      operator_(new QLineEdit(this)),
      location_(new QLineEdit(this)),
      summary_(new QLabel(this)),
      saved_(new QLabel(this)),
      save_(new QPushButton(tr("Save calibration, session and report (HTML, PDF, JSON)..."), this)),
      export_(new QPushButton(tr("Export calibration..."), this)) {
  setTitle(tr("8. Finish"));
  setSubTitle(tr("Save the calibration file and the session, and export the report."));
  QSettings settings;
  operator_->setText(settings.value(QStringLiteral("report/operator")).toString());
  location_->setText(settings.value(QStringLiteral("report/location")).toString());
  summary_->setWordWrap(true);
  summary_->setTextFormat(Qt::RichText);
  saved_->setWordWrap(true);
  // Word-wrapped labels do not reserve their height at small window sizes: reserve it here.
  summary_->setMinimumHeight(2 * summary_->fontMetrics().lineSpacing() + 4);
  saved_->setMinimumHeight(6 * saved_->fontMetrics().lineSpacing() + 4);
  saved_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  save_->setObjectName(QStringLiteral("finishSave"));
  export_->setObjectName(QStringLiteral("finishExport"));
  export_->setToolTip(
      tr("Write the calibration for ArduPilot, PX4, a MotionCal board, C or MATLAB"));
  auto* buttons = new QHBoxLayout;
  buttons->addWidget(save_);
  buttons->addWidget(export_);
  buttons->addStretch(1);
  auto* form = new QFormLayout;
  form->addRow(tr("Operator"), operator_);
  form->addRow(tr("Location"), location_);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(summary_);
  layout->addLayout(form);
  layout->addLayout(buttons);
  layout->addWidget(saved_);
  layout->addStretch(1);
  connect(export_, &QPushButton::clicked, this, [this] {
    const SessionFile session = sessionFromWizard(s_);
    if (session.calibration) showExportDialog(*session.calibration, tr("the wizard's fit"), this);
  });
  connect(save_, &QPushButton::clicked, this, &FinishPage::saveWithDialogs);
}

QString FinishPage::savedText() const { return saved_->text(); }

void FinishPage::saveWithDialogs() {
  // A failed save (full disk, I/O error, no permission) leaves nothing of it behind and the
  // wizard's results in memory, and offers another folder until one works or the user gives up.
  QString start;
  for (;;) {
    const QString dir = QFileDialog::getExistingDirectory(
        this, tr("Folder for the calibration and the report"), start);
    if (dir.isEmpty()) return;
    try {
      saveAll(dir);
      return;
    } catch (const std::exception& e) {
      const QString reason = QString::fromStdString(e.what());
      saved_->setText(tr("Not saved: %1").arg(reason));
      QMessageBox box(QMessageBox::Critical, tr("Saving failed"),
                      tr("Nothing was saved in %1: no file of this save is there, and files "
                         "already there are unchanged. The wizard keeps its results.\n\n%2")
                          .arg(dir, reason),
                      QMessageBox::Cancel, this);
      QAbstractButton* elsewhere =
          box.addButton(tr("Save to another folder..."), QMessageBox::AcceptRole);
      box.exec();
      if (box.clickedButton() != elsewhere) return;
      start = dir;
    }
  }
}

void FinishPage::initializePage() {
  // Verify only has no calibration to save: say what is saved.
  const bool verify = s_.path == WizardPath::VerifyOnly;
  setSubTitle(verify ? tr("Save the session and the report of the check.")
                     : tr("Save the calibration file and the session, and export the report."));
  save_->setText(verify ? tr("Save session and report (HTML, PDF, JSON)...")
                        : tr("Save calibration, session and report (HTML, PDF, JSON)..."));
  // Verify only fits for comparison, not to take away: nothing to export.
  export_->setVisible(!verify);
  export_->setEnabled(s_.fit.has_value());
  const bool wrote = s_.writeResult && s_.writeResult->ok();
  const QString written =
      wrote ? tr("<b style='color:#2ca02c'>written and verified</b>") : tr("<b>not written</b>");
  switch (s_.path) {
    case WizardPath::WithReference:
      summary_->setText(tr("Fit: %1. Heading validation: %2 (correction: %5)%3. Write-back: %4.")
                            .arg(s_.fit && s_.fit->verdict.pass ? tr("pass") : tr("fail"))
                            .arg(s_.validationPassed ? tr("pass") : tr("fail"))
                            .arg(s_.validationOverridden ? tr(" (overridden)") : QString())
                            .arg(written)
                            .arg(s_.chosenMethod.toHtmlEscaped()));
      break;
    case WizardPath::MagnetometerOnly:
      summary_->setText(tr("Magnetometer only. Fit: %1. Held-out validation: %2%3. Write-back: "
                           "%4. The heading pages were skipped: no reference IMU.")
                            .arg(s_.fit && s_.fit->verdict.pass ? tr("pass") : tr("fail"))
                            .arg(s_.validationPassed ? tr("pass") : tr("fail"))
                            .arg(s_.validationOverridden ? tr(" (overridden)") : QString())
                            .arg(written));
      break;
    case WizardPath::VerifyOnly:
      summary_->setText(
          s_.verification
              ? tr("Verify only. Verdict: <b>%1</b>. Nothing was written to the device; save "
                   "the report.")
                    .arg(QString::fromLatin1(verdictName(s_.verification->verdict)))
              : tr("Verify only. No verdict: %1").arg(s_.verificationError.toHtmlEscaped()));
      break;
  }
}

QStringList FinishPage::saveAll(const QString& folder) {
  QSettings settings;
  settings.setValue(QStringLiteral("report/operator"), operator_->text());
  settings.setValue(QStringLiteral("report/location"), location_->text());
  const QString stamp = QDateTime::currentDateTimeUtc().toString(QStringLiteral("yyyyMMdd-HHmmss"));
  const QString base = QDir(folder).filePath(QStringLiteral("magcal-") + stamp);
  QStringList written;
  ReportMeta meta{operator_->text(), location_->text(),
                  QString::fromStdString(io::utcNowIso8601())};
  // One session format for the whole application: what File > Open session reads back. The
  // calibration file is the session's own calibration block, so both carry the same provenance.
  SessionFile session = sessionFromWizard(s_);
  session.operatorName = operator_->text().toStdString();
  session.location = location_->text().toStdString();
  session.dateUtc = meta.dateUtc.toStdString();
  // Rendered first, then written as one set: a full disk part way leaves none of them (a
  // calibration without its session and report would be a record nobody can check).
  std::vector<io::FileContent> files;
  auto add = [&](const QString& suffix, std::string content) {
    files.push_back({(base + suffix).toStdString(), std::move(content)});
    written << base + suffix;
  };
  // Verify only writes nothing but the record of the check: no calibration file to load.
  if (session.calibration && s_.path != WizardPath::VerifyOnly)
    add(QStringLiteral("-calibration.json"), io::calibrationFileText(*session.calibration));
  add(QStringLiteral("-session.json"), io::sessionFileText(session));
  add(QStringLiteral("-report.html"), reportHtmlText(s_, meta));
  add(QStringLiteral("-report.pdf"), reportPdfBytes(s_, meta));
  add(QStringLiteral("-report.json"), reportJsonText(s_, meta));
  io::writeFilesAtomically(files);
  saved_->setText(tr("Saved:\n%1").arg(written.join(QLatin1Char('\n'))));
  saved_->setText(saved_->text() + QLatin1Char('\n') +
                  recordWizardRun(s_, session, base + QStringLiteral("-report.pdf")));
  return written;
}

}  // namespace magcal::ui
