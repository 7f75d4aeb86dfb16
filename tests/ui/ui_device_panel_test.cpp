// The device panel used as a person uses it: type a pseudo-terminal path into the editable Port
// box, press Enter, click Connect. The simulated AHRS on that pty has been streaming for a while
// before, so its buffered backlog arrives first and then a frame far ahead: the panel must show
// no lost frames for what was sent before the connection.
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QtTest>
#include <thread>

#include "device/simulator/simulator.h"
#include "ui/device_session.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/pages.h"
#include "ui_test_support.h"

using namespace magcal::ui;

namespace {

DevicePanel* panelTitled(QWidget* page, const QString& title) {
  for (auto* p : page->findChildren<DevicePanel*>())
    if (p->title() == title) return p;
  return nullptr;
}

}  // namespace

class DevicePanelTest : public QObject {
  Q_OBJECT
 private slots:
  void typedPortSurvivesEnterAndBacklogIsNoLoss() {
    // 1 kHz mahrs frames fill the simulator's 64 KiB outbox in about a second; after 2.5 s
    // unread, later frames have been dropped, as a real device's are while nobody listens.
    auto config = magcal::sim::defaultRig("mahrs", false, magcal::sim::Scenario::Tumble, 1000.0, 9);
    config.link = magcal::sim::Link::Pty;
    magcal::sim::Simulator simulator(config);
    simulator.start();
    const QString pty = QString::fromStdString(simulator.ahrsAddress());

    DeviceSession session;
    CalibrationWizard wizard(&session, ExpectedField{50.0, 64.0, 3.0});
    wizard.show();
    QVERIFY(QTest::qWaitForWindowExposed(&wizard));
    DevicePanel* ahrs = panelTitled(wizard.currentPage(), QStringLiteral("AHRS under calibration"));
    QVERIFY(ahrs);
    auto* port = ahrs->findChild<QComboBox*>(QStringLiteral("port"));
    auto* connectButton = ahrs->findChild<QPushButton*>(QStringLiteral("connect"));
    auto* errors = ahrs->findChild<QLabel*>(QStringLiteral("errors"));
    QVERIFY(port && port->lineEdit() && connectButton && errors);
    const int listed = port->count();

    QTest::qWait(2500);
    QVERIFY2(simulator.ahrsRunner()->bytesDropped() > 0, "the device must drop frames unread");

    // Type the name, press Enter, then click Connect.
    port->lineEdit()->selectAll();
    QTest::keyClick(port->lineEdit(), Qt::Key_Backspace);
    QTest::keyClicks(port->lineEdit(), pty);
    QTest::keyClick(port->lineEdit(), Qt::Key_Return);
    QCOMPARE(port->currentText(), pty);
    QCOMPARE(port->count(), listed);  // Enter did not add a list entry without a port name
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Connect));  // nor pressed Next
    QCOMPARE(ahrs->choice().port, pty);

    std::vector<std::uint32_t> counters;
    connect(&session, &DeviceSession::samplesArrived, this,
            [&](DeviceRole role, const std::vector<magcal::Sample>& samples) {
              if (role != DeviceRole::Ahrs) return;
              for (const auto& s : samples)
                if (s.counter) counters.push_back(*s.counter);
            });
    QTest::mouseClick(connectButton, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(session.isStreaming(DeviceRole::Ahrs), 5000);
    QCOMPARE(session.lastChoice(DeviceRole::Ahrs)->port, pty);
    QTRY_VERIFY_WITH_TIMEOUT(counters.size() > 1500, 10000);
    QTest::qWait(300);

    // The stream did jump past frames sent before the connection...
    std::uint32_t jump = 0;
    for (std::size_t i = 1; i < counters.size(); ++i)
      jump = std::max(jump, counters[i] - counters[i - 1]);
    const LinkStatus st = session.status(DeviceRole::Ahrs);
    qInfo("typed %s: %zu samples, largest counter step %u; panel: %s", qPrintable(pty),
          counters.size(), jump, qPrintable(errors->text()));
    QVERIFY2(jump > 200, qPrintable(QString::number(jump)));
    // ...and the panel counts none of them as lost.
    QCOMPARE(st.lostFrames, quint64(0));
    QVERIFY2(errors->text().contains(QStringLiteral(" 0 lost frames")), qPrintable(errors->text()));
    QVERIFY(wizard.currentPage()->isComplete());  // the AHRS alone allows magnetometer only
    magcal::test::saveScreenshot(&wizard, QStringLiteral("connect_typed_pty"));
    session.disconnectDevice(DeviceRole::Ahrs);
    simulator.stop();
  }
};

MAGCAL_GUI_TEST_MAIN(DevicePanelTest)
#include "ui_device_panel_test.moc"
