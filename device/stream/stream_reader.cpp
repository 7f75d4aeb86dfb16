#include "device/stream/stream_reader.h"

#include "device/recording/recorder.h"
#include "device/stream/host_clock.h"

namespace magcal::device {

StreamReader::StreamReader(std::unique_ptr<Transport> transport,
                           std::unique_ptr<codec::Decoder> decoder, StreamOptions options)
    : transport_(std::move(transport)),
      decoder_(std::move(decoder)),
      options_(std::move(options)),
      samples_(options_.queueCapacity),
      preConnect_(options_.preConnect) {
  stats_.port = transport_->name();
  stats_.protocol = std::string(decoder_->protocol());
  decoder_->setSampleHandler([this](const Sample& s) {
    preConnect_.observe(s, decoder_->stats().lostFrames, decoder_->stats().counterGaps);
    if (options_.onSample) options_.onSample(s);
    samples_.push(s);
  });
  decoder_->setMessageHandler([this](const codec::Message& m) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      // Nobody may ever take e.g. text lines: keep only the newest, bounded.
      if (messages_.size() >= 4096) messages_.erase(messages_.begin(), messages_.begin() + 1024);
      messages_.push_back(m);
    }
    messageReady_.notify_all();
  });
}

StreamReader::~StreamReader() { stop(); }

void StreamReader::start() {
  if (running_) return;
  running_ = true;
  stopRequested_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.state = StreamState::Running;
  }
  thread_ = std::thread([this] { run(); });
}

void StreamReader::stop() {
  stopRequested_ = true;
  if (thread_.joinable()) thread_.join();
  transport_->close();
  std::lock_guard<std::mutex> lock(mutex_);
  if (stats_.state == StreamState::Running || stats_.state == StreamState::Starting)
    stats_.state = StreamState::Stopped;
}

void StreamReader::updateRate(double now) {
  // Caller holds mutex_. Rate over windows of about a second, so a GUI label is steady.
  if (rateWindowStart_ == 0.0) {
    rateWindowStart_ = now;
    rateWindowSamples_ = stats_.samples;
  } else if (now - rateWindowStart_ >= 1.0) {
    stats_.rateHz =
        static_cast<double>(stats_.samples - rateWindowSamples_) / (now - rateWindowStart_);
    rateWindowStart_ = now;
    rateWindowSamples_ = stats_.samples;
  }
}

void StreamReader::run() {
  std::vector<std::uint8_t> buffer(1 << 16);
  auto copyDecoderStats = [this] {
    const codec::DecoderStats& d = decoder_->stats();
    stats_.frames = d.frames;
    stats_.samples = d.samples;
    stats_.checksumErrors = d.checksumErrors;
    stats_.resyncs = d.resyncs;
    stats_.skippedBytes = d.skippedBytes;
    stats_.malformed = d.malformed;
    stats_.counterGaps = d.counterGaps - preConnect_.excludedGaps();
    stats_.lostFrames = d.lostFrames - preConnect_.excludedFrames();
    stats_.preConnectFrames = preConnect_.excludedFrames();
    stats_.queueOverflow = samples_.overflowed();
  };
  while (!stopRequested_) {
    std::size_t n = 0;
    try {
      n = transport_->read(buffer.data(), buffer.size(), options_.pollMs);
    } catch (const TransportError& e) {
      double now = hostNow();
      decoder_->finish();  // complete frames still buffered are delivered
      if (options_.recorder) options_.recorder->event(options_.recorderPort, now, e.what());
      {
        std::lock_guard<std::mutex> lock(mutex_);
        copyDecoderStats();
        if (!stopRequested_) {
          stats_.state = StreamState::Vanished;
          stats_.vanishedAt = now;
          stats_.disconnectReason = e.what();
        }
      }
      messageReady_.notify_all();
      break;
    }
    double now = hostNow();
    if (n > 0) {
      if (options_.recorder) options_.recorder->chunk(options_.recorderPort, now, buffer.data(), n);
      decoder_->feed(buffer.data(), n, now);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (n > 0) {
      if (stats_.firstDataTime == 0.0) stats_.firstDataTime = now;
      stats_.lastDataTime = now;
      stats_.bytes += n;
      ++stats_.chunks;
    }
    copyDecoderStats();
    updateRate(now);
  }
  running_ = false;
}

StreamStats StreamReader::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  StreamStats s = stats_;
  s.queueOverflow = samples_.overflowed();
  return s;
}

std::vector<codec::Message> StreamReader::takeMessages() {
  std::lock_guard<std::mutex> lock(mutex_);
  return std::exchange(messages_, {});
}

std::optional<codec::Message> StreamReader::waitForMessage(
    const std::function<bool(const codec::Message&)>& match, int timeoutMs) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
  for (;;) {
    for (auto it = messages_.begin(); it != messages_.end(); ++it) {
      if (match(*it)) {
        codec::Message found = std::move(*it);
        messages_.erase(it);
        return found;
      }
    }
    if (stats_.state == StreamState::Vanished) return std::nullopt;
    if (messageReady_.wait_until(lock, deadline) == std::cv_status::timeout &&
        std::chrono::steady_clock::now() >= deadline) {
      for (auto it = messages_.begin(); it != messages_.end(); ++it)
        if (match(*it)) {
          codec::Message found = std::move(*it);
          messages_.erase(it);
          return found;
        }
      return std::nullopt;
    }
  }
}

void StreamReader::send(const std::vector<std::uint8_t>& bytes, int timeoutMs) {
  transport_->write(bytes.data(), bytes.size(), timeoutMs);
}

}  // namespace magcal::device
