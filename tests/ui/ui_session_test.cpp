// Session files: save -> open gives back every field (samples with accelerometer, heading
// recording, fit, devices, operator, site, expected field); the main window's Save/Open restore
// its state and a wizard continues from the fit; a damaged file is refused with a message naming
// the file and what is wrong, and changes nothing.
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <random>

#include "core/calibration/fit.h"
#include "core/common/input_error.h"
#include "core/io/sha256.h"
#include "ui/device_session.h"
#include "ui/live_dashboard.h"
#include "ui/main_window.h"
#include "ui/point_cloud_view.h"
#include "ui/session_file.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui_test_support.h"

using namespace magcal::ui;

namespace {

// A collected sphere with known hard and soft iron, half of it with accelerometer readings.
SessionFile makeSession() {
  SessionFile s;
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  const Eigen::Vector3d hardIron(12.5, -7.25, 30.0);
  const Eigen::Vector3d scale(1.1, 0.95, 1.02);
  for (int i = 0; i < 240; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    s.raw.push_back(hardIron + (50.0 * d).cwiseProduct(scale) +
                    0.05 * Eigen::Vector3d(n(rng), n(rng), n(rng)));
    s.acc.push_back(i % 2 ? Eigen::Vector3d(-9.81 * d) : Eigen::Vector3d::Constant(std::nan("")));
  }
  magcal::FitOptions options;
  options.model = magcal::FitModel::Full;
  magcal::io::CalibrationFile cal;
  cal.fit = magcal::fitCalibration(s.raw, options);
  cal.outputUnit = "uT";
  cal.expectedFieldStrength = 50.0;
  cal.provenance.createdUtc = "2026-12-14T03:00:00Z";
  cal.provenance.inputSha256 = magcal::io::sha256Hex("session test samples");
  s.calibration = cal;
  for (int i = 0; i < 50; ++i) {
    s.recording.t.push_back(0.01 * i);
    s.recording.mag.push_back(s.raw[static_cast<std::size_t>(i)]);
    s.recording.acc.push_back({0.1 * i, -0.2, -9.81});
    s.recording.gyr.push_back({0.01, 0.02 * i, -0.03});
    s.recording.tRef.push_back(0.01 * i + 0.005);
    s.recording.refHeadingDeg.push_back(i == 7 ? std::nan("") : 7.2 * i);
  }
  s.recording.source = "wizard";
  s.createdUtc = s.dateUtc = "2026-12-14T03:00:00Z";
  s.operatorName = "Li Wei";
  s.location = "Lab 2, Wuhan";
  s.expected = {48.7, 45.5, -3.9};
  s.ahrs = {"mahrs", "/dev/ttyUSB0", 460800, "mahrs on /dev/ttyUSB0"};
  s.reference = {"xsens", "tcp://10.0.0.5:4001", 115200, "xsens on tcp://10.0.0.5:4001"};
  s.collectionForced = true;
  s.chosenMethod = "deviation_table";
  s.validationPassed = true;
  return s;
}

bool sameVectors(const std::vector<Eigen::Vector3d>& a, const std::vector<Eigen::Vector3d>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int k = 0; k < 3; ++k)
      if (!(a[i][k] == b[i][k] || (std::isnan(a[i][k]) && std::isnan(b[i][k])))) return false;
  return true;
}

bool sameReals(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i] || (std::isnan(a[i]) && std::isnan(b[i])))) return false;
  return true;
}

void expectEqual(const SessionFile& a, const SessionFile& b) {
  QCOMPARE(b.operatorName, a.operatorName);
  QCOMPARE(b.location, a.location);
  QCOMPARE(b.dateUtc, a.dateUtc);
  QCOMPARE(b.expected.totalUt, a.expected.totalUt);
  QCOMPARE(b.expected.dipDeg, a.expected.dipDeg);
  QCOMPARE(b.expected.declinationDeg, a.expected.declinationDeg);
  QVERIFY(b.ahrs == a.ahrs);
  QVERIFY(b.reference == a.reference);
  QVERIFY(sameVectors(a.raw, b.raw));  // bit for bit: JSON keeps 17 significant digits
  QVERIFY(sameVectors(a.acc, b.acc));
  QCOMPARE(b.collectionForced, a.collectionForced);
  QVERIFY(sameReals(a.recording.t, b.recording.t));
  QVERIFY(sameVectors(a.recording.mag, b.recording.mag));
  QVERIFY(sameVectors(a.recording.acc, b.recording.acc));
  QVERIFY(sameVectors(a.recording.gyr, b.recording.gyr));
  QVERIFY(sameReals(a.recording.tRef, b.recording.tRef));
  QVERIFY(sameReals(a.recording.refHeadingDeg, b.recording.refHeadingDeg));
  QCOMPARE(a.calibration.has_value(), b.calibration.has_value());
  if (a.calibration) {
    QVERIFY(magcal::io::toJson(*a.calibration) == magcal::io::toJson(*b.calibration));
    QVERIFY(b.calibration->fit.calibration.hardIron == a.calibration->fit.calibration.hardIron);
    QVERIFY(b.calibration->fit.calibration.softIron == a.calibration->fit.calibration.softIron);
  }
  QCOMPARE(b.chosenMethod, a.chosenMethod);
  QCOMPARE(b.validationPassed, a.validationPassed);
  QCOMPARE(b.validationOverridden, a.validationOverridden);
}

void writeText(const QString& path, const QByteArray& text) {
  QFile f(path);
  QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
  f.write(text);
}

// The message of the InputError a damaged file raises ("" when it was accepted).
QString refusal(const QString& path) {
  try {
    (void)readSessionFile(path.toStdString());
  } catch (const magcal::InputError& e) {
    return QString::fromStdString(e.what());
  }
  return {};
}

}  // namespace

class SessionTest : public QObject {
  Q_OBJECT
 private slots:
  void saveThenOpenGivesEveryFieldBack() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("session.json"));
    const SessionFile s = makeSession();
    // The fit is real: it recovered the hard iron it was given.
    QVERIFY((s.calibration->fit.calibration.hardIron - Eigen::Vector3d(12.5, -7.25, 30.0)).norm() <
            0.1);
    writeSessionFile(path.toStdString(), s);
    expectEqual(s, readSessionFile(path.toStdString()));
  }

  void damagedFilesAreRefusedWithWhatAndWhere() {
    QTemporaryDir dir;
    const QString good = dir.filePath(QStringLiteral("good.json"));
    writeSessionFile(good.toStdString(), makeSession());
    QFile f(good);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    const auto json = nlohmann::json::parse(text.toStdString());
    struct Case {
      const char* name;
      QByteArray text;
      QString expected;  ///< part of the message
    };
    auto edited = [&](const std::function<void(nlohmann::json&)>& edit) {
      nlohmann::json j = json;
      edit(j);
      return QByteArray::fromStdString(j.dump(1));
    };
    const std::vector<Case> cases = {
        {"truncated", text.left(text.size() / 2), QStringLiteral("not valid JSON")},
        {"not_a_session", QByteArray("{\"ports\": []}"), QStringLiteral("not a MagCal session")},
        {"newer_version", edited([](auto& j) { j["version"] = 2; }), QStringLiteral("'version'")},
        {"short_row", edited([](auto& j) {
           j["raw_ut"][2] = {1.0, 2.0};
         }),
         QStringLiteral("raw_ut row 3")},
        {"text_in_row", edited([](auto& j) { j["raw_ut"][4][1] = "12"; }),
         QStringLiteral("raw_ut row 5")},
        {"no_operator", edited([](auto& j) { j.erase("operator"); }),
         QStringLiteral("'operator': missing")},
        {"recording_lengths", edited([](auto& j) { j["heading_recording"]["mag"].erase(0); }),
         QStringLiteral("heading_recording")},
        {"bad_calibration", edited([](auto& j) { j["calibration"].erase("hard_iron"); }),
         QStringLiteral("hard_iron")},
        {"negative_field", edited([](auto& j) { j["expected_field"]["total_ut"] = -1; }),
         QStringLiteral("expected_field.total_ut")},
    };
    for (const auto& c : cases) {
      const QString path = dir.filePath(QString::fromLatin1(c.name) + QStringLiteral(".json"));
      writeText(path, c.text);
      const QString message = refusal(path);
      qInfo("%s: %s", c.name, qPrintable(message));
      QVERIFY2(message.startsWith(path), qPrintable(c.name + (": " + message)));
      QVERIFY2(message.contains(c.expected), qPrintable(c.name + (": " + message)));
    }
    QVERIFY(refusal(good).isEmpty());
  }

  void mainWindowOpensSavesAndContinuesASession() {
    QTemporaryDir dir;
    const QString first = dir.filePath(QStringLiteral("first.json"));
    const QString second = dir.filePath(QStringLiteral("second.json"));
    const QString damaged = dir.filePath(QStringLiteral("damaged.json"));
    const SessionFile s = makeSession();
    writeSessionFile(first.toStdString(), s);
    MainWindow window;
    QVERIFY(magcal::test::showAndWaitExposed(window, {1500, 900}));
    window.openSession(first);
    QVERIFY(window.currentSession().has_value());
    QCOMPARE(window.dashboard()->view()->pointCount(), s.raw.size());
    QVERIFY(window.dashboard()->calibration().hardIron == s.calibration->fit.calibration.hardIron);
    QCOMPARE(window.dashboard()->expectedField().totalUt, s.expected.totalUt);
    QCOMPARE(window.panel(DeviceRole::Ahrs)->choice().port, QStringLiteral("/dev/ttyUSB0"));
    QTest::qWait(300);
    magcal::test::saveScreenshot(&window, QStringLiteral("session_opened"));

    // Save again: the same session comes back.
    window.saveSession(second);
    expectEqual(s, readSessionFile(second.toStdString()));

    // A damaged file is refused and the window keeps the session it had.
    writeText(damaged, QByteArray("{\"format\": \"magcal-session\", \"version\": 1, "));
    bool refused = false;
    try {
      window.openSession(damaged);
    } catch (const magcal::InputError& e) {
      refused = QString::fromStdString(e.what()).contains(damaged);
    }
    QVERIFY(refused);
    QCOMPARE(window.dashboard()->view()->pointCount(), s.raw.size());
    QCOMPARE(window.currentSession()->operatorName, s.operatorName);

    // A wizard opened now continues from the session: samples restored, starting at the fit.
    window.openWizard();
    QVERIFY(window.wizard());
    QCOMPARE(window.wizard()->currentId(), int(CalibrationWizard::Fit));
    QVERIFY(sameVectors(window.wizard()->state().raw, s.raw));
    QCOMPARE(window.wizard()->state().recording.t.size(), s.recording.t.size());
    QTRY_VERIFY_WITH_TIMEOUT(window.wizard()->state().fit.has_value(), 30000);
    const Eigen::Vector3d refit = window.wizard()->state().fit->calibration.hardIron;
    qInfo("wizard refit from the session: hard iron (%.3f, %.3f, %.3f)", refit.x(), refit.y(),
          refit.z());
    QVERIFY((refit - Eigen::Vector3d(12.5, -7.25, 30.0)).norm() < 0.2);
    window.wizard()->close();
  }

  // A session recorded without a reference, continued while the demo's reference IMU streams:
  // the session decides the path, so after the fit the wizard goes on to the magnetometer-only
  // held-out check, not to the heading pages (the Connect page used to switch it).
  void sessionWithoutReferenceStaysMagnetometerOnly() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("no_reference.json"));
    SessionFile s = makeSession();
    s.reference = {};
    s.recording = {};
    writeSessionFile(file.toStdString(), s);
    MainWindow window(magcal::test::demoOptions());
    QVERIFY(magcal::test::showAndWaitExposed(window, {1500, 900}));
    QTRY_VERIFY_WITH_TIMEOUT(window.session()->isStreaming(DeviceRole::Reference), 10000);
    window.openSession(file);
    window.openWizard();
    QVERIFY(window.wizard());
    QCOMPARE(window.wizard()->currentId(), int(CalibrationWizard::Fit));
    QTRY_VERIFY_WITH_TIMEOUT(window.wizard()->state().fit.has_value(), 30000);
    QTest::qWait(500);  // status updates of both streams reach the wizard's pages
    QCOMPARE(window.wizard()->state().path, WizardPath::MagnetometerOnly);
    QCOMPARE(window.wizard()->nextId(), int(CalibrationWizard::MagValidate));
    window.wizard()->close();
  }
};

MAGCAL_GUI_TEST_MAIN(SessionTest)
#include "ui_session_test.moc"
