#pragma once
// File > Export calibration... and the wizard's Finish page: a calibration in the format an
// autopilot, a firmware or MATLAB loads (core/export, the same bytes as `magcal export`). The
// dialog picks the format and the file; the file is written atomically, the target's warnings are
// shown, and a failure names the file and the reason.
#include <QDialog>

#include "core/export/calibration_export.h"
#include "core/io/calibration_file.h"

class QCheckBox;
class QComboBox;
class QLabel;
class QLineEdit;
class QSpinBox;

namespace magcal::ui {

class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  /// `sourceName` names the calibration in comments and messages (a file name, "the wizard").
  ExportDialog(io::CalibrationFile calibration, QString sourceName, QWidget* parent = nullptr);

  [[nodiscard]] exporting::ExportFormat format() const;
  /// What the last export wrote: the file and the warnings shown (empty before any).
  [[nodiscard]] const QString& writtenPath() const { return written_; }
  [[nodiscard]] const QStringList& shownWarnings() const { return warnings_; }

  /// Exports to the path in the dialog; true when the file was written (the dialog then closes).
  bool exportNow();

 private:
  void formatChanged();
  void browse();
  [[nodiscard]] exporting::ExportOptions options() const;

  io::CalibrationFile calibration_;
  QString sourceName_;
  QComboBox* format_;
  QLabel* description_;
  QSpinBox* instance_;
  QCheckBox* dropRotation_;
  QLineEdit* path_;
  QString written_;
  QStringList warnings_;
};

/// Opens the dialog for `calibration` (modal); used by the main window and the Finish page.
void showExportDialog(const io::CalibrationFile& calibration, const QString& sourceName,
                      QWidget* parent);

}  // namespace magcal::ui
