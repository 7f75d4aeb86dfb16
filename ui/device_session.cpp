#include "ui/device_session.h"

#include <QDir>
#include <QMetaType>
#include <QStandardPaths>
#include <optional>

#include "device/recording/recorder.h"
#include "device/recording/recording_reader.h"
#include "ui/device_link.h"
#include "ui/resident_memory.h"
#include "ui/simulated_rig.h"

namespace magcal::ui {

namespace {
std::size_t index(DeviceRole role) { return role == DeviceRole::Ahrs ? 0 : 1; }
// A new sample count alone is reported at most this often (a state or error change at once):
// each report repaints the device panel, and a repaint of the window that holds the OpenGL 3-D
// view is composed through OpenGL (15-55 ms under Xvfb + llvmpipe, live_dashboard.cpp). Four a
// second reads as a running count.
constexpr qint64 kCountReportMs = 250;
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
  stopRecording();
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
    c.referenceRateHz = referenceRateHz_;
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
  if (replaying()) {
    // Going live again ends the replay: the other replayed link goes too.
    replayPath_.clear();
    for (auto& l : links_) l.reset();
    for (DeviceRole r : {DeviceRole::Ahrs, DeviceRole::Reference}) {
      status_[index(r)] = LinkStatus{};
      if (r != role) emit statusChanged(r, status_[index(r)]);
    }
  }
  lastChoice_[index(role)] = choice;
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
    attachRecorder(role);
    // Live mode from here on: no page of the GUI's code may have to come back from disk.
    keepTouchedPagesResident();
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

std::optional<DeviceChoice> DeviceSession::lastChoice(DeviceRole role) const {
  return lastChoice_[index(role)];
}

void DeviceSession::attachRecorder(DeviceRole role) {
  if (links_[index(role)] && recorder_)
    links_[index(role)]->setRecorder(recorder_, static_cast<std::uint8_t>(index(role)));
}

void DeviceSession::startRecording(const QString& path) {
  stopRecording();
  // Port order is fixed (0 AHRS, 1 reference) so a replay knows which stream is which.
  std::vector<device::RecordedPort> ports;
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
    const auto& c = links_[index(role)] ? std::optional<DeviceChoice>(links_[index(role)]->choice())
                                        : lastChoice_[index(role)];
    ports.push_back(
        {c ? c->port.toStdString() : std::string(), c ? c->protocol.toStdString() : std::string()});
  }
  recorder_ = std::make_shared<device::Recorder>(path.toStdString(), ports);
  recordingPath_ = path;
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) attachRecorder(role);
}

QString DeviceSession::recordingFailure() const {
  if (!recorder_) return {};
  auto failure = recorder_->failure();
  return failure ? QString::fromStdString(*failure) : QString();
}

void DeviceSession::stopRecording() {
  for (auto& l : links_)
    if (l) l->setRecorder(nullptr, 0);
  recorder_.reset();  // a chunk in flight holds its own reference; the file closes after it
}

void DeviceSession::startReplay(const QString& path, double speed) {
  stopRecording();
  std::vector<device::RecordedPort> ports;
  {
    device::RecordingReader reader(path.toStdString());  // refuses what is not a recording
    ports = reader.ports();
  }
  for (auto& l : links_) l.reset();
  rig_.reset();
  replayPath_ = path;
  // One time origin for both ports, so the AHRS and reference keep their recorded offsets.
  const auto start = std::chrono::steady_clock::now() + std::chrono::milliseconds(100);
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
    const std::size_t i = index(role);
    LinkStatus s;
    if (i < ports.size() && !ports[i].protocol.empty()) {
      const DeviceChoice c{QString::fromStdString(ports[i].protocol),
                           QStringLiteral("replay:") + path, 115200};
      links_[i] = openReplayLink(c, path.toStdString(), i, speed, start);
      s = links_[i]->status();
    } else {
      s.detail = tr("not in the recording");
    }
    status_[i] = s;
    emit statusChanged(role, s);
  }
}

bool DeviceSession::replayFinished() const {
  if (!replaying()) return false;
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i] && status_[i].state != LinkState::Lost &&
        status_[i].state != LinkState::Disconnected)
      return false;
  return true;
}

void DeviceSession::poll() {
  for (DeviceRole role : {DeviceRole::Ahrs, DeviceRole::Reference}) {
    auto& link = links_[index(role)];
    if (!link) continue;
    std::vector<Sample> samples = link->take();
    if (!samples.empty()) emit samplesArrived(role, samples);
    LinkStatus s = link->status();
    auto& old = status_[index(role)];
    auto& reported = countReported_[index(role)];
    const bool changed = s.state != old.state || s.checksumErrors != old.checksumErrors ||
                         s.lostFrames != old.lostFrames || s.detail != old.detail;
    const bool counted = s.samples != old.samples;
    old = s;
    if (changed || (counted && (!reported.isValid() || reported.elapsed() >= kCountReportMs))) {
      reported.start();
      emit statusChanged(role, s);
    }
  }
}

}  // namespace magcal::ui
