#include "ui/report/core_messages.h"

#include <QRegularExpression>
#include <vector>

namespace magcal::report {

namespace {


// A figure as core/ formats it, and a unit ("uT", "counts").
#define NUM "([-+0-9.eE]+)"
#define UNIT "(\\S+)"

struct Wording {
  const char* pattern;      ///< the English message, figures captured in order
  const char* translation;  ///< %1.. are the captures (QT_TRANSLATE_NOOP: lupdate finds them)
};

// The wordings of core/calibration/fit_quality.cpp (verdict), the solvers' termination
// (geometric_fit.cpp, dip_fit.cpp, dip_calibration.cpp) and the heading training's coverage
// (training_coverage.cpp); keep in step with them.
const Wording kWordings[] = {
    {"radius out of range: field strength " NUM " " UNIT " outside " NUM "\\.\\." NUM " " UNIT,
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "radius out of range: field strength %1 %2 outside %3..%4 %5")},
    {"offsets too large: \\|hard iron\\| " NUM " " UNIT " above " NUM " " UNIT,
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "offsets too large: |hard iron| %1 %2 above %3 %4")},
    {"offsets too large: \\|hard iron\\| is " NUM " times the field radius",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "offsets too large: |hard iron| is %1 times the field radius")},
    {"radius out of range: " NUM " " UNIT " differs from the expected " NUM " " UNIT
     " \\(world magnetic model\\) by more than 20 %",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "radius out of range: %1 %2 differs from the expected %3 %4 (world "
                       "magnetic model) by more than 20 %")},
    {"scaling implausible: soft-iron eigenvalues " NUM "\\.\\." NUM " outside 0\\.2\\.\\.5",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "scaling implausible: soft-iron eigenvalues %1..%2 outside 0.2..5")},
    {"strong soft iron or scale mismatch: axis ratio " NUM,
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "strong soft iron or scale mismatch: axis ratio %1")},
    {"residual too high: " NUM " % of the radius \\(limit 5 %\\)",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "residual too high: %1 % of the radius (limit 5 %)")},
    {"residual high: " NUM " % of the radius",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages", "residual high: %1 % of the radius")},
    {"coverage too low: " NUM " % of the 100 sphere regions hit \\(at least 20 % needed\\)",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "coverage too low: %1 % of the 100 sphere regions hit (at least 20 % "
                       "needed)")},
    {"coverage: gaps " NUM
     " % \\(MotionCal needs < 15 %\\); turn the unit through more orientations",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "coverage: gaps %1 % (MotionCal needs < 15 %); turn the unit through more "
                       "orientations")},
    {"hard iron not observable from these samples: 1-sigma up to " NUM " " UNIT
     " \\(> 5 % of the radius\\)",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "hard iron not observable from these samples: 1-sigma up to %1 %2 (> 5 % "
                       "of the radius)")},
    {"planar data: the vertical offset and the xz/yz soft-iron terms are not observable; the fit "
     "leans on priors \\(give the location for the WMM field strength\\)",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "planar data: the vertical offset and the xz/yz soft-iron terms are not "
                       "observable; the fit leans on priors (give the location for the WMM field "
                       "strength)")},
    {"narrow tilt: sample directions cover only a cap of the sphere; the full ellipsoid is "
     "ill-conditioned and held by priors",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "narrow tilt: sample directions cover only a cap of the sphere; the full "
                       "ellipsoid is ill-conditioned and held by priors")},
    {"heading not determined by these samples: predicted heading error " NUM
     " deg \\(1 sigma, limit " NUM " deg\\); turn the unit through more orientations",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "heading not determined by these samples: predicted heading error %1 deg "
                       "(1 sigma, limit %2 deg); turn the unit through more orientations")},
    {"predicted heading error " NUM " deg \\(1 sigma\\) from the fit covariance",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "predicted heading error %1 deg (1 sigma) from the fit covariance")},
    {"dip angle varies by " NUM
     " deg \\(1 sigma\\) against the accelerometer: disturbance or motion",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "dip angle varies by %1 deg (1 sigma) against the accelerometer: "
                       "disturbance or motion")},
    {"mean dip " NUM " deg differs from the expected " NUM " deg",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "mean dip %1 deg differs from the expected %2 deg")},
    {"converged \\(relative cost change below 1e-8\\)",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "converged (relative cost change below 1e-8)")},
    {"converged \\(no further decrease\\)",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages", "converged (no further decrease)")},
    // The magnetometer model candidates' notes (model_choice.cpp).
    {"chosen: expected heading error " NUM " deg \\(sigma " NUM ", bias " NUM " against " UNIT
     "\\); reference: lowest held-out residual",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "chosen: expected heading error %1 deg (sigma %2, bias %3 against %4); "
                       "reference: lowest held-out residual")},
    {"chosen: expected heading error " NUM " deg \\(sigma " NUM ", bias " NUM " against " UNIT
     "\\)",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "chosen: expected heading error %1 deg (sigma %2, bias %3 against %4)")},
    {"refused: expected heading error " NUM " deg \\(sigma " NUM ", bias " NUM " against " UNIT
     "\\); reference: lowest held-out residual",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "refused: expected heading error %1 deg (sigma %2, bias %3 against %4); "
                       "reference: lowest held-out residual")},
    {"refused: expected heading error " NUM " deg \\(sigma " NUM ", bias " NUM " against " UNIT
     "\\)",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "refused: expected heading error %1 deg (sigma %2, bias %3 against %4)")},
    {"iteration limit", QT_TRANSLATE_NOOP("magcal::report::CoreMessages", "iteration limit")},
    {"current calibration kept",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages", "current calibration kept")},
    // core/evaluation/training_coverage.cpp
    {"the training blocks cover " NUM " of " NUM " heading sectors of 30 deg \\(too few samples "
     "in (.+) deg\\): the correction is extrapolated there; record turns through every heading",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "the training blocks cover %1 of %2 heading sectors of 30 deg (too few "
                       "samples in %3 deg): the correction is extrapolated there; record turns "
                       "through every heading")},
    {"the training blocks hold " NUM " s of data with a reference \\(less than " NUM
     " s\\): a correction learned from so little may not carry over to other recordings; "
     "record minutes of the unit moved as it will be used",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "the training blocks hold %1 s of data with a reference (less than %2 s): "
                       "a correction learned from so little may not carry over to other "
                       "recordings; record minutes of the unit moved as it will be used")},
};

// Parts a candidate's note may end with (model_choice.cpp: confirmWithGyroscope), after one of
// the wordings above: translated on their own, the rest of the note as a message of its own.
const Wording kSuffixes[] = {
    {"; gyroscope heading " NUM " deg",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages", "; gyroscope heading %1 deg")},
    {"; gyroscope heading " NUM " deg: overruled by the gyroscope",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "; gyroscope heading %1 deg: overruled by the gyroscope")},
    {"; gyroscope heading " NUM " deg \\(" NUM " sigma more consistent than " UNIT "\\)",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "; gyroscope heading %1 deg (%2 sigma more consistent than %3)")},
    {"; gyroscope heading " NUM " deg \\(" NUM " sigma less consistent than " UNIT "\\)",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "; gyroscope heading %1 deg (%2 sigma less consistent than %3)")},
    {"; gyroscope heading " NUM " deg \\(" NUM " sigma more consistent than " UNIT
     "\\): the gyroscope's choice",
     QT_TRANSLATE_NOOP("magcal::report::CoreMessages",
                       "; gyroscope heading %1 deg (%2 sigma more consistent than %3): the "
                       "gyroscope's choice")},
};

#undef NUM
#undef UNIT

QString translated(const Wording& w, const QRegularExpressionMatch& match, int firstCapture) {
  QString out = CoreMessages::tr(w.translation);
  for (int c = firstCapture; c <= match.lastCapturedIndex(); ++c) out = out.arg(match.captured(c));
  return out;
}

}  // namespace

QString translateCoreMessage(const std::string& message) {
  const QString text = QString::fromStdString(message);
  static const std::vector<QRegularExpression> patterns = [] {
    std::vector<QRegularExpression> out;
    for (const auto& w : kWordings)
      out.emplace_back(QStringLiteral("^") + QString::fromLatin1(w.pattern) + QStringLiteral("$"));
    return out;
  }();
  for (std::size_t i = 0; i < patterns.size(); ++i) {
    const auto match = patterns[i].match(text);
    if (match.hasMatch()) return translated(kWordings[i], match, 1);
  }
  static const std::vector<QRegularExpression> suffixes = [] {
    std::vector<QRegularExpression> out;
    for (const auto& w : kSuffixes)
      out.emplace_back(QStringLiteral("^(.*)") + QString::fromLatin1(w.pattern) +
                       QStringLiteral("$"));
    return out;
  }();
  for (std::size_t i = 0; i < suffixes.size(); ++i) {
    const auto match = suffixes[i].match(text);
    if (match.hasMatch())
      return translateCoreMessage(match.captured(1).toStdString()) +
             translated(kSuffixes[i], match, 2);
  }
  return text;
}

}  // namespace magcal::report
