#pragma once
// The calibration wizard: connect, collect, fit, heading data, train, validate, write, finish.
// Every long step runs on a worker thread with progress and cancel; nothing is written to the
// device before validation passes (or the operator overrides it, which the report records).
#include <QWizard>

#include "ui/wizard/wizard_state.h"

namespace magcal::ui {

class CalibrationWizard : public QWizard {
  Q_OBJECT
 public:
  enum PageId { Connect, Collect, Fit, HeadingData, Train, Validate, Write, Finish };
  CalibrationWizard(DeviceSession* session, const ExpectedField& expected,
                    QWidget* parent = nullptr);
  ~CalibrationWizard() override;
  [[nodiscard]] WizardState& state() { return state_; }

 private:
  WizardState state_;
};

}  // namespace magcal::ui
