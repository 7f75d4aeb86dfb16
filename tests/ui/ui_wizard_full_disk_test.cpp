// The calibration wizard's Finish page on a full disk (issue 12 item 3): the page's writers (the
// calibration file, the session, the HTML, PDF and JSON reports, and the export button's file)
// each fail with a message naming the file and the reason, leave nothing half-written (no file of
// the failed save, no temporary, earlier files byte for byte as they were), keep the wizard's
// results in memory, and saving again into a good folder writes complete files that read back.
//
// The wizard is reached as a person would: the AHRS panel's Connect (its default port, the
// simulated devices), a session with samples opened, Ctrl+W opens the wizard at the fit, Next
// through the held-out check, the write-back button, Next to Finish. Only the simulated AHRS, not
// --demo's two devices: with the reference streaming the wizard takes the reference path, whose
// heading recording runs a minute of real time. The errors: ENOSPC and EIO on one chosen
// file (its writes, or only its fsync) through the test-only LD_PRELOAD shim
// tests/support/fail_io_preload.c, which main() loads by running the test again with it; and
// RLIMIT_FSIZE (ui_full_disk_support.h: EFBIG, a write(2) cut short part-way as on a full disk).
#include <signal.h>
#include <unistd.h>

#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QtTest>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

#include "core/export/calibration_export.h"
#include "core/io/atomic_write.h"
#include "core/io/calibration_file.h"
#include "device/simulator/physics.h"
#include "ui/device_panel.h"
#include "ui/device_session.h"
#include "ui/main_window.h"
#include "ui/session_file.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/pages.h"
#include "ui_full_disk_support.h"
#include "ui_test_support.h"

using namespace magcal::ui;
using magcal::test::chooseFile;
using magcal::test::clickInBox;
using magcal::test::FileSizeLimit;
using magcal::test::ModalScript;

namespace {

// The Finish page's files in the order it writes them (finish_page.cpp).
const QStringList kSaveSuffixes = {QStringLiteral("-calibration.json"),
                                   QStringLiteral("-session.json"), QStringLiteral("-report.html"),
                                   QStringLiteral("-report.pdf"), QStringLiteral("-report.json")};

// Samples of the session the wizard continues: enough for the held-out check (every 5th held
// out) to pass its coverage gate with room to spare, few enough that the fit takes well under a
// second.
constexpr int kSamples = 600;
// RLIMIT_FSIZE for the part-way case: below the smallest file of the save, so the first file
// (the calibration) is cut short after this many bytes.
constexpr rlim_t kPartWayLimitBytes = 1024;

QString reasonOf(int error) { return QString::fromLocal8Bit(std::strerror(error)); }

/// Writes to files whose path contains `pattern` fail with `error` ("ENOSPC", "EIO"); with
/// `onFsync` only their fsync does. The shim reads these variables on every call; main() defined
/// them before any thread started, so only their values change here.
class FailingWrites {
 public:
  FailingWrites(const QString& pattern, const char* error, bool onFsync = false) {
    setenv("MAGCAL_FAIL_IO_ERRNO", error, 1);
    setenv("MAGCAL_FAIL_IO_FSYNC", onFsync ? "1" : "0", 1);
    // Writes pass while only fsync is to fail (the budget counts every selected byte).
    setenv("MAGCAL_FAIL_IO_AFTER", onFsync ? "1000000000000" : "0", 1);
    setenv("MAGCAL_FAIL_IO_PATH", pattern.toLocal8Bit().constData(), 1);
  }
  ~FailingWrites() { lift(); }
  FailingWrites(const FailingWrites&) = delete;
  FailingWrites& operator=(const FailingWrites&) = delete;
  static void lift() { setenv("MAGCAL_FAIL_IO_PATH", "", 1); }
};

/// Runs the test again with the shim preloaded (once); without it the shim's cases are skipped.
void loadFailIoShim(char** argv) {
#if defined(MAGCAL_FAIL_IO_PRELOAD) && !defined(__SANITIZE_ADDRESS__) && \
    !defined(__SANITIZE_THREAD__)
  if (std::getenv("MAGCAL_FAIL_IO_SHIM") || access(MAGCAL_FAIL_IO_PRELOAD, R_OK) != 0) return;
  std::string preload = MAGCAL_FAIL_IO_PRELOAD;
  if (const char* other = std::getenv("LD_PRELOAD"); other && *other)
    preload += ':' + std::string(other);
  setenv("LD_PRELOAD", preload.c_str(), 1);
  setenv("MAGCAL_FAIL_IO_SHIM", "1", 1);
  for (const char* name : {"MAGCAL_FAIL_IO_PATH", "MAGCAL_FAIL_IO_ERRNO", "MAGCAL_FAIL_IO_FSYNC",
                           "MAGCAL_FAIL_IO_AFTER"})
    setenv(name, "", 1);
  execv("/proc/self/exe", argv);  // returns only if it failed: go on without the shim
#else
  (void)argv;
#endif
}

/// A session as the workstation saves it after collecting: samples of the simulated AHRS's
/// sensor (its hard and soft iron) all over the sphere, no fit yet, no reference.
SessionFile collectedSession() {
  SessionFile s;
  s.createdUtc = s.dateUtc = "2026-01-01T00:00:00Z";
  s.expected = {50.0, 64.0, 3.0};  // the simulator's Earth field (physics.h)
  // The simulated AHRS's sensor (seed 1, as ui/simulated_rig.cpp) with its own noise.
  const magcal::ErrorModel sensor = magcal::sim::typicalAhrsErrors(1, false);
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, sensor.noiseSigma);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kSamples; ++i) {  // a Fibonacci sphere: even coverage
    const double z = 1.0 - 2.0 * (i + 0.5) / kSamples, r = std::sqrt(1.0 - z * z);
    const Eigen::Vector3d field =
        50.0 * Eigen::Vector3d(r * std::cos(golden * i), r * std::sin(golden * i), z);
    const Eigen::Vector3d n(noise(random), noise(random), noise(random));
    s.raw.push_back(sensor.forward(field) + n);
  }
  return s;
}

QByteArray readBytes(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

/// Every file of a folder (hidden ones too: a temporary left behind would show) and its bytes.
std::map<QString, QByteArray> folderContents(const QString& dir) {
  std::map<QString, QByteArray> files;
  for (const QString& name : QDir(dir).entryList(QDir::Files | QDir::Hidden))
    files[name] = readBytes(QDir(dir).filePath(name));
  return files;
}

/// A fresh folder holding an earlier save's files (what was saved before must survive).
std::map<QString, QByteArray> folderWithAnEarlierSave(const QString& dir) {
  QDir(dir).removeRecursively();
  QDir().mkpath(dir);
  for (const QString& suffix : kSaveSuffixes) {
    QFile f(QDir(dir).filePath(QStringLiteral("magcal-20260101-000000") + suffix));
    f.open(QIODevice::WriteOnly);
    f.write("an earlier save's " + suffix.toUtf8() + "\n");
  }
  return folderContents(dir);
}

/// The failure names the file of the save that could not be written, and why.
bool namesFileAndReason(const QString& message, const QString& dir, const QString& suffix,
                        int error) {
  const QRegularExpression named(
      QRegularExpression::escape(dir + QStringLiteral("/magcal-")) +
      QStringLiteral("\\d{8}-\\d{6}") + QRegularExpression::escape(suffix + QStringLiteral(": ")) +
      QStringLiteral(".*") + QRegularExpression::escape(reasonOf(error)));
  return named.match(message).hasMatch();
}

/// The non-comment lines of an export (its comments carry the time it was made).
QStringList exportValues(const QByteArray& bytes) {
  QStringList values;
  for (const QString& line : QString::fromUtf8(bytes).split(QLatin1Char('\n')))
    if (!line.startsWith(QLatin1Char('#')) && !line.trimmed().isEmpty()) values << line;
  return values;
}

}  // namespace

class WizardFullDiskTest : public QObject {
  Q_OBJECT

 private:
  std::unique_ptr<MainWindow> window_;
  CalibrationWizard* wizard_ = nullptr;
  FinishPage* finish_ = nullptr;
  QString root_;
  bool shim_ = false;                    ///< the fail-I/O shim is loaded and works
  std::map<QString, qint64> goodSizes_;  ///< suffix -> size, from the save into a good folder

  WizardState& state() { return wizard_->state(); }

  void clickNext() {
    QAbstractButton* next = wizard_->button(QWizard::NextButton);
    QVERIFY(next->isEnabled());
    QTest::mouseClick(next, Qt::LeftButton);
  }

  /// The files of a good save are complete and read back; remembers their sizes.
  void checkCompleteSave(const QString& dir) {
    const QStringList names = QDir(dir).entryList(QDir::Files | QDir::Hidden);
    QCOMPARE(names.size(), kSaveSuffixes.size());
    for (const QString& suffix : kSaveSuffixes) {
      const QStringList match = names.filter(QRegularExpression(
          QStringLiteral("^magcal-\\d{8}-\\d{6}") + QRegularExpression::escape(suffix) + '$'));
      QCOMPARE(match.size(), 1);
      const QString path = QDir(dir).filePath(match.first());
      goodSizes_[suffix] = QFileInfo(path).size();
      const QByteArray bytes = readBytes(path);
      if (suffix == QLatin1String("-calibration.json")) {
        const auto cal = magcal::io::readCalibrationFile(path.toStdString());
        QVERIFY((cal.fit.calibration.hardIron - state().fit->calibration.hardIron).norm() < 1e-9);
      } else if (suffix == QLatin1String("-session.json")) {
        const SessionFile saved = readSessionFile(path.toStdString());
        QCOMPARE(saved.raw.size(), state().raw.size());
        QVERIFY(saved.raw == state().raw);
        QVERIFY(saved.calibration.has_value());
        QCOMPARE(saved.operatorName, std::string("A. Technician"));  // typed on the page
      } else if (suffix == QLatin1String("-report.html")) {
        QVERIFY(bytes.trimmed().endsWith("</html>"));
      } else if (suffix == QLatin1String("-report.pdf")) {
        QVERIFY(bytes.startsWith("%PDF"));
        QVERIFY(bytes.trimmed().endsWith("%%EOF"));
      } else {
        const auto json = nlohmann::json::parse(bytes.toStdString());
        QCOMPARE(QString::fromStdString(json.at("path").get<std::string>()),
                 QStringLiteral("magnetometer_only"));
        QCOMPARE(json.at("fit").at("residual_rms_ut").get<double>(), state().fit->residualRms);
      }
    }
  }

  /// What the wizard has done is all still there.
  void checkResultsKept(std::size_t samples, const magcal::Calibration& fitted) {
    QCOMPARE(wizard_->currentId(), int(CalibrationWizard::Finish));
    QCOMPARE(state().raw.size(), samples);
    QVERIFY(state().fit.has_value());
    QVERIFY((state().fit->calibration.hardIron - fitted.hardIron).norm() == 0.0);
    QVERIFY(state().magValidation.has_value());
    QVERIFY(state().writeResult && state().writeResult->ok());
  }

 private slots:
  void initTestCase() {
    signal(SIGXFSZ, SIG_IGN);  // the file-size signal would kill the process; ignored: EFBIG
    QCoreApplication::setAttribute(Qt::AA_DontUseNativeDialogs);  // the script fills Qt's own
    root_ = magcal::test::outputDir() + QStringLiteral("/wizard_full_disk");
    QDir(root_).removeRecursively();
    QVERIFY(QDir().mkpath(root_));
    const QString opened = root_ + QStringLiteral("/collected_session.json");
    writeSessionFile(opened.toStdString(), collectedSession());
    {
      FailingWrites probe(QStringLiteral("shim_probe"), "EIO");
      try {
        magcal::io::writeFileAtomically((root_ + QStringLiteral("/shim_probe")).toStdString(),
                                        std::string("x"));
      } catch (const std::exception&) {
        shim_ = true;
      }
    }
    if (!shim_) qWarning("the fail-I/O shim is not loaded: its ENOSPC and EIO cases are skipped");

    window_ = std::make_unique<MainWindow>();
    window_->resize(1200, 800);
    window_->show();
    QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    auto* connectAhrs =
        window_->panel(DeviceRole::Ahrs)->findChild<QPushButton*>(QStringLiteral("connect"));
    QVERIFY(connectAhrs);
    QTest::mouseClick(connectAhrs, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(window_->session()->isStreaming(DeviceRole::Ahrs), 10000);
    window_->openSession(opened);

    // Tools > Calibration wizard (Ctrl+W) continues the opened session from the fit.
    window_->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(window_.get()));
    QTest::keyClick(window_.get(), Qt::Key_W, Qt::ControlModifier);
    QTRY_VERIFY_WITH_TIMEOUT((wizard_ = window_->wizard()) != nullptr, 5000);
    QVERIFY(QTest::qWaitForWindowExposed(wizard_));
    QCOMPARE(wizard_->currentId(), int(CalibrationWizard::Fit));
    QTRY_VERIFY_WITH_TIMEOUT(wizard_->currentPage()->isComplete(), 60000);
    clickNext();
    QCOMPARE(wizard_->currentId(), int(CalibrationWizard::MagValidate));
    QTRY_VERIFY_WITH_TIMEOUT(wizard_->currentPage()->isComplete(), 60000);
    clickNext();
    QCOMPARE(wizard_->currentId(), int(CalibrationWizard::Write));
    QPushButton* write = nullptr;
    for (auto* b : wizard_->currentPage()->findChildren<QPushButton*>())
      if (b->text() == QStringLiteral("Write calibration to the device")) write = b;
    QVERIFY(write && write->isEnabled());
    QTest::mouseClick(write, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(state().writeResult.has_value(), 20000);
    QVERIFY2(state().writeResult->ok(), state().writeResult->reason.c_str());
    clickNext();
    QCOMPARE(wizard_->currentId(), int(CalibrationWizard::Finish));
    finish_ = qobject_cast<FinishPage*>(wizard_->currentPage());
    QVERIFY(finish_);
    auto* operatorName = finish_->findChildren<QLineEdit*>().value(0);
    QVERIFY(operatorName);
    // Typed over what the last run left in the settings (Ctrl+A, then the name).
    QTest::keyClick(operatorName, Qt::Key_A, Qt::ControlModifier);
    QTest::keyClicks(operatorName, QStringLiteral("A. Technician"));
    QCOMPARE(operatorName->text(), QStringLiteral("A. Technician"));
  }

  // The save button onto a full disk: the session (the second file) finds no space after the
  // calibration file fitted. A dialog names the file and the reason, nothing of the save is
  // left, "Save to another folder..." saves everything there.
  void saveButtonOnAFullDiskSavesInAnotherFolder() {
    if (!shim_) QSKIP("needs the fail-I/O shim");
    const QString full = root_ + QStringLiteral("/full");
    const QString good = root_ + QStringLiteral("/good");
    const auto before = folderWithAnEarlierSave(full);
    QDir(good).removeRecursively();
    QVERIFY(QDir().mkpath(good));
    const std::size_t samples = state().raw.size();
    const magcal::Calibration fitted = state().fit->calibration;

    // Only the session's temporary: the calibration's, written before it, is complete and must
    // go too. The disk has room again once the failure's dialog is answered.
    FailingWrites disk(QStringLiteral("-session.json.tmp"), "ENOSPC");
    QString failure;
    const auto answer = clickInBox(QStringLiteral("Save to another folder..."), &failure);
    ModalScript script({chooseFile(full),
                        [&](QWidget* w) {
                          FailingWrites::lift();
                          return answer(w);
                        },
                        chooseFile(good)});
    auto* save = finish_->findChild<QPushButton*>(QStringLiteral("finishSave"));
    QVERIFY(save);
    QTest::mouseClick(save, Qt::LeftButton);  // returns when every dialog is answered
    QCOMPARE(script.done(), std::size_t(3));
    qInfo("the dialog: %s", qPrintable(failure));
    QVERIFY2(namesFileAndReason(failure, full, kSaveSuffixes[1], ENOSPC), qPrintable(failure));
    QVERIFY2(failure.contains(QStringLiteral("Nothing was saved in %1").arg(full)),
             qPrintable(failure));
    QVERIFY(folderContents(full) == before);  // nothing new, nothing changed
    checkResultsKept(samples, fitted);
    checkCompleteSave(good);
    QVERIFY2(finish_->savedText().startsWith(QStringLiteral("Saved:")),
             qPrintable(finish_->savedText()));
  }

  // Each file of the save failing on its own, the files before it written: none of the save's
  // files stays, earlier files are unchanged, the results stay in memory.
  void eachFileFailingLeavesNothing_data() {
    QTest::addColumn<int>("index");  // which file of the save fails
    QTest::addColumn<QByteArray>("error");
    QTest::addColumn<bool>("onFsync");
    for (int i = 0; i < kSaveSuffixes.size(); ++i)
      for (const char* error : {"ENOSPC", "EIO"})
        QTest::newRow(qPrintable(kSaveSuffixes[i].mid(1) + QLatin1Char(' ') + error))
            << i << QByteArray(error) << false;
    QTest::newRow("report.pdf EIO on fsync") << 3 << QByteArray("EIO") << true;
  }
  void eachFileFailingLeavesNothing() {
    QFETCH(int, index);
    QFETCH(QByteArray, error);
    QFETCH(bool, onFsync);
    if (!shim_) QSKIP("needs the fail-I/O shim");
    const QString suffix = kSaveSuffixes[index];
    const QString full = root_ + QStringLiteral("/full_") + QString::number(index) +
                         QLatin1Char('_') + QString::fromLatin1(error) + (onFsync ? "_fsync" : "");
    const auto before = folderWithAnEarlierSave(full);
    const std::size_t samples = state().raw.size();
    const magcal::Calibration fitted = state().fit->calibration;
    QString failure;
    {
      FailingWrites file(suffix + QStringLiteral(".tmp"), error.constData(), onFsync);
      try {
        finish_->saveAll(full);
      } catch (const std::exception& e) {
        failure = QString::fromStdString(e.what());
      }
    }
    QVERIFY2(namesFileAndReason(failure, full, suffix, error == "EIO" ? EIO : ENOSPC),
             qPrintable(failure));
    QVERIFY(folderContents(full) == before);
    checkResultsKept(samples, fitted);
  }

  // A write cut short part-way (a file-size limit; EFBIG "File too large"): the same.
  void fileCutShortPartWayLeavesNothing() {
    if (goodSizes_.size() != std::size_t(kSaveSuffixes.size())) {  // the sizes of a good save
      const QString good = root_ + QStringLiteral("/good_sizes");
      QDir(good).removeRecursively();
      QVERIFY(QDir().mkpath(good));
      finish_->saveAll(good);
      checkCompleteSave(good);
    }
    // The first file of the save larger than the limit is the one cut short.
    int index = 0;
    while (index < kSaveSuffixes.size() &&
           goodSizes_[kSaveSuffixes[index]] <= static_cast<qint64>(kPartWayLimitBytes))
      ++index;
    QVERIFY(index < kSaveSuffixes.size());
    const QString full = root_ + QStringLiteral("/full_part_way");
    const auto before = folderWithAnEarlierSave(full);
    const std::size_t samples = state().raw.size();
    const magcal::Calibration fitted = state().fit->calibration;
    QString failure;
    {
      FileSizeLimit limit(kPartWayLimitBytes);
      QVERIFY(limit.ok());
      try {
        finish_->saveAll(full);
      } catch (const std::exception& e) {
        failure = QString::fromStdString(e.what());
      }
    }
    QVERIFY2(namesFileAndReason(failure, full, kSaveSuffixes[index], EFBIG), qPrintable(failure));
    QVERIFY(folderContents(full) == before);
    checkResultsKept(samples, fitted);
  }

  // The export button: the export dialog names file and reason, keeps the file already there,
  // stays open, and exports into another file.
  void exportOnAFullDiskKeepsTheOldFileAndExportsElsewhere() {
    if (!shim_) QSKIP("needs the fail-I/O shim");
    const QString dir = root_ + QStringLiteral("/export");
    QDir(dir).removeRecursively();
    QVERIFY(QDir().mkpath(dir));
    const QString full = dir + QStringLiteral("/compass_full.param");
    const QString good = dir + QStringLiteral("/compass_elsewhere.param");
    {
      QFile old(full);
      QVERIFY(old.open(QIODevice::WriteOnly));
      old.write("COMPASS_OFS_X,1.0\n");  // an earlier export under that name
    }
    const QByteArray oldBytes = readBytes(full);

    FailingWrites disk(QStringLiteral("compass_full.param.tmp"), "ENOSPC");
    auto exportTo = [](const QString& path) {
      return [path](QWidget* w) {
        if (w->objectName() != QLatin1String("ExportDialog")) return false;
        auto* format = w->findChild<QComboBox*>(QStringLiteral("exportFormat"));
        format->setCurrentIndex(format->findData(QStringLiteral("ardupilot")));
        w->findChild<QLineEdit*>(QStringLiteral("exportPath"))->setText(path);
        // Queued: the click opens a modal box, whose event loop must not run inside this step.
        QMetaObject::invokeMethod(w->findChild<QPushButton*>(QStringLiteral("exportButton")),
                                  "click", Qt::QueuedConnection);
        return true;
      };
    };
    QString failure;
    auto acknowledge = [&failure](QWidget* w) {
      auto* box = qobject_cast<QMessageBox*>(w);
      if (!box || box->windowTitle() != QLatin1String("Export failed")) return false;
      failure = box->text();
      FailingWrites::lift();
      box->accept();
      return true;
    };
    ModalScript script({exportTo(full), acknowledge, exportTo(good)});
    // The export's own warnings (limits of ArduPilot's parameters), if any, are acknowledged.
    QTimer warnings;
    connect(&warnings, &QTimer::timeout, this, [] {
      if (auto* box = magcal::test::visibleBox(QStringLiteral("Exported, with warnings")))
        box->accept();
    });
    warnings.start(50);
    auto* exportButton = finish_->findChild<QPushButton*>(QStringLiteral("finishExport"));
    QVERIFY(exportButton && exportButton->isEnabled());
    QTest::mouseClick(exportButton, Qt::LeftButton);  // returns when the export dialog closes
    QCOMPARE(script.done(), std::size_t(3));
    qInfo("the dialog: %s", qPrintable(failure));
    QVERIFY2(failure.contains(full) && failure.contains(reasonOf(ENOSPC)), qPrintable(failure));
    QVERIFY2(failure.contains(QStringLiteral("a file already there is unchanged")),
             qPrintable(failure));
    QCOMPARE(readBytes(full), oldBytes);
    QCOMPARE(QDir(dir).entryList(QDir::Files | QDir::Hidden),
             (QStringList{QStringLiteral("compass_elsewhere.param"),
                          QStringLiteral("compass_full.param")}));
    // The good file is the whole export: the values `magcal export` writes for the calibration.
    const auto expected = magcal::exporting::exportCalibration(
        *sessionFromWizard(state()).calibration, magcal::exporting::ExportFormat::ArduPilot, {});
    const QStringList values = exportValues(readBytes(good));
    QVERIFY(values.size() >= 4);
    QCOMPARE(values, exportValues(QByteArray::fromStdString(expected.bytes)));
    QVERIFY(state().fit.has_value());
  }

  void cleanupTestCase() {
    if (wizard_) wizard_->close();
    window_.reset();
  }
};

int main(int argc, char** argv) {
  loadFailIoShim(argv);
  magcal::ui::prepareOpenGlFormat();
  QApplication app(argc, argv);
  WizardFullDiskTest test;
  return magcal::test::runTests(&test, argc, argv);
}
#include "ui_wizard_full_disk_test.moc"
