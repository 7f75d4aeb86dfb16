#include "ui/device_session.h"

#include <QDir>
#include <QMetaType>
#include <QStandardPaths>
#include <optional>

#include "ui/device_link.h"
#include "ui/simulated_rig.h"

namespace magcal::ui {

namespace {
std::size_t index(DeviceRole role) { return role == DeviceRole::Ahrs ? 0 : 1; }
}  // namespace

DeviceSession::DeviceSession(QObject* parent) : QObject(parent) {
  qRegisterMetaType<magcal::ui::DeviceRole>();
  qRegisterMetaType<magcal::ui::LinkStatus>();
  qRegisterMetaType<std::vector<magcal::Sample>>();
  const QString data = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
  QDir().mkpath(data);
  flashPath_ = data + QStringLiteral("/simulated-ahrs.flash");
  timer_.setInterval(33);
  connect(&timer_, &QTimer::timeout, this, &DeviceSession::poll);
  timer_.start();
}

DeviceSession::~DeviceSession() {
  for (auto& l : links_) l.reset();
  rig_.reset();
}

std::shared_ptr<SimulatedRig> DeviceSession::rigFor(DeviceRole role, const DeviceChoice& choice) {
  const std::string protocol =
      role == DeviceRole::Ahrs ? choice.protocol.toStdString() : std::string();
  const bool protocolChanged =
      rig_ && role == DeviceRole::Ahrs && rig_->config().ahrsProtocol != protocol;
  if (!rig_ || rigEndTaken_[index(role)] || protocolChanged) {
    // A new rig: the other simulated link (if any) moves over to it so both share one motion.
    SimulatedRigConfig c;
    if (role == DeviceRole::Ahrs)
      c.ahrsProtocol = protocol == "motioncal" ? "motioncal" : "mahrs";
    else if (rig_)
      c.ahrsProtocol = rig_->config().ahrsProtocol;
    c.scenario = scenario_;
    c.flashPath = flashPath_.toStdString();
    const DeviceRole other = role == DeviceRole::Ahrs ? DeviceRole::Reference : DeviceRole::Ahrs;
    const bool reopenOther = links_[index(other)] && links_[index(other)]->simulated();
    links_[index(role)].reset();
    if (reopenOther) links_[index(other)].reset();
    rig_.reset();
    rig_ = std::make_shared<SimulatedRig>(c);
    rigEndTaken_ = {false, false};
    if (reopenOther) {
      const DeviceChoice otherChoice{other == DeviceRole::Ahrs
                                         ? QString::fromStdString(c.ahrsProtocol)
                                         : QStringLiteral("xsens"),
                                     QStringLiteral("simulated"), 115200};
      rigEndTaken_[index(other)] = true;
      links_[index(other)] = openSimulatedLink(
          otherChoice, other == DeviceRole::Ahrs ? rig_->takeAhrs() : rig_->takeReference(), rig_);
    }
  }
  return rig_;
}

void DeviceSession::connectDevice(DeviceRole role, const DeviceChoice& choice) {
  auto& link = links_[index(role)];
  link.reset();
  LinkStatus s;
  try {
    if (choice.simulated()) {
      DeviceChoice c = choice;
      if (role == DeviceRole::Reference)
        c.protocol = QStringLiteral("xsens");  // the rig's reference is an MTi
      else if (c.protocol != QLatin1String("motioncal"))
        c.protocol = QStringLiteral("mahrs");
      auto rig = rigFor(role, c);
      rigEndTaken_[index(role)] = true;
      link = openSimulatedLink(c, role == DeviceRole::Ahrs ? rig->takeAhrs() : rig->takeReference(),
                               rig);
    } else {
      link = openPortLink(choice);
    }
    s = link->status();
  } catch (const std::exception& e) {
    link.reset();
    s.state = LinkState::Disconnected;
    s.detail = QString::fromStdString(e.what());
  }
  status_[index(role)] = s;
  emit statusChanged(role, s);
}

void DeviceSession::setSimulatedScenario(sim::Scenario scenario) {
  if (scenario == scenario_ && rig_) return;
  scenario_ = scenario;
  std::array<std::optional<DeviceChoice>, 2> reopen;
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference})
    if (links_[index(role)] && links_[index(role)]->simulated())
      reopen[index(role)] = links_[index(role)]->choice();
  for (auto& l : links_)
    if (l && l->simulated()) l.reset();
  rig_.reset();
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference})
    if (reopen[index(role)]) connectDevice(role, *reopen[index(role)]);
}

void DeviceSession::disconnectDevice(DeviceRole role) {
  links_[index(role)].reset();
  status_[index(role)] = LinkStatus{};
  emit statusChanged(role, status_[index(role)]);
}

LinkStatus DeviceSession::status(DeviceRole role) const { return status_[index(role)]; }

bool DeviceSession::isStreaming(DeviceRole role) const {
  return status_[index(role)].state == LinkState::Streaming ||
         status_[index(role)].state == LinkState::ChecksumErrors;
}

DeviceLink* DeviceSession::link(DeviceRole role) const { return links_[index(role)].get(); }

void DeviceSession::poll() {
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
    auto& link = links_[index(role)];
    if (!link) continue;
    std::vector<Sample> samples = link->take();
    if (!samples.empty()) emit samplesArrived(role, samples);
    LinkStatus s = link->status();
    auto& old = status_[index(role)];
    if (s.state != old.state || s.samples != old.samples ||
        s.checksumErrors != old.checksumErrors) {
      old = s;
      emit statusChanged(role, s);
    }
  }
}

}  // namespace magcal::ui
