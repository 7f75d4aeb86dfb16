#pragma once
// Preferences that persist in QSettings: the site (for the world magnetic model's expected
// field, dip and declination), the user interface language, and the calibration history's
// database and station name.
#include <QDialog>

class QDoubleSpinBox;
class QComboBox;
class QLineEdit;

namespace magcal::ui {

struct Site {
  double latDeg = 39.9;  ///< default: Beijing, until the user sets the site
  double lonDeg = 116.4;
  double altM = 50.0;
};
Site loadSite();

class PreferencesDialog : public QDialog {
  Q_OBJECT
 public:
  explicit PreferencesDialog(QWidget* parent = nullptr);
  void accept() override;

 private:
  QDoubleSpinBox* lat_;
  QDoubleSpinBox* lon_;
  QDoubleSpinBox* alt_;
  QComboBox* language_;
  QLineEdit* historyDb_;
  QLineEdit* station_;
};

}  // namespace magcal::ui
