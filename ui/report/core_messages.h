#pragma once
// The core's messages (fit verdict reasons and warnings, solver termination) in the report's
// language. core/ is Qt-free and words its messages in English with the figures inside; this
// matches each known wording, keeps its figures and returns the translated sentence
// (magcal::report::CoreMessages context). Unknown wordings come back unchanged, in English.
#include <QCoreApplication>
#include <QString>
#include <string>

namespace magcal::report {

class CoreMessages {
  Q_DECLARE_TR_FUNCTIONS(magcal::report::CoreMessages)
};

/// The message in the installed language, or as it is when its wording is not known.
[[nodiscard]] QString translateCoreMessage(const std::string& message);

}  // namespace magcal::report
