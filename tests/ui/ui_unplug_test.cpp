// Unplugging the AHRS mid-collection: the collect page keeps every accepted sample, says when the
// device went and how many samples are kept, offers Reconnect; after reconnecting, collection
// resumes and the count continues. The AHRS is a simulated device on a real TCP link (the
// transport sees the connection close, as with an unplugged USB bridge); the reference is the
// in-process simulated MTi.
#include <QPushButton>
#include <QtTest>
#include <memory>

#include "device/simulator/simulator.h"
#include "ui/device_session.h"
#include "ui/wizard/calibration_wizard.h"
#include "ui/wizard/pages.h"
#include "ui_test_support.h"

using namespace magcal::ui;

namespace {
std::unique_ptr<magcal::sim::Simulator> tcpAhrs(int port, unsigned seed) {
  auto c = magcal::sim::defaultRig("mahrs", false, magcal::sim::Scenario::Tumble, 100.0, seed);
  c.link = magcal::sim::Link::Tcp;
  c.tcpPort = port;
  auto sim = std::make_unique<magcal::sim::Simulator>(std::move(c));
  sim->start();
  return sim;
}

int portOf(const std::string& address) { return std::stoi(address.substr(address.rfind(':') + 1)); }
}  // namespace

class UnplugTest : public QObject {
  Q_OBJECT
 private slots:
  void unplugKeepsSamplesAndReconnectContinues() {
    auto ahrs = tcpAhrs(0, 3);
    const QString address = QString::fromStdString(ahrs->ahrsAddress());
    const int port = portOf(ahrs->ahrsAddress());
    DeviceSession session;
    CalibrationWizard wizard(&session, ExpectedField{50.0, 64.0, 3.0});
    wizard.state().settings.collectTarget = 300;
    QVERIFY(magcal::test::showAndWaitExposed(wizard, {1280, 860}));
    session.connectDevice(DeviceRole::Ahrs, {QStringLiteral("mahrs"), address, 115200});
    session.connectDevice(DeviceRole::Reference,
                          {QStringLiteral("xsens"), QStringLiteral("simulated"), 115200});
    QTRY_VERIFY_WITH_TIMEOUT(wizard.currentPage()->isComplete(), 10000);
    wizard.next();
    QCOMPARE(wizard.currentId(), int(CalibrationWizard::Collect));
    auto* page = qobject_cast<CollectPage*>(wizard.currentPage());
    QVERIFY(page);
    QTRY_VERIFY_WITH_TIMEOUT(page->accepted() >= 15, 30000);
    QVERIFY(page->deviceStateText().isEmpty());  // nothing to say while streaming

    // Unplug: the device and its TCP link go away.
    ahrs.reset();
    QTRY_VERIFY_WITH_TIMEOUT(session.status(DeviceRole::Ahrs).state == LinkState::Lost, 3000);
    QTRY_VERIFY_WITH_TIMEOUT(page->deviceStateText().contains(QStringLiteral("disconnected at")),
                             2000);
    const std::size_t kept = page->accepted();
    QTest::qWait(1000);
    QCOMPARE(page->accepted(), kept);  // everything collected stays; nothing new arrives
    const QString text = page->deviceStateText();
    qInfo("lost: %s", qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("%1 samples kept").arg(kept)), qPrintable(text));
    QPushButton* reconnect = nullptr;
    for (auto* b : page->findChildren<QPushButton*>())
      if (b->text() == QStringLiteral("Reconnect AHRS")) reconnect = b;
    QVERIFY(reconnect);
    QVERIFY(reconnect->isVisible());
    QVERIFY(!page->isComplete());
    magcal::test::saveScreenshot(&wizard, QStringLiteral("collect_disconnected"));

    // Plugged in again (same port, the unit has moved on: another motion seed), then Reconnect.
    ahrs = tcpAhrs(port, 11);
    QTest::mouseClick(reconnect, Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(session.isStreaming(DeviceRole::Ahrs), 5000);
    QTRY_VERIFY_WITH_TIMEOUT(page->accepted() >= kept + 10, 30000);
    QVERIFY(!reconnect->isVisible());
    const QString resumed = page->deviceStateText();
    qInfo("after reconnect: %zu accepted (kept %zu): %s", page->accepted(), kept,
          qPrintable(resumed));
    QVERIFY2(resumed.contains(QStringLiteral("resumed at %1 samples").arg(kept)),
             qPrintable(resumed));
    magcal::test::saveScreenshot(&wizard, QStringLiteral("collect_reconnected"));
    // The samples of both connections reach the fit (forcing needs 40).
    QTRY_VERIFY_WITH_TIMEOUT(page->accepted() >= 45, 30000);
    page->force();
    QVERIFY(page->isComplete());
    wizard.next();
    QVERIFY(wizard.state().raw.size() >= std::max<std::size_t>(kept + 10, 45));
    session.disconnectDevice(DeviceRole::Ahrs);
  }
};

MAGCAL_GUI_TEST_MAIN(UnplugTest)
#include "ui_unplug_test.moc"
