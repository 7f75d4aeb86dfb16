#include <QButtonGroup>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QRadioButton>
#include <QVBoxLayout>
#include <array>

#include "ui/device_link.h"
#include "ui/device_session.h"
#include "ui/wizard/pages.h"

namespace magcal::ui {

ConnectPage::ConnectPage(WizardState& state)
    : s_(state),
      ahrs_(new DevicePanel(tr("AHRS under calibration"), QStringLiteral("mahrs"), this)),
      reference_(new DevicePanel(tr("Reference IMU"), QStringLiteral("xsens"), this)),
      paths_(new QButtonGroup(this)),
      allowedText_(new QLabel(this)),
      why_(new QLabel(this)) {
  setTitle(tr("1. Connect"));
  setSubTitle(
      tr("Connect the AHRS to calibrate, and the reference IMU if you have one, then choose "
         "what to do. Below it says which paths the connected devices allow."));
  auto* simulated = new QPushButton(tr("Use the simulated devices"), this);
  auto* row = new QHBoxLayout;
  row->addWidget(ahrs_);
  row->addWidget(reference_);

  auto* box = new QGroupBox(tr("What to do"), this);
  auto* boxLayout = new QVBoxLayout(box);
  const std::array<QString, 3> labels{
      tr("Calibrate with a reference IMU: fit the magnetometer, then train and validate a "
         "heading correction against the reference"),
      tr("Calibrate the magnetometer only (no reference): fit, validate on held-out samples, "
         "write; the heading pages are skipped"),
      tr("Verify only: record, compare with the calibration the device holds, report keep or "
         "recalibrate; nothing is written")};
  const std::array<const char*, 3> names{"pathWithReference", "pathMagnetometerOnly",
                                         "pathVerifyOnly"};
  for (int i = 0; i < 3; ++i) {
    auto* b = new QRadioButton(labels[std::size_t(i)], box);
    b->setObjectName(QLatin1String(names[std::size_t(i)]));
    paths_->addButton(b, i);
    boxLayout->addWidget(b);
  }
  paths_->button(int(s_.path))->setChecked(true);
  allowedText_->setObjectName(QStringLiteral("allowedPaths"));
  allowedText_->setTextFormat(Qt::RichText);
  allowedText_->setWordWrap(true);
  boxLayout->addWidget(allowedText_);

  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(simulated, 0, Qt::AlignLeft);
  layout->addWidget(box);
  layout->addWidget(why_);
  layout->addStretch(1);
  why_->setObjectName(QStringLiteral("connectState"));
  why_->setWordWrap(true);
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
    DevicePanel* p = role == DeviceRole::Ahrs ? ahrs_ : reference_;
    connect(p, &DevicePanel::connectRequested, this,
            [this, role](const DeviceChoice& c) { s_.session->connectDevice(role, c); });
    connect(p, &DevicePanel::disconnectRequested, this,
            [this, role] { s_.session->disconnectDevice(role); });
  }
  connect(simulated, &QPushButton::clicked, this, [this] {
    s_.session->connectDevice(DeviceRole::Ahrs,
                              {QStringLiteral("mahrs"), QStringLiteral("simulated"), 115200});
    s_.session->connectDevice(DeviceRole::Reference,
                              {QStringLiteral("xsens"), QStringLiteral("simulated"), 115200});
  });
  connect(paths_, &QButtonGroup::idClicked, this, [this](int id) {
    userChosePath_ = true;
    setPath(WizardPath(id));
  });
  connect(s_.session, &DeviceSession::statusChanged, this, [this] { refresh(); });
}

void ConnectPage::initializePage() { refresh(); }

bool ConnectPage::canReadCalibration() const {
  // Only the mahrs protocol can report what the device holds (device/writeback readActiveMahrs).
  const DeviceLink* link = s_.session->link(DeviceRole::Ahrs);
  return link && link->choice().protocol == QLatin1String("mahrs");
}

bool ConnectPage::allows(WizardPath path) const {
  const bool ahrs = s_.session->isStreaming(DeviceRole::Ahrs);
  switch (path) {
    case WizardPath::WithReference:
      return ahrs && s_.session->isStreaming(DeviceRole::Reference);
    case WizardPath::MagnetometerOnly:
      return ahrs;
    case WizardPath::VerifyOnly:
      return ahrs && canReadCalibration();
  }
  return false;
}

void ConnectPage::setPath(WizardPath path) {
  if (s_.path != path) {
    s_.path = path;
    emit pathChanged();
  }
  paths_->button(int(path))->setChecked(true);
  refresh();
}

QString ConnectPage::deviceLine(DeviceRole role, const QString& name) const {
  const LinkStatus st = s_.session->status(role);
  QString text = tr("%1: %2").arg(name, toText(st.state));
  if (!st.detail.isEmpty()) text += QStringLiteral(" (") + st.detail + QLatin1Char(')');
  return text;
}

void ConnectPage::refresh() {
  ahrs_->setStatus(s_.session->status(DeviceRole::Ahrs));
  reference_->setStatus(s_.session->status(DeviceRole::Reference));
  // Until the operator picks a path, the page follows the devices: the fullest path they allow.
  if (!userChosePath_ && !s_.pathFromSession) {
    const WizardPath best = allows(WizardPath::WithReference)      ? WizardPath::WithReference
                            : allows(WizardPath::MagnetometerOnly) ? WizardPath::MagnetometerOnly
                                                                   : s_.path;
    if (best != s_.path) {
      s_.path = best;
      paths_->button(int(best))->setChecked(true);
      emit pathChanged();
    }
  }
  const bool ahrs = s_.session->isStreaming(DeviceRole::Ahrs);
  const bool reference = s_.session->isStreaming(DeviceRole::Reference);
  auto line = [](bool ok, const QString& what, const QString& why) {
    return ok ? QStringLiteral("<span style='color:#2ca02c'>&#10003; %1</span>").arg(what)
              : QStringLiteral("<span style='color:#777777'>&#10007; %1: %2</span>").arg(what, why);
  };
  QStringList lines;
  lines << tr("With the devices connected now:");
  lines << line(allows(WizardPath::WithReference), tr("with a reference IMU"),
                !ahrs ? tr("needs the AHRS and the reference streaming")
                      : tr("needs the reference IMU streaming"));
  lines << line(allows(WizardPath::MagnetometerOnly), tr("magnetometer only"),
                tr("needs the AHRS streaming"));
  lines << line(allows(WizardPath::VerifyOnly), tr("verify only"),
                !ahrs ? tr("needs the AHRS streaming")
                      : tr("the AHRS protocol cannot report the calibration it holds (MAHRS can)"));
  if (ahrs && !reference)
    lines << tr(
        "<small>No reference IMU: heading can be predicted from the magnetometer fit, "
        "but no heading correction can be trained or checked against a true heading."
        "</small>");
  allowedText_->setText(lines.join(QStringLiteral("<br>")));

  if (allows(s_.path)) {
    why_->setText(
        tr("<span style='color:#2ca02c'>Ready: %1. Press Next.</span>").arg(pathTitle(s_.path)));
  } else {
    QStringList missing;
    if (!ahrs) missing << deviceLine(DeviceRole::Ahrs, tr("AHRS"));
    if (s_.path == WizardPath::WithReference && !reference)
      missing << deviceLine(DeviceRole::Reference, tr("Reference"));
    if (s_.path == WizardPath::VerifyOnly && ahrs && !canReadCalibration())
      missing << tr("the AHRS protocol cannot report the calibration it holds");
    why_->setText(tr("<span style='color:#d62728'>Cannot go on (%1): %2.</span>")
                      .arg(pathTitle(s_.path), missing.join(QStringLiteral("; "))));
  }
  emit completeChanged();
}

QString ConnectPage::pathTitle(WizardPath path) {
  switch (path) {
    case WizardPath::WithReference:
      return tr("calibrate with a reference IMU");
    case WizardPath::MagnetometerOnly:
      return tr("calibrate the magnetometer only");
    case WizardPath::VerifyOnly:
      return tr("verify only");
  }
  return {};
}

bool ConnectPage::isComplete() const { return allows(s_.path); }

}  // namespace magcal::ui
