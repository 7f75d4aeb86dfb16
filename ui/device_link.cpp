#include "ui/device_link.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <stdexcept>

#include "device/codecs/decoder.h"
#include "device/stream/host_clock.h"
#include "device/stream/stream_reader.h"
#include "device/transport/open_transport.h"
#include "device/transport/replay_transport.h"
#include "device/writeback/calibration_writer.h"
#include "ui/recording_tap.h"
#include "ui/simulated_rig.h"

namespace magcal::ui {

DeviceLink::DeviceLink(DeviceChoice choice, std::unique_ptr<device::StreamReader> reader,
                       std::shared_ptr<SimulatedRig> rig, RecordingTap* tap)
    : choice_(std::move(choice)), reader_(std::move(reader)), rig_(std::move(rig)), tap_(tap) {}

void DeviceLink::setRecorder(std::shared_ptr<device::Recorder> recorder, std::uint8_t port) {
  if (tap_) tap_->setRecorder(std::move(recorder), port);
}

DeviceLink::~DeviceLink() {
  if (reader_) reader_->stop();
}

std::vector<Sample> DeviceLink::take() { return reader_->samples().takeAll(); }

LinkStatus DeviceLink::status() {
  const device::StreamStats st = reader_->stats();
  LinkStatus s;
  s.rateHz = st.rateHz;
  s.samples = st.samples;
  s.checksumErrors = st.checksumErrors;
  s.lostFrames = st.lostFrames;
  // "checksum errors" is a state only while errors keep coming (within the last ~2 s).
  const double now = st.lastDataTime;
  if (st.checksumErrors != lastChecksumErrors_) {
    recentErrors_ = true;
    lastErrorCheck_ = now;
    lastChecksumErrors_ = st.checksumErrors;
  } else if (now - lastErrorCheck_ > 2.0) {
    recentErrors_ = false;
  }
  switch (st.state) {
    case device::StreamState::Starting:
      s.state = LinkState::Connecting;
      break;
    case device::StreamState::Running:
      s.state = st.samples == 0 ? LinkState::NoData
                : recentErrors_ ? LinkState::ChecksumErrors
                                : LinkState::Streaming;
      break;
    case device::StreamState::Vanished:
      s.state = LinkState::Lost;
      s.detail = QString::fromStdString(st.disconnectReason);
      break;
    case device::StreamState::Stopped:
      s.state = LinkState::Disconnected;
      break;
  }
  // A replayed link says so in the panel: its port is a file, not a device, and its end is the
  // end of the file, not a lost device.
  if (choice_.port.startsWith(QLatin1String("replay:"))) {
    const QString file = QFileInfo(choice_.port.mid(7)).fileName();
    if (s.state == LinkState::Lost) {
      s.state = LinkState::Disconnected;
      s.detail =
          QCoreApplication::translate("magcal::ui::DevicePanel", "replay of %1 finished").arg(file);
    } else {
      s.detail = QCoreApplication::translate("magcal::ui::DevicePanel", "replay of %1").arg(file);
    }
  }
  return s;
}

device::WriteResult DeviceLink::writeCalibration(const Calibration& calibration,
                                                 bool validationPassed,
                                                 const std::vector<std::uint8_t>& neuralModel) {
  device::WriteOptions options;
  options.validationPassed = validationPassed;
  if (choice_.protocol == QLatin1String("mahrs")) {
    auto image = device::toMahrsImage(calibration);
    image.neuralModel = neuralModel;
    return device::writeMahrs(*reader_, image, options);
  }
  if (choice_.protocol == QLatin1String("motioncal"))
    return device::writeMotionCal(*reader_, device::toMotionCal(calibration), options);
  device::WriteResult r;
  r.failure = device::WriteFailure::Rejected;
  r.reason = "protocol " + choice_.protocol.toStdString() + " has no calibration write";
  return r;
}

std::optional<Calibration> DeviceLink::readCalibration(std::string& why, bool* holdsNone) {
  if (holdsNone) *holdsNone = false;
  if (choice_.protocol != QLatin1String("mahrs")) {
    why = "protocol " + choice_.protocol.toStdString() + " cannot read a calibration back";
    return std::nullopt;
  }
  constexpr std::uint32_t kNoAnswer = 0xffffffffu;
  std::uint32_t generation = kNoAnswer;
  auto image = device::readActiveMahrs(*reader_, 1500, why, &generation);
  if (!image) {
    // The status answer came and no image followed it: generation 0 is the factory state.
    if (holdsNone) *holdsNone = generation == 0;
    return std::nullopt;
  }
  Calibration c;
  c.hardIron = image->hardIron;
  c.softIron = image->softIron;
  c.fieldStrength = image->fieldStrengthUt;
  return c;
}

std::string DeviceLink::identity() const {
  return choice_.protocol.toStdString() + " on " +
         (rig_ ? std::string("simulated device") : choice_.port.toStdString());
}

namespace {
std::unique_ptr<DeviceLink> startLink(const DeviceChoice& choice,
                                      std::unique_ptr<device::Transport> transport,
                                      std::shared_ptr<SimulatedRig> rig,
                                      device::StreamOptions options = {}) {
  auto decoder = codec::makeDecoder(choice.protocol.toStdString());
  // Every live link goes through a tap, so the dashboard can start recording at any moment.
  auto tapped = std::make_unique<RecordingTap>(std::move(transport));
  RecordingTap* tap = tapped.get();
  auto reader = std::make_unique<device::StreamReader>(std::move(tapped), std::move(decoder),
                                                       std::move(options));
  reader->start();
  return std::make_unique<DeviceLink>(choice, std::move(reader), std::move(rig), tap);
}
}  // namespace

std::unique_ptr<DeviceLink> openPortLink(const DeviceChoice& choice) {
  return startLink(choice, device::openTransport(choice.port.toStdString(), choice.baud), nullptr);
}

std::unique_ptr<DeviceLink> openSimulatedLink(const DeviceChoice& choice,
                                              std::unique_ptr<device::Transport> transport,
                                              std::shared_ptr<SimulatedRig> rig) {
  if (!transport) throw std::runtime_error("simulated device: link already in use");
  return startLink(choice, std::move(transport), std::move(rig));
}

std::unique_ptr<DeviceLink> openReplayLink(const DeviceChoice& choice, const std::string& path,
                                           std::size_t port, double speed,
                                           std::chrono::steady_clock::time_point start) {
  device::StreamOptions options;
  options.preConnect.windowS = 0;  // a recording's gaps all count; fast replays squeeze host time
  return startLink(choice, std::make_unique<device::ReplayTransport>(path, port, speed, start),
                   nullptr, std::move(options));
}

}  // namespace magcal::ui
