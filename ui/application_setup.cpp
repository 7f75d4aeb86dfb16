#include "ui/application_setup.h"

#include <QApplication>
#include <QDir>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

#include "ui/report/report_render.h"

// Resources of a static library are not registered unless something references them.
static void initResources() { Q_INIT_RESOURCE(icons); }

namespace magcal::ui {

void setApplicationIdentity() {
  initResources();
  QApplication::setOrganizationName(QStringLiteral("MagCal"));
  QApplication::setApplicationName(QStringLiteral("MagCal Workstation"));
  QApplication::setApplicationVersion(QStringLiteral("0.1.0"));
}

QString installTranslations(const QString& language) {
  QString code = language;
  if (code.isEmpty()) code = QSettings().value(QStringLiteral("ui/language")).toString();
  if (code.isEmpty()) code = QLocale::system().name();
  static QTranslator* translator = nullptr;
  if (translator) {
    QApplication::removeTranslator(translator);
    delete translator;
    translator = nullptr;
  }
  if (code.startsWith(QLatin1String("en"))) return QStringLiteral("en");
  // .qm files: bin/translations in a build tree, share/magcal-workstation/translations installed.
  auto* t = new QTranslator(qApp);
  const QString dir = report::translationsDirectory();
  if (t->load(QStringLiteral("magcal_") + code, dir)) {
    QApplication::installTranslator(t);
    translator = t;
    return code;
  }
  delete t;
  return QStringLiteral("en");
}

}  // namespace magcal::ui
