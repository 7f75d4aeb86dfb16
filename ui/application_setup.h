#pragma once
// Start-up pieces shared by the program and the GUI tests: organisation/application names (they
// key QSettings) and the translation for the chosen or saved language.
#include <QString>

namespace magcal::ui {

void setApplicationIdentity();
/// "zh_CN", "en", or empty for the saved choice (else the system locale). Returns the code used.
QString installTranslations(const QString& language = {});

}  // namespace magcal::ui
