// Export from the GUI as a person does it: File > Open calibration (typing the name into the file
// dialog), File > Export calibration..., a format picked from the list, the file name typed (into
// the file dialog behind Browse... or straight into the dialog's field), Export. Each written file
// must equal what `magcal export` writes for the same calibration file. A folder that does not
// exist gives an error naming the file and the reason, and nothing is written. The wizard's Finish
// page exports its fit: the ArduPilot formula applied to the raw samples gives W (raw - b).
#include <QAbstractItemView>
#include <QComboBox>
#include <QCompleter>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPointer>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>
#include <functional>
#include <map>
#include <memory>

#include "core/calibration/fit.h"
#include "core/io/magnetometer_reader.h"
#include "ui/export_dialog.h"
#include "ui/main_window.h"
#include "ui/wizard/pages.h"
#include "ui_test_support.h"

using namespace magcal;
using namespace magcal::ui;

namespace {

constexpr int kModalTimeoutMs = 20000;

// Runs `act` once on the first visible modal widget of type T (polled every 50 ms). Dialogs run
// their own event loop inside the click that opens them, so the reaction is set up before.
// Returns the polling timer, to stop it when the widget may never come (a message box).
template <typename T>
QPointer<QTimer> onNextModal(std::function<void(T*)> act) {
  auto* timer = new QTimer;
  auto clock = std::make_shared<QElapsedTimer>();
  clock->start();
  QObject::connect(timer, &QTimer::timeout, [timer, clock, act] {
    auto* w = qobject_cast<T*>(QApplication::activeModalWidget());
    if (!w || !w->isVisible()) {
      if (clock->elapsed() > kModalTimeoutMs) timer->deleteLater();
      return;
    }
    timer->stop();
    timer->deleteLater();
    act(w);
  });
  timer->start(50);
  return timer;
}

void stopWaiting(const QPointer<QTimer>& timer) {
  if (timer) timer->deleteLater();
}

// In Qt's file dialog: goes to the file's folder, types its name and clicks Open / Save. (Typing a
// whole path makes the dialog chase each folder as it is typed, which a test cannot wait for.)
void typeIntoFileDialog(QFileDialog* dialog, const QString& path) {
  const QFileInfo info(path);
  dialog->setDirectory(info.absolutePath());
  auto* name = dialog->findChild<QLineEdit*>(QStringLiteral("fileNameEdit"));
  auto* box = dialog->findChild<QDialogButtonBox*>(QStringLiteral("buttonBox"));
  if (!name || !box) return;
  QTest::keyClick(name, Qt::Key_A, Qt::ControlModifier);  // replace what the dialog proposes
  QTest::keyClicks(name, info.fileName());
  if (name->completer() && name->completer()->popup()) name->completer()->popup()->hide();
  for (QAbstractButton* b : box->buttons())
    if (box->buttonRole(b) == QDialogButtonBox::AcceptRole) QTest::mouseClick(b, Qt::LeftButton);
}

// Opens the combo box's list, points at the entry and takes it with Enter (the list ignores a
// click released right after it opened, as a person's first click would be).
void chooseInCombo(QComboBox* combo, const QString& text) {
  QTest::mouseClick(combo, Qt::LeftButton);
  QAbstractItemView* view = combo->view();
  const int row = combo->findText(text);
  if (row < 0) return;
  for (int i = 0; i < 40 && !view->isVisible(); ++i) QTest::qWait(50);
  const QModelIndex index = combo->model()->index(row, 0);
  QTest::mouseMove(view->viewport(), view->visualRect(index).center());
  QTest::qWait(50);
  if (view->currentIndex() != index) view->setCurrentIndex(index);  // no hover under Xvfb
  QTest::keyClick(view, Qt::Key_Return);
  for (int i = 0; i < 40 && view->isVisible(); ++i) QTest::qWait(50);
  if (view->isVisible()) combo->hidePopup();
}

QByteArray readAll(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// ArduPilot's NAME,VALUE lines as a map (comments skipped).
std::map<QString, double> arduPilotParams(const QByteArray& text) {
  std::map<QString, double> params;
  for (const QByteArray& line : text.split('\n')) {
    if (line.isEmpty() || line.startsWith('#')) continue;
    const QList<QByteArray> parts = line.split(',');
    if (parts.size() == 2) params[QString::fromLatin1(parts[0])] = parts[1].toDouble();
  }
  return params;
}

struct Case {
  QString format;  ///< the CLI's name
  QString label;   ///< what the person picks in the list
  QString file;
  bool viaFileDialog;  ///< Browse... and type into the file dialog, else type into the field
};

}  // namespace

class ExportTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() {
    // Qt's own file dialog, whose name field a test can type into (also without a desktop).
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);
    QVERIFY(dir_.isValid());
    // Settings of this run only: a last folder remembered from another run must not steer the
    // file dialogs.
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.filePath("settings"));
    // With $MAGCAL_TEST_OUTPUT set, the exported files stay there to be looked at.
    if (!qEnvironmentVariableIsEmpty("MAGCAL_TEST_OUTPUT")) dir_.setAutoRemove(false);
    QCOMPARE(run({"simulate", "--scenario", "tumble", "--samples", "400", "--seed", "11", "-o",
                  "sim.csv", "--truth", "truth.json"}),
             0);
    QCOMPARE(run({"fit", "sim.csv", "-o", "cal.json"}), 0);
  }

  void mainWindowExportsWhatTheCliWrites() {
    MainWindow window;
    QVERIFY(magcal::test::showAndWaitExposed(window, {1400, 900}));
    QVERIFY(!window.exportAction()->isEnabled());  // nothing loaded yet

    onNextModal<QFileDialog>(
        [this](QFileDialog* d) { typeIntoFileDialog(d, dir_.filePath("cal.json")); });
    magcal::test::clickMenu(window, QStringLiteral("File"), QStringLiteral("Open calibration..."));
    QTRY_VERIFY(window.exportAction()->isEnabled());

    const std::vector<Case> cases = {
        {"ardupilot", "ArduPilot parameters", "gui.param", true},
        {"px4", "PX4 parameters", "gui.params", false},
        {"motioncal-eeprom", "MotionCal EEPROM image", "gui.bin", false},
        {"c-header", "C header", "gui.h", true},
        {"matlab", "MATLAB (A, b, expmfs)", "gui.m", false},
    };
    for (const Case& c : cases) {
      const QString target = dir_.filePath(c.file);
      auto warnings = std::make_shared<QString>();
      auto chosen = std::make_shared<QString>();
      onNextModal<ExportDialog>([&, target, warnings, chosen](ExportDialog* dialog) {
        chooseInCombo(dialog->findChild<QComboBox*>(QStringLiteral("exportFormat")), c.label);
        *chosen = QString::fromLatin1(exporting::formatName(dialog->format()).data());
        if (c.viaFileDialog) {
          onNextModal<QFileDialog>([target](QFileDialog* d) { typeIntoFileDialog(d, target); });
          QTest::mouseClick(dialog->findChild<QPushButton*>(QStringLiteral("exportBrowse")),
                            Qt::LeftButton);
        } else {
          auto* path = dialog->findChild<QLineEdit*>(QStringLiteral("exportPath"));
          path->clear();
          QTest::keyClicks(path, target);
        }
        // PX4 always warns (CAL_MAGn_ID); a warning box is answered and its text kept.
        const auto waiting = onNextModal<QMessageBox>([warnings](QMessageBox* box) {
          *warnings = box->text();
          QTest::mouseClick(box->buttons().first(), Qt::LeftButton);
        });
        QTest::mouseClick(dialog->findChild<QPushButton*>(QStringLiteral("exportButton")),
                          Qt::LeftButton);
        stopWaiting(waiting);
      });
      magcal::test::clickMenu(window, QStringLiteral("File"),
                              QStringLiteral("Export calibration..."));
      QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(target), kModalTimeoutMs);
      QTRY_VERIFY(!QApplication::activeModalWidget());
      QCOMPARE(*chosen, c.format);
      const QString cli = dir_.filePath("cli-" + c.file);
      QCOMPARE(run({"export", "cal.json", "--format", c.format, "-o", cli}), 0);
      const QByteArray written = readAll(target);
      QVERIFY2(!written.isEmpty(), qPrintable(c.format));
      QVERIFY2(written == readAll(cli), qPrintable(c.format + ": differs from magcal export"));
      if (c.format == QLatin1String("px4"))
        QVERIFY2(warnings->contains(QStringLiteral("CAL_MAG0_ID")), qPrintable(*warnings));
    }
    QCOMPARE(readAll(dir_.filePath("gui.bin")).size(), 68);
    QVERIFY(window.statusBar()->currentMessage().contains(QStringLiteral("gui.m")));
  }

  // A folder that does not exist: the error names the file and the reason; nothing is written.
  void writeFailureNamesTheFile() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    onNextModal<QFileDialog>(
        [this](QFileDialog* d) { typeIntoFileDialog(d, dir_.filePath("cal.json")); });
    magcal::test::clickMenu(window, QStringLiteral("File"), QStringLiteral("Open calibration..."));
    QTRY_VERIFY(window.exportAction()->isEnabled());
    const QString target = dir_.filePath("no-such-folder/out.param");
    auto error = std::make_shared<QString>();
    auto stillOpen = std::make_shared<bool>(false);
    onNextModal<ExportDialog>([target, error, stillOpen](ExportDialog* dialog) {
      auto* path = dialog->findChild<QLineEdit*>(QStringLiteral("exportPath"));
      path->clear();
      QTest::keyClicks(path, target);
      onNextModal<QMessageBox>([error](QMessageBox* box) {
        *error = box->text();
        QTest::mouseClick(box->buttons().first(), Qt::LeftButton);
      });
      QTest::mouseClick(dialog->findChild<QPushButton*>(QStringLiteral("exportButton")),
                        Qt::LeftButton);
      // The dialog stays open for another name; the person then cancels.
      *stillOpen = dialog->isVisible();
      dialog->reject();
    });
    magcal::test::clickMenu(window, QStringLiteral("File"),
                            QStringLiteral("Export calibration..."));
    QTRY_VERIFY_WITH_TIMEOUT(!error->isEmpty(), kModalTimeoutMs);
    QTRY_VERIFY(!QApplication::activeModalWidget());
    QVERIFY(*stillOpen);
    QVERIFY2(error->contains(target), qPrintable(*error));
    QVERIFY2(error->contains(QStringLiteral("No such file or directory")), qPrintable(*error));
    QVERIFY(!QDir(dir_.filePath("no-such-folder")).exists());
  }

  // The Finish page's button exports the wizard's fit: ArduPilot's own formula,
  // corrected_mG = M (SCALE (raw_mG + OFS)), applied to the raw samples gives 10 W (raw - b).
  void finishPageExportsTheFit() {
    const auto data = io::readMagnetometerFile(dir_.filePath("sim.csv").toStdString());
    WizardState state;
    state.path = WizardPath::MagnetometerOnly;
    state.raw = data.mag;
    FitOptions options;
    options.unit = data.unit;
    state.fit = fitCalibration(state.raw, options);
    state.expected.totalUt = state.fit->calibration.fieldStrength;
    FinishPage page(state);
    page.initializePage();
    QVERIFY(magcal::test::showAndWaitExposed(page, {900, 600}));
    auto* button = page.findChild<QPushButton*>(QStringLiteral("finishExport"));
    QVERIFY(button && button->isVisible() && button->isEnabled());
    const QString target = dir_.filePath("finish.param");
    onNextModal<ExportDialog>([target](ExportDialog* dialog) {
      chooseInCombo(dialog->findChild<QComboBox*>(QStringLiteral("exportFormat")),
                    QStringLiteral("ArduPilot parameters"));
      onNextModal<QFileDialog>([target](QFileDialog* d) { typeIntoFileDialog(d, target); });
      QTest::mouseClick(dialog->findChild<QPushButton*>(QStringLiteral("exportBrowse")),
                        Qt::LeftButton);
      QTest::mouseClick(dialog->findChild<QPushButton*>(QStringLiteral("exportButton")),
                        Qt::LeftButton);
    });
    QTest::mouseClick(button, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(target), kModalTimeoutMs);
    QTRY_VERIFY(!QApplication::activeModalWidget());

    auto p = arduPilotParams(readAll(target));
    for (const char* name : {"COMPASS_OFS_X", "COMPASS_DIA_X", "COMPASS_ODI_Z", "COMPASS_SCALE"})
      QVERIFY2(p.count(QString::fromLatin1(name)), name);
    Eigen::Matrix3d m;
    m << p["COMPASS_DIA_X"], p["COMPASS_ODI_X"], p["COMPASS_ODI_Y"], p["COMPASS_ODI_X"],
        p["COMPASS_DIA_Y"], p["COMPASS_ODI_Z"], p["COMPASS_ODI_Y"], p["COMPASS_ODI_Z"],
        p["COMPASS_DIA_Z"];
    const Eigen::Vector3d ofs(p["COMPASS_OFS_X"], p["COMPASS_OFS_Y"], p["COMPASS_OFS_Z"]);
    const double scale = p["COMPASS_SCALE"];
    const auto& cal = state.fit->calibration;
    QCOMPARE(QString::fromStdString(cal.unit), QStringLiteral("uT"));
    constexpr double kMilligaussPerMicrotesla = 10.0;
    double worst = 0;
    for (const auto& raw : state.raw) {
      const Eigen::Vector3d ardupilot = m * (scale * (kMilligaussPerMicrotesla * raw + ofs));
      const Eigen::Vector3d expected = kMilligaussPerMicrotesla * cal.apply(raw);
      worst = std::max(worst, (ardupilot - expected).norm() / expected.norm());
    }
    QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
  }

 private:
  // magcal in the test folder, so file names in its messages match the GUI's (cal.json).
  int run(const QStringList& args) {
    QProcess p;
    p.setWorkingDirectory(dir_.path());
    p.start(QStringLiteral(MAGCAL_BIN_DIR "/magcal"), args);
    p.waitForFinished(120000);
    if (p.exitCode() != 0) qWarning("%s", p.readAllStandardError().constData());
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
  }

  QTemporaryDir dir_{magcal::test::outputDir() + QStringLiteral("/export-XXXXXX")};
};

MAGCAL_GUI_TEST_MAIN(ExportTest)
#include "ui_export_test.moc"
