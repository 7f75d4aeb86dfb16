#include "ui/main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QVBoxLayout>

#include "ui/device_session.h"
#include "ui/live_dashboard.h"
#include "ui/point_cloud_view.h"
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

  buildMenus();
  statusBar()->showMessage(tr("Ready. Choose devices on the left, or Tools > Calibration wizard."));
  restoreSettings();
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

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open calibration..."), this, &MainWindow::openCalibrationFile,
                  QKeySequence::Open);
  file->addAction(tr("&Save calibration..."), this, &MainWindow::saveCalibrationFile,
                  QKeySequence::Save);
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
  tools->addAction(tr("&Preferences..."), this, &MainWindow::showPreferences,
                   QKeySequence::Preferences);
  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About MagCal Workstation"), this, &MainWindow::showAbout);
  (void)wizard;
}

void MainWindow::openWizard() {
  auto* wizard = new CalibrationWizard(session_, dashboard_->expectedField(), this);
  wizard->setAttribute(Qt::WA_DeleteOnClose);
  connect(wizard, &QWizard::finished, this, [this, wizard](int) {
    if (wizard->state().fit)
      dashboard_->setCalibration(wizard->state().fit->calibration, tr("from the wizard"));
  });
  wizard->show();
}

void MainWindow::openCalibrationFile() {}

void MainWindow::saveCalibrationFile() {}

void MainWindow::showPreferences() {}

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
