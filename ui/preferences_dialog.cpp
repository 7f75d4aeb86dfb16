#include "ui/preferences_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLineEdit>
#include <QSettings>

#include "ui/history_recording.h"

namespace magcal::ui {

Site loadSite() {
  QSettings s;
  Site site;
  site.latDeg = s.value(QStringLiteral("site/lat"), site.latDeg).toDouble();
  site.lonDeg = s.value(QStringLiteral("site/lon"), site.lonDeg).toDouble();
  site.altM = s.value(QStringLiteral("site/alt"), site.altM).toDouble();
  return site;
}

PreferencesDialog::PreferencesDialog(QWidget* parent)
    : QDialog(parent),
      lat_(new QDoubleSpinBox(this)),
      lon_(new QDoubleSpinBox(this)),
      alt_(new QDoubleSpinBox(this)),
      language_(new QComboBox(this)),
      historyDb_(new QLineEdit(this)),
      station_(new QLineEdit(this)) {
  setWindowTitle(tr("Preferences"));
  const Site site = loadSite();
  lat_->setRange(-90, 90);
  lon_->setRange(-180, 180);
  alt_->setRange(-1000, 100000);
  for (auto* spin : {lat_, lon_}) {
    spin->setDecimals(4);
    spin->setSuffix(tr(" deg"));
  }
  alt_->setSuffix(tr(" m"));
  lat_->setValue(site.latDeg);
  lon_->setValue(site.lonDeg);
  alt_->setValue(site.altM);
  language_->addItem(QStringLiteral("English"), QStringLiteral("en"));
  language_->addItem(QStringLiteral("简体中文"), QStringLiteral("zh_CN"));
  language_->setCurrentIndex(std::max(
      0,
      language_->findData(QSettings().value(QStringLiteral("ui/language"), QStringLiteral("en")))));
  // Empty fields mean the defaults, shown as placeholders.
  historyDb_->setObjectName(QStringLiteral("historyDatabase"));
  historyDb_->setText(QSettings().value(QStringLiteral("history/database")).toString());
  const QString defaultDb = defaultHistoryDatabase();
  historyDb_->setPlaceholderText(defaultDb);
  historyDb_->setToolTip(
      tr("A SQLite file, or a PostgreSQL connection string (postgresql://user@host/db or "
         "host=... dbname=...) for a history several stations share. Empty: %1")
          .arg(defaultDb));
  historyDb_->setMinimumWidth(360);
  station_->setText(QSettings().value(QStringLiteral("history/station")).toString());
  station_->setPlaceholderText(historyStation());
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &PreferencesDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  auto* form = new QFormLayout(this);
  form->addRow(tr("Site latitude"), lat_);
  form->addRow(tr("Site longitude"), lon_);
  form->addRow(tr("Site altitude"), alt_);
  form->addRow(tr("Language"), language_);
  form->addRow(tr("History database"), historyDb_);
  form->addRow(tr("Station name"), station_);
  form->addRow(buttons);
}

void PreferencesDialog::accept() {
  QSettings s;
  s.setValue(QStringLiteral("site/lat"), lat_->value());
  s.setValue(QStringLiteral("site/lon"), lon_->value());
  s.setValue(QStringLiteral("site/alt"), alt_->value());
  s.setValue(QStringLiteral("ui/language"), language_->currentData());
  setHistoryDatabase(historyDb_->text());
  s.setValue(QStringLiteral("history/station"), station_->text().trimmed());
  QDialog::accept();
}

}  // namespace magcal::ui
