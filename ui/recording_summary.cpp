#include "ui/recording_summary.h"

#include <memory>

#include "device/codecs/decoder.h"
#include "device/recording/recording_reader.h"

namespace magcal::ui {

RecordingSummary summarizeRecording(const std::string& path) {
  device::RecordingReader reader(path);
  RecordingSummary summary;
  summary.path = path;
  std::vector<std::unique_ptr<codec::Decoder>> decoders;
  std::vector<bool> ended;
  for (const auto& p : reader.ports()) {
    summary.ports.push_back({p.name, p.protocol});
    summary.ports.back().firstTime = -1;
    decoders.push_back(p.protocol.empty() ? nullptr : codec::makeDecoder(p.protocol));
    if (decoders.back()) {
      decoders.back()->setSampleHandler([](const Sample&) {});  // counted in stats(), not kept
      decoders.back()->setMessageHandler([](const codec::Message&) {});
    }
    ended.push_back(false);
  }
  while (auto r = reader.next()) {
    if (r->port >= summary.ports.size() || ended[r->port]) continue;
    auto& port = summary.ports[r->port];
    if (r->kind == device::Record::Kind::Event) {
      // A replay stops this port at its first disconnect, so the count stops here too.
      ended[r->port] = true;
      port.endedByDisconnect = true;
      if (decoders[r->port]) decoders[r->port]->finish();
      continue;
    }
    if (port.firstTime < 0) port.firstTime = r->hostTime;
    port.lastTime = r->hostTime;
    if (decoders[r->port]) decoders[r->port]->feed(r->bytes, r->hostTime);
  }
  for (std::size_t i = 0; i < decoders.size(); ++i) {
    if (!decoders[i]) continue;
    if (!ended[i]) decoders[i]->finish();
    summary.ports[i].samples = decoders[i]->stats().samples;
  }
  for (auto& p : summary.ports)
    if (p.firstTime < 0) p.firstTime = 0;
  summary.truncatedTail = reader.truncatedTail();
  return summary;
}

}  // namespace magcal::ui
