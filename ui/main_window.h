#pragma once
// The workstation window: device panels (AHRS and reference) in a dock, the live dashboard in the
// centre, menus and shortcuts, status bar; window layout, devices and last files persist in
// QSettings. The calibration wizard and report export are opened from here.
#include <QMainWindow>
#include <memory>

#include "ui/device_panel.h"

namespace magcal::ui {

class DeviceSession;
class LiveDashboard;

struct MainWindowOptions {
  bool demo = false;  ///< connect both panels to the simulated devices at start-up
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

 public slots:
  void openWizard();
  void openCalibrationFile();
  void saveCalibrationFile();
  void showPreferences();
  void showAbout();

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildMenus();
  void updateExpectedField();
  bool demo_ = false;
  void restoreSettings();
  void saveSettings() const;
  LiveDashboard* dashboard_;
  DevicePanel* ahrsPanel_;
  DevicePanel* referencePanel_;
  DeviceSession* session_;
};

}  // namespace magcal::ui
