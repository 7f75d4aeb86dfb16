#include "ui/device_panel.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QToolButton>

#include "device/transport/serial_port_transport.h"

namespace magcal::ui {

QString toText(LinkState state) {
  switch (state) {
    case LinkState::Disconnected:
      return DevicePanel::tr("disconnected");
    case LinkState::Connecting:
      return DevicePanel::tr("connecting");
    case LinkState::NoData:
      return DevicePanel::tr("connected, no data");
    case LinkState::Streaming:
      return DevicePanel::tr("connected, streaming");
    case LinkState::ChecksumErrors:
      return DevicePanel::tr("connected, checksum errors");
    case LinkState::Lost:
      return DevicePanel::tr("device lost (unplugged?)");
  }
  return {};
}

DevicePanel::DevicePanel(const QString& title, const QString& defaultProtocol, QWidget* parent)
    : QGroupBox(title, parent),
      protocol_(new QComboBox(this)),
      port_(new QComboBox(this)),
      baud_(new QComboBox(this)),
      connect_(new QPushButton(QIcon(QStringLiteral(":/icons/connect.svg")), tr("Connect"), this)),
      state_label_(new QLabel(this)),
      rate_(new QLabel(this)),
      errors_(new QLabel(this)) {
  protocol_->addItem(tr("MAHRS (own binary)"), QStringLiteral("mahrs"));
  protocol_->addItem(tr("Xsens MT (MTData2)"), QStringLiteral("xsens"));
  protocol_->addItem(tr("MotionCal / Adafruit (Raw:)"), QStringLiteral("motioncal"));
  protocol_->addItem(tr("NMEA 0183 (HDT/HDG)"), QStringLiteral("nmea"));
  protocol_->setCurrentIndex(std::max(0, protocol_->findData(defaultProtocol)));
  protocol_->setObjectName(QStringLiteral("protocol"));
  port_->setObjectName(QStringLiteral("port"));
  baud_->setObjectName(QStringLiteral("baud"));
  connect_->setObjectName(QStringLiteral("connect"));
  errors_->setObjectName(QStringLiteral("errors"));
  port_->setEditable(true);
  // Enter in the port box must not add the typed name as a list entry: such an entry has no port
  // data, and choice() would then connect to an empty name.
  port_->setInsertPolicy(QComboBox::NoInsert);
  port_->setMinimumContentsLength(14);
  for (int b : {9600, 19200, 38400, 57600, 115200, 230400, 460800, 921600})
    baud_->addItem(QString::number(b), b);
  baud_->setCurrentText(QStringLiteral("115200"));
  auto* refresh = new QToolButton(this);
  refresh->setText(QStringLiteral("\u21bb"));
  refresh->setToolTip(tr("List serial ports again"));
  connect(refresh, &QToolButton::clicked, this, &DevicePanel::refreshPorts);
  auto* portRow = new QHBoxLayout;
  portRow->addWidget(port_, 1);
  portRow->addWidget(refresh);

  auto* form = new QFormLayout(this);
  form->addRow(tr("Protocol"), protocol_);
  form->addRow(tr("Port"), portRow);
  form->addRow(tr("Baud"), baud_);
  form->addRow(connect_);
  form->addRow(tr("State"), state_label_);
  form->addRow(tr("Rate"), rate_);
  form->addRow(tr("Errors"), errors_);
  refreshPorts();
  setStatus({});

  connect(connect_, &QPushButton::clicked, this, [this] {
    if (state_ == LinkState::Disconnected || state_ == LinkState::Lost)
      emit connectRequested(choice());
    else
      emit disconnectRequested();
  });
}

void DevicePanel::refreshPorts() {
  const QString current = port_->currentText();
  port_->clear();
  port_->addItem(tr("Simulated devices"), QStringLiteral("simulated"));
  for (const auto& p : device::listSerialPorts()) {
    QString label = QString::fromStdString(p.name);
    if (!p.description.empty())
      label += QStringLiteral(" - ") + QString::fromStdString(p.description);
    port_->addItem(label, QString::fromStdString(p.name));
    QString tip = QString::fromStdString(p.transport);
    if (p.usbVid && p.usbPid)
      tip += QStringLiteral(" VID:PID %1:%2")
                 .arg(*p.usbVid, 4, 16, QLatin1Char('0'))
                 .arg(*p.usbPid, 4, 16, QLatin1Char('0'));
    if (!p.manufacturer.empty())
      tip += QStringLiteral("\n") + QString::fromStdString(p.manufacturer);
    if (!p.product.empty()) tip += QStringLiteral(" ") + QString::fromStdString(p.product);
    if (!p.serialNumber.empty())
      tip += QStringLiteral("\nS/N ") + QString::fromStdString(p.serialNumber);
    port_->setItemData(port_->count() - 1, tip, Qt::ToolTipRole);
  }
  const int i = port_->findData(current);
  if (i >= 0) port_->setCurrentIndex(i);
}

DeviceChoice DevicePanel::choice() const {
  DeviceChoice c;
  c.protocol = protocol_->currentData().toString();
  // A listed entry shows a label ("/dev/ttyUSB0 - FT232R") and carries the port name as data;
  // anything typed is the port name itself.
  const int i = port_->currentIndex();
  const QString listed = i >= 0 && port_->itemText(i) == port_->currentText()
                             ? port_->itemData(i).toString()
                             : QString();
  c.port = listed.isEmpty() ? port_->currentText().trimmed() : listed;
  c.baud = baud_->currentData().toInt();
  return c;
}

void DevicePanel::setChoice(const DeviceChoice& c) {
  protocol_->setCurrentIndex(std::max(0, protocol_->findData(c.protocol)));
  const int i = port_->findData(c.port);
  if (i >= 0)
    port_->setCurrentIndex(i);
  else
    port_->setEditText(c.port);
  baud_->setCurrentText(QString::number(c.baud));
}

void DevicePanel::setStatus(const LinkStatus& s) {
  // The session reports a new sample count at every 33 ms poll. Each widget change repaints the
  // window, which with the OpenGL 3-D view in it is composed through OpenGL (15-55 ms under
  // Xvfb + llvmpipe, see live_dashboard.cpp): so the state widgets (rich text, SVG icon) are
  // touched only when the state changes, and a count label only when its text does.
  if (!stateShown_ || s.state != state_ || s.detail != shownDetail_) showState(s);
  const bool idle = s.state == LinkState::Disconnected || s.state == LinkState::Lost;
  const QString rate =
      idle ? QStringLiteral("-") : tr("%1 Hz, %2 samples").arg(s.rateHz, 0, 'f', 1).arg(s.samples);
  if (rate_->text() != rate) rate_->setText(rate);
  const QString errors = tr("%1 checksum, %2 lost frames").arg(s.checksumErrors).arg(s.lostFrames);
  if (errors_->text() != errors) errors_->setText(errors);
}

void DevicePanel::showState(const LinkStatus& s) {
  state_ = s.state;
  shownDetail_ = s.detail;
  stateShown_ = true;
  const bool idle = s.state == LinkState::Disconnected || s.state == LinkState::Lost;
  connect_->setText(idle ? tr("Connect") : tr("Disconnect"));
  connect_->setIcon(QIcon(idle ? QStringLiteral(":/icons/connect.svg")
                               : QStringLiteral(":/icons/disconnect.svg")));
  protocol_->setEnabled(idle);
  port_->setEnabled(idle);
  baud_->setEnabled(idle);
  const char* colour = s.state == LinkState::Streaming        ? "#2ca02c"
                       : (s.state == LinkState::Disconnected) ? "#555555"
                       : (s.state == LinkState::Connecting)   ? "#1f77b4"
                                                              : "#d62728";
  QString text =
      QStringLiteral("<b style='color:%1'>%2</b>").arg(QLatin1String(colour), toText(s.state));
  if (!s.detail.isEmpty())
    text += QStringLiteral("<br><small>%1</small>").arg(s.detail.toHtmlEscaped());
  state_label_->setText(text);
  state_label_->setWordWrap(true);
}

}  // namespace magcal::ui
