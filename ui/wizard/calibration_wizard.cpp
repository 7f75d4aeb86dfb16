#include "ui/wizard/calibration_wizard.h"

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
  setPage(Connect, new ConnectPage(state_));
  setPage(Collect, new CollectPage(state_));
  setPage(Fit, new FitPage(state_));
  setPage(HeadingData, new HeadingDataPage(state_));
  setPage(Train, new TrainPage(state_));
  setPage(Validate, new ValidatePage(state_));
  setPage(Write, new WritePage(state_));
  setPage(Finish, new FinishPage(state_));
  resize(1280, 860);
}

// Workers own copies of their inputs and outputs (shared pointers), so none touches a deleted page.
CalibrationWizard::~CalibrationWizard() = default;

}  // namespace magcal::ui
