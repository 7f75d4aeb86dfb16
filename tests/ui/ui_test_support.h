#pragma once
// Shared by the GUI tests: a main() that prepares VTK's OpenGL format and isolated QSettings,
// the screenshot folder, and an event-loop stall monitor.
#include <QApplication>
#include <QElapsedTimer>
#include <QMainWindow>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QtTest>

#include "ui/main_window.h"
#include "ui/point_cloud_view.h"

class QWidget;

namespace magcal::test {

/// Options of the workstation opened as `magcal-workstation --demo` does: both panels on the
/// simulated devices; `referenceRateHz` 0 keeps the simulated reference's default rate.
magcal::ui::MainWindowOptions demoOptions(double referenceRateHz = 0.0);
/// Resizes and shows a top-level widget and waits until the window system has exposed it (what
/// every GUI test does before it clicks); false if it never was.
[[nodiscard]] bool showAndWaitExposed(QWidget& widget, QSize size);

/// $MAGCAL_TEST_OUTPUT/ui (created), else a folder under the system temp dir.
QString outputDir();
/// Grabs the widget (VTK views included) into outputDir()/name.png; returns the path.
QString saveScreenshot(QWidget* widget, const QString& name);
/// Number of distinct colours in a widget grab: a blank or black window has one or two.
int distinctColours(const QImage& image);

/// Clicks a menu bar entry, then an (enabled) entry of the menu it opens, as a person would; the
/// texts are compared without their '&' shortcut markers.
void clickMenu(QMainWindow& window, const QString& menuText, const QString& actionText);

/// Runs the GUI thread's event loop for `ms`, as QApplication::exec() does: unlike QTest::qWait,
/// which sleeps up to 10 ms whenever no event is pending, and so adds that to a timed stall.
void runEventLoopFor(int ms);

/// Measures the longest gap between 2 ms timer ticks on the GUI thread: how long the event loop
/// was blocked (a blocked loop delays every repaint and input event by as much). While the test
/// waits in QTest::qWait or QTRY_*, the figure includes up to 10 ms of their sleeping; wait with
/// runEventLoopFor() where the stall itself is the result.
class StallMonitor : public QObject {
 public:
  StallMonitor();
  void start();
  void stop();
  [[nodiscard]] double longestStallMs() const { return longest_ / 1e6; }

 private:
  QTimer timer_;
  QElapsedTimer clock_;
  qint64 last_ = 0, longest_ = 0;
};

int runTests(QObject* test, int argc, char** argv);

}  // namespace magcal::test

#define MAGCAL_GUI_TEST_MAIN(TestClass)               \
  int main(int argc, char** argv) {                   \
    magcal::ui::prepareOpenGlFormat();                \
    QApplication app(argc, argv);                     \
    TestClass test;                                   \
    return magcal::test::runTests(&test, argc, argv); \
  }
