#include "ui_test_support.h"

#include <QScreen>

#include <QDir>
#include <QEventLoop>
#include <QMenu>
#include <QMenuBar>
#include <QSet>
#include <QStandardPaths>
#include <QWidget>
#include <algorithm>

#include "ui/application_setup.h"

namespace magcal::test {

magcal::ui::MainWindowOptions demoOptions(double referenceRateHz) {
  magcal::ui::MainWindowOptions options;
  options.demo = true;
  options.simulatedReferenceRateHz = referenceRateHz;
  return options;
}

bool showAndWaitExposed(QWidget& widget, QSize size) {
  widget.resize(size);
  widget.show();
  return QTest::qWaitForWindowExposed(&widget);
}

QString outputDir() {
  QString base = qEnvironmentVariable("MAGCAL_TEST_OUTPUT");
  if (base.isEmpty()) base = QDir::tempPath() + QStringLiteral("/magcal-test-output");
  const QString dir = base + QStringLiteral("/ui");
  QDir().mkpath(dir);
  return dir;
}

QString saveScreenshot(QWidget* widget, const QString& name) {
  const QString path = outputDir() + QLatin1Char('/') + name + QStringLiteral(".png");
  // From the X server, as a person sees it: QWidget::grab() leaves the 3-D views empty, since VTK
  // draws them into native child windows that Qt's own painting does not include.
  QPixmap shot;
  QWidget* top = widget->window();
  if (QScreen* screen = top->screen(); screen && top->isVisible()) {
    const QPoint origin = widget->mapTo(top, QPoint(0, 0));
    shot =
        screen->grabWindow(top->winId(), origin.x(), origin.y(), widget->width(), widget->height());
  }
  if (shot.isNull()) shot = widget->grab();
  shot.save(path);
  return path;
}

int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  const QImage img = image.convertToFormat(QImage::Format_RGB32);
  for (int y = 0; y < img.height(); y += 3)
    for (int x = 0; x < img.width(); x += 3) colours.insert(img.pixel(x, y));
  return colours.size();
}

void clickMenu(QMainWindow& window, const QString& menuText, const QString& actionText) {
  QMenuBar* bar = window.menuBar();
  QAction* menuAction = nullptr;
  for (QAction* a : bar->actions())
    if (a->text().remove(QLatin1Char('&')) == menuText) menuAction = a;
  QVERIFY2(menuAction, qPrintable(menuText));
  QTest::mouseClick(bar, Qt::LeftButton, {}, bar->actionGeometry(menuAction).center());
  QMenu* menu = menuAction->menu();
  QTRY_VERIFY(menu->isVisible());
  QAction* item = nullptr;
  for (QAction* a : menu->actions())
    if (a->text().remove(QLatin1Char('&')) == actionText) item = a;
  QVERIFY2(item && item->isEnabled(), qPrintable(actionText));
  QTest::mouseClick(menu, Qt::LeftButton, {}, menu->actionGeometry(item).center());
}

StallMonitor::StallMonitor() {
  timer_.setInterval(2);
  timer_.setTimerType(Qt::PreciseTimer);
  QObject::connect(&timer_, &QTimer::timeout, this, [this] {
    const qint64 now = clock_.nsecsElapsed();
    longest_ = std::max(longest_, now - last_);
    last_ = now;
  });
}

void StallMonitor::start() {
  longest_ = 0;
  clock_.start();
  last_ = 0;
  timer_.start();
}

void StallMonitor::stop() {
  // The gap up to now counts too: a stall just before stop() is still a stall.
  longest_ = std::max(longest_, clock_.nsecsElapsed() - last_);
  timer_.stop();
}

void runEventLoopFor(int ms) {
  QEventLoop loop;
  QTimer::singleShot(std::max(0, ms), Qt::PreciseTimer, &loop, &QEventLoop::quit);
  loop.exec();
}

int runTests(QObject* test, int argc, char** argv) {
  // Tests never read or overwrite the user's settings.
  QStandardPaths::setTestModeEnabled(true);
  ui::setApplicationIdentity();
  QApplication::setApplicationName(QStringLiteral("MagCal Workstation Test"));
  return QTest::qExec(test, argc, argv);
}

}  // namespace magcal::test
