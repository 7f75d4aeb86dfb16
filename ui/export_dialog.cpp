#include "ui/export_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

#include "core/io/atomic_write.h"

namespace magcal::ui {

namespace {

using exporting::ExportFormat;

struct FormatChoice {
  ExportFormat format;
  const char* label;   ///< shown in the combo box (translated)
  const char* suffix;  ///< default file suffix
  const char* filter;  ///< file dialog filter (translated)
  const char* about;   ///< one paragraph: what the file is and its formula (translated)
  int instanceLow = 0, instanceHigh = -1, instanceDefault = 0;  ///< high < low: no instance
};

// The formulas are those of docs/calibration-file.md, "Exports".
const FormatChoice kChoices[] = {
    {ExportFormat::ArduPilot, QT_TRANSLATE_NOOP("magcal::ui::ExportDialog", "ArduPilot parameters"),
     "param", QT_TRANSLATE_NOOP("magcal::ui::ExportDialog", "ArduPilot parameter files (*.param)"),
     QT_TRANSLATE_NOOP("magcal::ui::ExportDialog",
                       "COMPASS_OFS, DIA, ODI and SCALE as NAME,VALUE lines (Mission Planner, "
                       "MAVProxy), in milligauss: corrected = M (SCALE (raw + OFS))."),
     1, 3, 1},
    {ExportFormat::Px4, QT_TRANSLATE_NOOP("magcal::ui::ExportDialog", "PX4 parameters"), "params",
     QT_TRANSLATE_NOOP("magcal::ui::ExportDialog", "PX4 parameter files (*.params)"),
     QT_TRANSLATE_NOOP("magcal::ui::ExportDialog",
                       "CAL_MAGn offsets, scales and off-diagonals in gauss, in QGroundControl's "
                       "parameter file: corrected = S (raw - OFF)."),
     0, 3, 0},
    {ExportFormat::MotionCalEeprom,
     QT_TRANSLATE_NOOP("magcal::ui::ExportDialog", "MotionCal EEPROM image"), "bin",
     QT_TRANSLATE_NOOP("magcal::ui::ExportDialog", "EEPROM images (*.bin)"),
     QT_TRANSLATE_NOOP("magcal::ui::ExportDialog",
                       "The 68-byte image MotionCal sends and Adafruit_Sensor_Calibration stores "
                       "(hard iron, soft iron, field strength, CRC-16).")},
    {ExportFormat::CHeader, QT_TRANSLATE_NOOP("magcal::ui::ExportDialog", "C header"), "h",
     QT_TRANSLATE_NOOP("magcal::ui::ExportDialog", "C headers (*.h)"),
     QT_TRANSLATE_NOOP("magcal::ui::ExportDialog",
                       "static const float arrays and an inline function applying W (raw - b).")},
    {ExportFormat::Matlab, QT_TRANSLATE_NOOP("magcal::ui::ExportDialog", "MATLAB (A, b, expmfs)"),
     "m", QT_TRANSLATE_NOOP("magcal::ui::ExportDialog", "MATLAB scripts (*.m)"),
     QT_TRANSLATE_NOOP("magcal::ui::ExportDialog",
                       "A, b and expmfs in the convention of MATLAB's magcal: C = (D - b) A, "
                       "A = W'.")},
};

const FormatChoice& choiceOf(ExportFormat format) {
  for (const auto& c : kChoices)
    if (c.format == format) return c;
  return kChoices[0];
}

}  // namespace

ExportDialog::ExportDialog(io::CalibrationFile calibration, QString sourceName, QWidget* parent)
    : QDialog(parent),
      calibration_(std::move(calibration)),
      sourceName_(std::move(sourceName)),
      format_(new QComboBox(this)),
      description_(new QLabel(this)),
      instance_(new QSpinBox(this)),
      dropRotation_(new QCheckBox(tr("Leave out the rotation part of W if it has one"), this)),
      path_(new QLineEdit(this)) {
  setObjectName(QStringLiteral("ExportDialog"));
  setWindowTitle(tr("Export calibration"));
  format_->setObjectName(QStringLiteral("exportFormat"));
  instance_->setObjectName(QStringLiteral("exportInstance"));
  dropRotation_->setObjectName(QStringLiteral("exportDropRotation"));
  path_->setObjectName(QStringLiteral("exportPath"));
  for (const auto& c : kChoices)
    format_->addItem(tr(c.label), QString::fromLatin1(exporting::formatName(c.format).data()));
  description_->setWordWrap(true);
  description_->setMinimumHeight(3 * description_->fontMetrics().lineSpacing());
  dropRotation_->setToolTip(
      tr("ArduPilot, PX4 and the EEPROM hold only a symmetric matrix. Without this a "
         "non-symmetric W is refused; with it the symmetric part S of W = R S is exported and "
         "the angle of R is reported."));
  auto* browse = new QPushButton(tr("Browse..."), this);
  browse->setObjectName(QStringLiteral("exportBrowse"));
  auto* file = new QHBoxLayout;
  file->addWidget(path_, 1);
  file->addWidget(browse);
  auto* form = new QFormLayout;
  form->addRow(tr("Format"), format_);
  form->addRow(QString(), description_);
  form->addRow(tr("Magnetometer instance"), instance_);
  form->addRow(QString(), dropRotation_);
  form->addRow(tr("File"), file);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  QPushButton* exportButton = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
  exportButton->setObjectName(QStringLiteral("exportButton"));
  exportButton->setDefault(true);
  auto* layout = new QVBoxLayout(this);
  layout->addWidget(new QLabel(tr("Calibration: %1").arg(sourceName_), this));
  layout->addLayout(form);
  layout->addWidget(buttons);
  connect(format_, qOverload<int>(&QComboBox::currentIndexChanged), this,
          &ExportDialog::formatChanged);
  connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(exportButton, &QPushButton::clicked, this, [this] {
    if (exportNow()) accept();
  });
  const int last = format_->findData(QSettings().value(QStringLiteral("export/format")));
  format_->setCurrentIndex(last >= 0 ? last : 0);
  formatChanged();
  resize(560, sizeHint().height());
}

ExportFormat ExportDialog::format() const {
  return exporting::parseExportFormat(format_->currentData().toString().toStdString())
      .value_or(ExportFormat::ArduPilot);
}

void ExportDialog::formatChanged() {
  const FormatChoice& c = choiceOf(format());
  description_->setText(tr(c.about));
  const bool hasInstance = c.instanceHigh >= c.instanceLow;
  instance_->setEnabled(hasInstance);
  if (hasInstance) {
    instance_->setRange(c.instanceLow, c.instanceHigh);
    instance_->setValue(c.instanceDefault);
  }
  const bool symmetricOnly = format() == ExportFormat::ArduPilot || format() == ExportFormat::Px4 ||
                             format() == ExportFormat::MotionCalEeprom;
  dropRotation_->setEnabled(symmetricOnly);
  // Keep a typed name, with the suffix of the new format.
  const QString text = path_->text();
  if (!text.isEmpty()) {
    const QFileInfo info(text);
    path_->setText(info.dir().filePath(info.completeBaseName() + QLatin1Char('.') +
                                       QString::fromLatin1(c.suffix)));
  }
}

void ExportDialog::browse() {
  const FormatChoice& c = choiceOf(format());
  QString start = path_->text();
  if (start.isEmpty())
    start = QDir(QSettings().value(QStringLiteral("export/folder"), QDir::homePath()).toString())
                .filePath(QStringLiteral("magcal-calibration.") + QString::fromLatin1(c.suffix));
  QFileDialog dialog(this, tr("Export calibration as %1").arg(tr(c.label)), start, tr(c.filter));
  dialog.setObjectName(QStringLiteral("exportFileDialog"));
  dialog.setAcceptMode(QFileDialog::AcceptSave);
  dialog.setDefaultSuffix(QString::fromLatin1(c.suffix));
  dialog.selectFile(start);
  if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return;
  path_->setText(dialog.selectedFiles().first());
}

exporting::ExportOptions ExportDialog::options() const {
  exporting::ExportOptions o;
  o.source = sourceName_.toStdString();
  o.asymmetric = dropRotation_->isEnabled() && dropRotation_->isChecked()
                     ? exporting::AsymmetricMatrix::DropRotation
                     : exporting::AsymmetricMatrix::Refuse;
  if (instance_->isEnabled()) o.instance = instance_->value();
  return o;
}

bool ExportDialog::exportNow() {
  const QString path = path_->text().trimmed();
  if (path.isEmpty()) {
    QMessageBox::warning(this, tr("Export calibration"),
                         tr("Choose the file to write (type its name or press Browse...)."));
    return false;
  }
  const FormatChoice& c = choiceOf(format());
  exporting::ExportResult result;
  try {
    result = exporting::exportCalibration(calibration_, format(), options());
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot export the calibration"),
                          tr("The calibration cannot be written as %1; %2 was not written.\n\n%3")
                              .arg(tr(c.label), path, QString::fromStdString(e.what())));
    return false;
  }
  try {
    // Temporary file + rename: a failure leaves no half-written file and any old file intact.
    io::writeFileAtomically(path.toStdString(), result.bytes);
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Export failed"),
                          tr("Cannot write %1:\n%2\n\nNothing was written; a file already there "
                             "is unchanged.")
                              .arg(path, QString::fromStdString(e.what())));
    return false;
  }
  written_ = path;
  warnings_.clear();
  for (const auto& w : result.warnings) warnings_ << QString::fromStdString(w);
  QSettings settings;
  settings.setValue(QStringLiteral("export/format"), format_->currentData());
  settings.setValue(QStringLiteral("export/folder"), QFileInfo(path).absolutePath());
  if (!warnings_.isEmpty())
    QMessageBox::warning(this, tr("Exported, with warnings"),
                         tr("%1 written (%2, %3 bytes). Before loading it, note:\n\n- %4")
                             .arg(path, tr(c.label))
                             .arg(result.bytes.size())
                             .arg(warnings_.join(QStringLiteral("\n- "))));
  return true;
}

void showExportDialog(const io::CalibrationFile& calibration, const QString& sourceName,
                      QWidget* parent) {
  ExportDialog dialog(calibration, sourceName, parent);
  dialog.exec();
}

}  // namespace magcal::ui
