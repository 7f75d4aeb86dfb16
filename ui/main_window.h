#pragma once
// The workstation window: device panels (AHRS and reference) in a dock, the live dashboard in the
// centre, menus and shortcuts, status bar; window layout, devices and last files persist in
// QSettings. The calibration wizard and report export are opened from here.
#include <QMainWindow>
#include <QPointer>
#include <memory>
#include <optional>

#include "ui/device_panel.h"
#include "ui/session_file.h"

namespace magcal::ui {

class CalibrationWizard;
class DeviceSession;
class HistoryView;
class LiveDashboard;

struct MainWindowOptions {
  bool demo = false;  ///< connect both panels to the simulated devices at start-up
  double simulatedReferenceRateHz = 0.0;  ///< the simulated reference's rate (0: 100 Hz)
};

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(const MainWindowOptions& options = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  [[nodiscard]] LiveDashboard* dashboard() const { return dashboard_; }
  [[nodiscard]] DevicePanel* panel(DeviceRole role) const {
    return role == DeviceRole::Ahrs ? ahrsPanel_ : referencePanel_;
  }
  [[nodiscard]] DeviceSession* session() const { return session_; }
  /// The wizard window while it is open (nullptr otherwise).
  [[nodiscard]] CalibrationWizard* wizard() const;
  /// The history window while it is open (nullptr otherwise).
  [[nodiscard]] HistoryView* historyView() const;
  /// The session loaded or last saved (what a new wizard starts from).
  [[nodiscard]] const std::optional<SessionFile>& currentSession() const { return current_; }
  /// File > Export calibration... (enabled once a calibration is loaded or fitted).
  [[nodiscard]] QAction* exportAction() const { return exportAction_; }

  /// Reads and applies a session file; on a malformed file nothing changes and the InputError
  /// (file and what is wrong) is rethrown. The GUI action shows it in a message box.
  void openSession(const QString& path);
  /// Saves what the open wizard (or the last one) has produced, plus the live calibration.
  void saveSession(const QString& path);

 public slots:
  void openWizard();
  void openSessionFile();
  void saveSessionFile();
  void openCalibrationFile();
  void saveCalibrationFile();
  /// File > Export calibration...: the loaded or fitted calibration for an autopilot, a
  /// firmware or MATLAB (ui/export_dialog.h).
  void exportCalibrationFile();
  void showPreferences();
  void showHistory();  ///< Tools > History...: the calibration history of each device
  void showAbout();

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void updateExpectedField();
  bool demo_ = false;
  void restoreSettings();
  void saveSettings() const;
  [[nodiscard]] SessionFile collectSession() const;
  /// The calibration File > Export writes (opened, from a session, or fitted by the wizard).
  void setExportableCalibration(std::optional<io::CalibrationFile> file, const QString& name);
  LiveDashboard* dashboard_;
  QPointer<CalibrationWizard> wizard_;
  QPointer<HistoryView> history_;
  std::optional<SessionFile> current_;
  std::optional<io::CalibrationFile> exportable_;
  QString exportableName_;
  QAction* exportAction_ = nullptr;
  DevicePanel* ahrsPanel_;
  DevicePanel* referencePanel_;
  DeviceSession* session_;
};

}  // namespace magcal::ui
