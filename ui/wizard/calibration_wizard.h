#pragma once
// The calibration wizard. Three paths, chosen on the connect page from what the devices allow:
// with a reference IMU (connect, collect, fit, heading data, train, validate, write, finish),
// magnetometer only (connect, collect, fit, held-out validation, write, finish) and verify only
// (connect, collect, verify, finish: nothing written). Every long step runs on a worker thread
// with progress; nothing is written to the device before validation passes (or the operator
// overrides it, which the report records).
#include <QMap>
#include <QWizard>

#include "ui/wizard/wizard_state.h"

namespace magcal::ui {

class CalibrationWizard : public QWizard {
  Q_OBJECT
 public:
  // Ids are stable (tests and sessions use them); the path decides which follow which.
  enum PageId {
    Connect,
    Collect,
    Fit,
    HeadingData,
    Train,
    Validate,
    Write,
    Finish,
    MagValidate,
    Verify
  };
  CalibrationWizard(DeviceSession* session, const ExpectedField& expected,
                    QWidget* parent = nullptr);
  ~CalibrationWizard() override;
  [[nodiscard]] WizardState& state() { return state_; }
  [[nodiscard]] int nextId() const override;
  /// The pages of a path in order.
  [[nodiscard]] static QList<int> pagesOf(WizardPath path);
  /// Numbers the page titles 1..n along the current path (pages off the path lose the number).
  void numberTitles();

 private:
  WizardState state_;
  QMap<int, QString> titles_;  ///< page titles without their number
};

}  // namespace magcal::ui
