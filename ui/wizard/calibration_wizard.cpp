#include "ui/wizard/calibration_wizard.h"

#include <QRegularExpression>

#include "ui/wizard/pages.h"

namespace magcal::ui {

CalibrationWizard::CalibrationWizard(DeviceSession* session, const ExpectedField& expected,
                                     QWidget* parent)
    : QWizard(parent) {
  state_.session = session;
  state_.expected = expected;
  setWindowTitle(tr("Calibration wizard"));
  setWizardStyle(QWizard::ModernStyle);
  setOption(QWizard::NoBackButtonOnLastPage);
  setOption(QWizard::NoCancelButtonOnLastPage);
  auto* connectPage = new ConnectPage(state_);
  setPage(Connect, connectPage);
  setPage(Collect, new CollectPage(state_));
  setPage(Fit, new FitPage(state_));
  setPage(HeadingData, new HeadingDataPage(state_));
  setPage(Train, new TrainPage(state_));
  setPage(Validate, new ValidatePage(state_));
  setPage(Write, new WritePage(state_));
  setPage(Finish, new FinishPage(state_));
  setPage(MagValidate, new MagValidatePage(state_));
  setPage(Verify, new VerifyPage(state_));
  // The titles carry a step number that depends on the path: keep them without it.
  static const QRegularExpression number(QStringLiteral("^\\d+\\.\\s*"));
  for (int id : pageIds()) titles_[id] = page(id)->title().remove(number);
  numberTitles();
  connect(connectPage, &ConnectPage::pathChanged, this, &CalibrationWizard::numberTitles);
  resize(1280, 860);
}

// Workers own copies of their inputs and outputs (shared pointers), so none touches a deleted page.
CalibrationWizard::~CalibrationWizard() = default;

QList<int> CalibrationWizard::pagesOf(WizardPath path) {
  switch (path) {
    case WizardPath::WithReference:
      return {Connect, Collect, Fit, HeadingData, Train, Validate, Write, Finish};
    case WizardPath::MagnetometerOnly:
      return {Connect, Collect, Fit, MagValidate, Write, Finish};
    case WizardPath::VerifyOnly:
      return {Connect, Collect, Verify, Finish};
  }
  return {};
}

int CalibrationWizard::nextId() const {
  const QList<int> order = pagesOf(state_.path);
  const int i = order.indexOf(currentId());
  if (i < 0) return QWizard::nextId();  // a page off the path (not reachable by Next)
  return i + 1 < order.size() ? order[i + 1] : -1;
}

void CalibrationWizard::numberTitles() {
  const QList<int> order = pagesOf(state_.path);
  for (auto it = titles_.cbegin(); it != titles_.cend(); ++it) {
    const int i = order.indexOf(it.key());
    page(it.key())->setTitle(i < 0 ? it.value()
                                   : QStringLiteral("%1. %2").arg(i + 1).arg(it.value()));
  }
}

}  // namespace magcal::ui
