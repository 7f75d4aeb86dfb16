#pragma once
// One device's connection box: protocol, port (listed with USB details), baud, connect /
// disconnect, live rate, error counters and a clear state. "Simulated devices" is a first-class
// port choice. The panel only describes what the user chose; DeviceSession does the connecting.
#include <QGroupBox>
#include <QString>

class QComboBox;
class QLabel;
class QPushButton;

namespace magcal::ui {

/// The unit being calibrated and the reference that gives true heading.
enum class DeviceRole { Ahrs, Reference };

struct DeviceChoice {
  QString protocol;  ///< decoder name: "mahrs", "xsens", "motioncal", "nmea"
  QString port;      ///< "simulated", a tty path, or tcp://host:port
  int baud = 115200;
  [[nodiscard]] bool simulated() const { return port == QLatin1String("simulated"); }
};

enum class LinkState { Disconnected, Connecting, NoData, Streaming, ChecksumErrors, Lost };
QString toText(LinkState state);

struct LinkStatus {
  LinkState state = LinkState::Disconnected;
  double rateHz = 0.0;
  quint64 samples = 0;
  quint64 checksumErrors = 0;
  quint64 lostFrames = 0;
  QString detail;  ///< e.g. the transport error
};

class DevicePanel : public QGroupBox {
  Q_OBJECT
 public:
  DevicePanel(const QString& title, const QString& defaultProtocol, QWidget* parent = nullptr);

  [[nodiscard]] DeviceChoice choice() const;
  void setChoice(const DeviceChoice& choice);
  void setStatus(const LinkStatus& status);
  [[nodiscard]] LinkState state() const { return state_; }
  /// Re-reads the serial port list (with vendor/product/serial as tooltip).
  void refreshPorts();

 signals:
  void connectRequested(const magcal::ui::DeviceChoice& choice);
  void disconnectRequested();

 private:
  void showState(const LinkStatus& status);

  QComboBox* protocol_;
  QComboBox* port_;
  QComboBox* baud_;
  QPushButton* connect_;
  QLabel* state_label_;
  QLabel* rate_;
  QLabel* errors_;
  LinkState state_ = LinkState::Disconnected;
  QString shownDetail_;
  bool stateShown_ = false;  // the state widgets show state_ / shownDetail_
};

}  // namespace magcal::ui
