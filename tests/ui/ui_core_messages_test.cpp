// The core's English messages in the report's language (ui/report/core_messages.h): a model
// candidate's note is a known wording followed by the gyroscope's part (model_choice.cpp,
// confirmWithGyroscope); both parts are translated, figures kept, and unknown wordings come
// back unchanged.
#include <QtTest>

#include "ui/application_setup.h"
#include "ui/report/core_messages.h"

namespace {

using magcal::report::translateCoreMessage;

const std::string kChosenByGyroscope =
    "chosen: expected heading error 0.834 deg (sigma 0.829, bias 0.093 against full+gyro); "
    "gyroscope heading 4.43 deg (2.6 sigma more consistent than full+gyro): the gyroscope's "
    "choice";
const std::string kOverruled =
    "refused: expected heading error 0.554 deg (sigma 0.554, bias 0.000 against full+gyro); "
    "reference: lowest held-out residual; gyroscope heading 4.43 deg: overruled by the gyroscope";
const std::string kLessConsistent =
    "refused: expected heading error 1.422 deg (sigma 0.000, bias 1.422 against full+gyro); "
    "gyroscope heading 4.86 deg (4.5 sigma less consistent than full+gyro)";

}  // namespace

class CoreMessagesTest : public QObject {
  Q_OBJECT

 private slots:
  void englishComesBackAsItIs() {
    QCOMPARE(magcal::ui::installTranslations(QStringLiteral("en")), QStringLiteral("en"));
    for (const auto& m : {kChosenByGyroscope, kOverruled, kLessConsistent})
      QCOMPARE(translateCoreMessage(m), QString::fromStdString(m));
  }

  void bothPartsOfANoteAreTranslatedWithTheirFigures() {
    QCOMPARE(magcal::ui::installTranslations(QStringLiteral("zh_CN")), QStringLiteral("zh_CN"));
    const QString chosen = translateCoreMessage(kChosenByGyroscope);
    QVERIFY2(chosen.startsWith(QStringLiteral("选定：预期航向误差 0.834°")), qPrintable(chosen));
    QVERIFY2(chosen.contains(QStringLiteral("陀螺仪航向残差 4.43°")), qPrintable(chosen));
    QVERIFY2(chosen.contains(QStringLiteral("高 2.6σ")), qPrintable(chosen));
    QVERIFY2(chosen.endsWith(QStringLiteral("由陀螺仪选定")), qPrintable(chosen));
    const QString overruled = translateCoreMessage(kOverruled);
    QVERIFY2(overruled.contains(QStringLiteral("基准：留出残差最低")), qPrintable(overruled));
    QVERIFY2(overruled.endsWith(QStringLiteral("被陀螺仪否决")), qPrintable(overruled));
    const QString less = translateCoreMessage(kLessConsistent);
    QVERIFY2(less.contains(QStringLiteral("低 4.5σ")), qPrintable(less));
    for (const QString& t : {chosen, overruled, less})
      QVERIFY2(!t.contains(QStringLiteral("gyroscope")), qPrintable(t));
    // An unknown wording keeps its English words, its known ending is translated.
    const QString unknown = translateCoreMessage("a new wording; gyroscope heading 1.00 deg");
    QCOMPARE(unknown, QStringLiteral("a new wording；陀螺仪航向残差 1.00°"));
  }
};

QTEST_GUILESS_MAIN(CoreMessagesTest)
#include "ui_core_messages_test.moc"
