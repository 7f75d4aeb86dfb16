#include "ui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDate>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QVBoxLayout>

#include "core/geomag/wmm.h"
#include "core/io/calibration_file.h"
#include "ui/application_setup.h"
#include "ui/device_session.h"
#include "ui/export_dialog.h"
#include "ui/history_recording.h"
#include "ui/history_view.h"
#include "ui/live_dashboard.h"
#include "ui/point_cloud_view.h"
#include "ui/preferences_dialog.h"
#include "ui/session_file.h"
#include "ui/wizard/calibration_wizard.h"

namespace magcal::ui {

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent)
    : QMainWindow(parent),
      dashboard_(new LiveDashboard(this)),
      ahrsPanel_(new DevicePanel(tr("AHRS under calibration"), QStringLiteral("mahrs"))),
      referencePanel_(new DevicePanel(tr("Reference IMU"), QStringLiteral("xsens"))),
      session_(new DeviceSession(this)) {
  setObjectName(QStringLiteral("MainWindow"));
  setWindowTitle(tr("MagCal Workstation"));
  setWindowIcon(QIcon(QStringLiteral(":/icons/magcal.svg")));
  setCentralWidget(dashboard_);

  auto* devices = new QWidget;
  auto* layout = new QVBoxLayout(devices);
  layout->addWidget(ahrsPanel_);
  layout->addWidget(referencePanel_);
  layout->addStretch(1);
  auto* dock = new QDockWidget(tr("Devices"), this);
  dock->setObjectName(QStringLiteral("DevicesDock"));
  dock->setWidget(devices);
  addDockWidget(Qt::LeftDockWidgetArea, dock);

  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
    DevicePanel* p = panel(role);
    connect(p, &DevicePanel::connectRequested, this,
            [this, role](const DeviceChoice& c) { session_->connectDevice(role, c); });
    connect(p, &DevicePanel::disconnectRequested, this,
            [this, role] { session_->disconnectDevice(role); });
  }
  connect(session_, &DeviceSession::statusChanged, this,
          [this](DeviceRole role, const LinkStatus& s) {
            panel(role)->setStatus(s);
            if (s.state == LinkState::Lost)
              statusBar()->showMessage(
                  tr("%1 lost: samples so far are kept; press Connect to reconnect")
                      .arg(role == DeviceRole::Ahrs ? tr("AHRS") : tr("Reference")));
          });
  connect(session_, &DeviceSession::samplesArrived, dashboard_, &LiveDashboard::addSamples);
  dashboard_->attachSession(session_);

  buildMenus();
  statusBar()->showMessage(tr("Ready. Choose devices on the left, or Tools > Calibration wizard."));
  restoreSettings();
  demo_ = options.demo;
  updateExpectedField();
  session_->setSimulatedReferenceRate(options.simulatedReferenceRateHz);
  if (options.demo) {
    DeviceChoice ahrs{QStringLiteral("mahrs"), QStringLiteral("simulated"), 115200};
    DeviceChoice reference{QStringLiteral("xsens"), QStringLiteral("simulated"), 115200};
    ahrsPanel_->setChoice(ahrs);
    referencePanel_->setChoice(reference);
    session_->connectDevice(DeviceRole::Ahrs, ahrs);
    session_->connectDevice(DeviceRole::Reference, reference);
    statusBar()->showMessage(
        tr("Demo: simulated AHRS and reference IMU. Tools > Calibration wizard (Ctrl+W) "
           "walks through a calibration."));
  }
}

MainWindow::~MainWindow() = default;

CalibrationWizard* MainWindow::wizard() const { return wizard_.data(); }

HistoryView* MainWindow::historyView() const { return history_.data(); }

void MainWindow::showHistory() {
  if (!history_) {
    history_ = new HistoryView(historyDatabase(), session_, this);
    history_->setAttribute(Qt::WA_DeleteOnClose);
  } else {
    history_->reload();
  }
  history_->show();
  history_->raise();
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open session..."), this, &MainWindow::openSessionFile, QKeySequence::Open);
  file->addAction(tr("&Save session..."), this, &MainWindow::saveSessionFile, QKeySequence::Save);
  file->addSeparator();
  file->addAction(tr("Open &calibration..."), this, &MainWindow::openCalibrationFile,
                  QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  file->addAction(tr("Save c&alibration..."), this, &MainWindow::saveCalibrationFile,
                  QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
  exportAction_ =
      file->addAction(tr("&Export calibration..."), this, &MainWindow::exportCalibrationFile,
                      QKeySequence(Qt::CTRL | Qt::Key_E));
  exportAction_->setEnabled(false);
  exportAction_->setStatusTip(
      tr("Write the calibration for ArduPilot, PX4, a MotionCal board, C or MATLAB"));
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  view->addAction(
      tr("&Reset 3-D view"), this, [this] { dashboard_->view()->resetView(); },
      QKeySequence(Qt::Key_R | Qt::CTRL));
  QAction* wire = view->addAction(tr("Ellipsoid as &wireframe"));
  wire->setCheckable(true);
  connect(wire, &QAction::toggled, this, [this](bool on) { dashboard_->view()->setWireframe(on); });
  QAction* calibrated = view->addAction(tr("Show &calibrated samples"));
  calibrated->setCheckable(true);
  calibrated->setShortcut(QKeySequence(Qt::Key_K | Qt::CTRL));
  connect(calibrated, &QAction::toggled, this,
          [this](bool on) { dashboard_->view()->setShowCalibrated(on); });
  view->addAction(tr("&Clear samples"), this, [this] { dashboard_->clear(); });

  QMenu* tools = menuBar()->addMenu(tr("&Tools"));
  QAction* wizard =
      tools->addAction(QIcon(QStringLiteral(":/icons/wizard.svg")), tr("Calibration &wizard..."),
                       this, &MainWindow::openWizard, QKeySequence(Qt::Key_W | Qt::CTRL));
  tools->addAction(tr("&History..."), this, &MainWindow::showHistory,
                   QKeySequence(Qt::Key_H | Qt::CTRL));
  tools->addAction(tr("&Preferences..."), this, &MainWindow::showPreferences,
                   QKeySequence::Preferences);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About MagCal Workstation"), this, &MainWindow::showAbout);
  (void)wizard;
}

void MainWindow::openWizard() {
  if (wizard_) {
    wizard_->raise();
    wizard_->activateWindow();
    return;
  }
  auto* wizard = new CalibrationWizard(session_, dashboard_->expectedField(), this);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  if (current_ && !current_->raw.empty()) {
    // Continue an opened session: its samples are collected, so the wizard starts at the fit.
    restoreWizard(*current_, wizard->state());
    wizard->numberTitles();  // the session decides the path
    wizard->setStartId(CalibrationWizard::Fit);
  }
  connect(wizard, &QWizard::finished, this, [this, wizard](int) {
    if (wizard->state().fit)
      dashboard_->setCalibration(wizard->state().fit->calibration, tr("from the wizard"));
    // The dashboard corrects the heading as the wizard validated it (network only).
    const auto& st = wizard->state();
    if (st.models && st.chosenMethod == QStringLiteral("network"))
      dashboard_->setHeadingCorrection(st.models->network);
    if (!wizard->state().raw.empty()) current_ = sessionFromWizard(wizard->state());
    // Verify only fits nothing to take away: its fresh fit is a comparison, not a calibration.
    if (current_ && current_->calibration && wizard->state().fit &&
        wizard->state().path != WizardPath::VerifyOnly)
      setExportableCalibration(current_->calibration, tr("the wizard's fit"));
  });
  wizard_ = wizard;
  wizard->show();
}

SessionFile MainWindow::collectSession() const {
  SessionFile s;
  if (wizard_)
    s = sessionFromWizard(wizard_->state());
  else if (current_)
    s = *current_;
  else
    s.createdUtc = s.dateUtc = io::utcNowIso8601();
  s.createdUtc = io::utcNowIso8601();
  s.expected = dashboard_->expectedField();
  QSettings settings;
  if (s.operatorName.empty())
    s.operatorName = settings.value(QStringLiteral("report/operator")).toString().toStdString();
  if (s.location.empty())
    s.location = settings.value(QStringLiteral("report/location")).toString().toStdString();
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
    SessionDevice& d = role == DeviceRole::Ahrs ? s.ahrs : s.reference;
    if (!d.protocol.empty()) continue;
    const DeviceChoice c = panel(role)->choice();
    d.protocol = c.protocol.toStdString();
    d.port = c.port.toStdString();
    d.baud = c.baud;
  }
  return s;
}

void MainWindow::saveSession(const QString& path) {
  SessionFile s = collectSession();
  writeSessionFile(path.toStdString(), s);
  current_ = std::move(s);
  QSettings().setValue(QStringLiteral("files/lastSession"), path);
  statusBar()->showMessage(
      tr("Session saved to %1 (%2 samples, %3)")
          .arg(path)
          .arg(current_->raw.size())
          .arg(current_->calibration ? tr("with calibration") : tr("no calibration yet")));
}

void MainWindow::openSession(const QString& path) {
  SessionFile s = readSessionFile(path.toStdString());  // throws before anything changes
  if (wizard_) wizard_->close();
  dashboard_->clear();
  dashboard_->setExpectedField(s.expected);
  dashboard_->view()->setRaw(s.raw);
  if (s.calibration)
    dashboard_->setCalibration(s.calibration->fit.calibration,
                               tr("session %1").arg(QFileInfo(path).fileName()));
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
    const SessionDevice& d = role == DeviceRole::Ahrs ? s.ahrs : s.reference;
    if (!d.protocol.empty())
      panel(role)->setChoice(
          {QString::fromStdString(d.protocol), QString::fromStdString(d.port), d.baud});
  }
  setExportableCalibration(s.calibration, QFileInfo(path).fileName());
  current_ = std::move(s);
  QSettings().setValue(QStringLiteral("files/lastSession"), path);
  statusBar()->showMessage(
      tr("Session %1: %2 samples, %3 heading samples%4. Tools > Calibration wizard continues "
         "from the fit.")
          .arg(QFileInfo(path).fileName())
          .arg(current_->raw.size())
          .arg(current_->recording.t.size())
          .arg(current_->calibration ? tr(", calibration applied") : QString()));
}

void MainWindow::openSessionFile() {
  QSettings settings;
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open session"), settings.value(QStringLiteral("files/lastSession")).toString(),
      tr("MagCal sessions (*.json);;All files (*)"));
  if (path.isEmpty()) return;
  try {
    openSession(path);
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot open the session"),
                          tr("Nothing was changed.\n\n%1").arg(QString::fromStdString(e.what())));
  }
}

void MainWindow::saveSessionFile() {
  QSettings settings;
  QString suggestion = settings.value(QStringLiteral("files/lastSession")).toString();
  if (suggestion.isEmpty())
    suggestion = QStringLiteral("magcal-session-") +
                 QDate::currentDate().toString(QStringLiteral("yyyyMMdd")) +
                 QStringLiteral(".json");
  // A failed save (full disk, no permission) leaves the target as it was and the session in
  // memory, and offers another file until one works or the user gives up.
  for (;;) {
    const QString path = QFileDialog::getSaveFileName(this, tr("Save session"), suggestion,
                                                      tr("MagCal sessions (*.json)"));
    if (path.isEmpty()) return;
    try {
      saveSession(path);
      return;
    } catch (const std::exception& e) {
      QMessageBox box(QMessageBox::Critical, tr("Cannot save the session"),
                      tr("The session is still in memory; %1 was not changed.\n\n%2")
                          .arg(path, QString::fromStdString(e.what())),
                      QMessageBox::Cancel, this);
      QAbstractButton* elsewhere =
          box.addButton(tr("Save to another file..."), QMessageBox::AcceptRole);
      box.exec();
      if (box.clickedButton() != elsewhere) return;
      suggestion = path;
    }
  }
}

void MainWindow::openCalibrationFile() {
  QSettings settings;
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open calibration"), settings.value(QStringLiteral("files/last")).toString(),
      tr("Calibration files (*.json)"));
  if (path.isEmpty()) return;
  try {
    const io::CalibrationFile file = io::readCalibrationFile(path.toStdString());
    dashboard_->setCalibration(file.fit.calibration, QFileInfo(path).fileName());
    setExportableCalibration(file, QFileInfo(path).fileName());
    settings.setValue(QStringLiteral("files/last"), path);
    statusBar()->showMessage(tr("Calibration %1 applied to the live view").arg(path));
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot open the calibration"),
                          QString::fromStdString(e.what()));
  }
}

void MainWindow::saveCalibrationFile() {
  QSettings settings;
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Save calibration"), settings.value(QStringLiteral("files/last")).toString(),
      tr("Calibration files (*.json)"));
  if (path.isEmpty()) return;
  try {
    io::CalibrationFile file;
    file.fit.calibration = dashboard_->calibration();
    file.outputUnit = "uT";
    file.provenance.createdUtc = io::utcNowIso8601();
    file.provenance.software = "magcal-workstation 0.1.0";
    io::writeCalibrationFile(path.toStdString(), file);
    settings.setValue(QStringLiteral("files/last"), path);
  } catch (const std::exception& e) {
    QMessageBox::critical(this, tr("Cannot save the calibration"),
                          QString::fromStdString(e.what()));
  }
}

void MainWindow::setExportableCalibration(std::optional<io::CalibrationFile> file,
                                          const QString& name) {
  exportable_ = std::move(file);
  exportableName_ = name;
  exportAction_->setEnabled(exportable_.has_value());
}

void MainWindow::exportCalibrationFile() {
  if (!exportable_) return;  // the action is disabled until there is a calibration
  ExportDialog dialog(*exportable_, exportableName_, this);
  if (dialog.exec() == QDialog::Accepted)
    statusBar()->showMessage(tr("Calibration exported to %1").arg(dialog.writtenPath()));
}

void MainWindow::showPreferences() {
  PreferencesDialog dialog(this);
  if (dialog.exec() != QDialog::Accepted) return;
  updateExpectedField();
  installTranslations(QSettings().value(QStringLiteral("ui/language")).toString());
  statusBar()->showMessage(
      tr("Preferences saved; a new language applies to windows opened from now on."));
}

void MainWindow::updateExpectedField() {
  if (demo_) {
    // The simulated rig's Earth field (device/simulator/physics.h), as the WMM would give it.
    dashboard_->setExpectedField({50.0, 64.0, 3.0});
    return;
  }
  const Site site = loadSite();
  try {
    const QDate today = QDate::currentDate();
    const double year = today.year() + (today.dayOfYear() - 1) / 365.25;
    const auto f =
        geomag::WorldMagneticModel::load().field(site.latDeg, site.lonDeg, site.altM, year);
    dashboard_->setExpectedField({f.total, f.inclinationDeg, f.declinationDeg});
  } catch (const std::exception& e) {
    statusBar()->showMessage(
        tr("World magnetic model unavailable: %1").arg(QString::fromStdString(e.what())));
  }
}

void MainWindow::showAbout() {
  QMessageBox::about(
      this, tr("About MagCal Workstation"),
      tr("<b>MagCal Workstation %1</b><p>Magnetometer calibration and heading correction for "
         "micro-AHRS units: ellipsoid fit with uncertainty, BP network for residual heading "
         "error, validation before write-back.</p>")
          .arg(QApplication::applicationVersion()));
}

void MainWindow::restoreSettings() {
  QSettings s;
  restoreGeometry(s.value(QStringLiteral("window/geometry")).toByteArray());
  restoreState(s.value(QStringLiteral("window/state")).toByteArray());
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
    const QString key = role == DeviceRole::Ahrs ? QStringLiteral("devices/ahrs/")
                                                 : QStringLiteral("devices/reference/");
    if (!s.contains(key + QStringLiteral("port"))) continue;
    DeviceChoice c{s.value(key + QStringLiteral("protocol")).toString(),
                   s.value(key + QStringLiteral("port")).toString(),
                   s.value(key + QStringLiteral("baud"), 115200).toInt()};
    panel(role)->setChoice(c);
  }
}

void MainWindow::saveSettings() const {
  QSettings s;
  s.setValue(QStringLiteral("window/geometry"), saveGeometry());
  s.setValue(QStringLiteral("window/state"), saveState());
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
    const QString key = role == DeviceRole::Ahrs ? QStringLiteral("devices/ahrs/")
                                                 : QStringLiteral("devices/reference/");
    const DeviceChoice c = panel(role)->choice();
    s.setValue(key + QStringLiteral("protocol"), c.protocol);
    s.setValue(key + QStringLiteral("port"), c.port);
    s.setValue(key + QStringLiteral("baud"), c.baud);
  }
}

void MainWindow::closeEvent(QCloseEvent* event) {
  saveSettings();
  event->accept();
}

}  // namespace magcal::ui
