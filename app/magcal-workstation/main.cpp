// magcal-workstation [--demo] [--lang zh_CN|en]
// Without --demo the window opens on the devices used last time (QSettings).
#include <QApplication>
#include <QCommandLineParser>

#include "ui/application_setup.h"
#include "ui/main_window.h"
#include "ui/point_cloud_view.h"

int main(int argc, char** argv) {
  magcal::ui::prepareOpenGlFormat();
  QApplication app(argc, argv);
  magcal::ui::setApplicationIdentity();
  QCommandLineParser parser;
  parser.setApplicationDescription(
      QApplication::translate("main", "Magnetometer calibration workstation"));
  parser.addHelpOption();
  parser.addVersionOption();
  QCommandLineOption demo(
      QStringLiteral("demo"),
      QApplication::translate("main", "Open on the simulated AHRS and reference IMU."));
  QCommandLineOption lang(QStringLiteral("lang"),
                          QApplication::translate("main", "User interface language."),
                          QStringLiteral("code"));
  parser.addOption(demo);
  parser.addOption(lang);
  parser.process(app);
  magcal::ui::installTranslations(parser.value(lang));

  magcal::ui::MainWindowOptions options;
  options.demo = parser.isSet(demo);
  magcal::ui::MainWindow window(options);
  window.resize(1500, 900);
  window.show();
  return app.exec();
}
