#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

#include "ui/device_session.h"
#include "ui/wizard/pages.h"

namespace magcal::ui {

ConnectPage::ConnectPage(WizardState& state)
    : s_(state),
      ahrs_(new DevicePanel(tr("AHRS under calibration"), QStringLiteral("mahrs"), this)),
      reference_(new DevicePanel(tr("Reference IMU"), QStringLiteral("xsens"), this)),
      why_(new QLabel(this)) {
  setTitle(tr("1. Connect"));
  setSubTitle(
      tr("Choose the AHRS to calibrate and the reference IMU. Both must deliver data before "
         "the wizard goes on."));
  auto* simulated = new QPushButton(tr("Use the simulated devices"), this);
  auto* row = new QHBoxLayout;
  row->addWidget(ahrs_);
  row->addWidget(reference_);
  auto* layout = new QVBoxLayout(this);
  layout->addLayout(row);
  layout->addWidget(simulated, 0, Qt::AlignLeft);
  layout->addWidget(why_);
  layout->addStretch(1);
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
  connect(s_.session, &DeviceSession::statusChanged, this, [this] { refresh(); });
}

void ConnectPage::initializePage() { refresh(); }

void ConnectPage::refresh() {
  ahrs_->setStatus(s_.session->status(DeviceRole::Ahrs));
  reference_->setStatus(s_.session->status(DeviceRole::Reference));
  QStringList missing;
  auto explain = [&](DeviceRole role, const QString& name) {
    const LinkStatus st = s_.session->status(role);
    if (s_.session->isStreaming(role)) return;
    QString text = tr("%1: %2").arg(name, toText(st.state));
    if (!st.detail.isEmpty()) text += QStringLiteral(" (") + st.detail + QLatin1Char(')');
    missing << text;
  };
  explain(DeviceRole::Ahrs, tr("AHRS"));
  explain(DeviceRole::Reference, tr("Reference"));
  why_->setText(
      missing.isEmpty()
          ? tr("<span style='color:#2ca02c'>Both devices deliver data. Press Next.</span>")
          : tr("<span style='color:#d62728'>Cannot go on: %1.</span>")
                .arg(missing.join(QStringLiteral("; "))));
  emit completeChanged();
}

bool ConnectPage::isComplete() const {
  return s_.session->isStreaming(DeviceRole::Ahrs) &&
         s_.session->isStreaming(DeviceRole::Reference);
}

}  // namespace magcal::ui
