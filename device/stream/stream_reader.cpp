#include "device/stream/stream_reader.h"

#include "device/recording/recorder.h"
#include "device/stream/host_clock.h"
#include "device/stream/thread_priority.h"

namespace magcal::device {
namespace {

// One read() takes up to this much: at 1 kHz a reader that was starved for a second catches up
// in a few reads instead of thousands.
constexpr std::size_t kMaxRead = 256u << 10;
// Room the reader asks of the ring before reading; a pty or socket hands over at most a few KiB
// per read unless the reader was late, and then the next read takes the rest.
constexpr std::size_t kMinRead = 4096;
// How long the decode thread sleeps when woken by nobody: bounds stop() latency only.
constexpr auto kDecoderIdle = std::chrono::milliseconds(20);

}  // namespace

StreamReader::StreamReader(std::unique_ptr<Transport> transport,
                           std::unique_ptr<codec::Decoder> decoder, StreamOptions options)
    : transport_(std::move(transport)),
      decoder_(std::move(decoder)),
      options_(std::move(options)),
      samples_(options_.queueCapacity),
      ring_(options_.ringBytes, options_.ringChunks),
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
  readerDone_ = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.state = StreamState::Running;
  }
  decodeThread_ = std::thread([this] { decodeLoop(); });
  reader_ = std::thread([this] { readLoop(); });
}

void StreamReader::stop() {
  stopRequested_ = true;
  if (reader_.joinable()) reader_.join();
  if (decodeThread_.joinable()) decodeThread_.join();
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

void StreamReader::copyDecoderStats() {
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
}

void StreamReader::readLoop() {
  if (options_.raisePriority && transport_->live()) {
    std::string priority = raiseThreadPriority();
    std::lock_guard<std::mutex> lock(mutex_);
    stats_.readerPriority = std::move(priority);
  }
  auto wakeDecoder = [this] {
    // Pairs with the fence in decodeLoop: either the decoder sees the new chunk or we see it
    // going to sleep (and notify under the mutex it waits with).
    std::atomic_thread_fence(std::memory_order_seq_cst);
    if (decoderSleeping_.load(std::memory_order_relaxed)) {
      std::lock_guard<std::mutex> lock(wakeMutex_);
      wake_.notify_all();
    }
  };
  while (!stopRequested_) {
    ChunkRing::Span span = ring_.writable(kMinRead);
    if (span.size == 0) {
      // The decoder is far behind (only a replay read as fast as possible gets here): wait for
      // room rather than drop what was read; a live device's bytes wait in the kernel meanwhile.
      ++ringFullWaits_;
      std::unique_lock<std::mutex> lock(wakeMutex_);
      readerWaitingForRoom_ = true;
      wake_.notify_all();
      wake_.wait_for(lock, std::chrono::milliseconds(5));
      readerWaitingForRoom_ = false;
      continue;
    }
    std::size_t n = 0;
    try {
      n = transport_->read(span.data, std::min(span.size, kMaxRead), options_.pollMs);
    } catch (const TransportError& e) {
      disconnectReason_ = e.what();
      vanishedAt_ = hostNow();
      break;
    }
    if (n == 0) continue;
    const double now = hostNow();
    ring_.commit(n, now);
    if (firstDataTime_.load(std::memory_order_relaxed) == 0.0) firstDataTime_.store(now);
    lastDataTime_.store(now, std::memory_order_relaxed);
    bytes_.fetch_add(n, std::memory_order_relaxed);
    chunks_.fetch_add(1, std::memory_order_relaxed);
    const std::uint64_t queued = ring_.bytesQueued();
    if (queued > ringHighWater_.load(std::memory_order_relaxed)) ringHighWater_.store(queued);
    wakeDecoder();
  }
  readerDone_.store(true, std::memory_order_release);
  std::lock_guard<std::mutex> lock(wakeMutex_);
  wake_.notify_all();
}

void StreamReader::decodeChunk(const ChunkRing::Chunk& chunk) {
  if (options_.recorder)
    options_.recorder->chunk(options_.recorderPort, chunk.hostTime, chunk.data, chunk.size);
  decoder_->feed(chunk.data, chunk.size, chunk.hostTime);
  std::lock_guard<std::mutex> lock(mutex_);
  copyDecoderStats();
  updateRate(chunk.hostTime);
}

void StreamReader::decodeLoop() {
  // Decoding late loses nothing (the ring holds minutes), but a starved decoder delays every
  // sample; just below the reader, so reading still always comes first.
  if (options_.raisePriority && transport_->live()) raiseThreadPriority(kDecoderPriority);
  for (;;) {
    ChunkRing::Chunk chunk;
    if (ring_.front(chunk)) {
      decodeChunk(chunk);
      ring_.pop();
      if (readerWaitingForRoom_.load(std::memory_order_acquire)) {
        std::lock_guard<std::mutex> lock(wakeMutex_);
        wake_.notify_all();
      }
      continue;
    }
    // Empty: done once the reader has finished and everything it read is decoded.
    if (readerDone_.load(std::memory_order_acquire)) {
      if (!ring_.front(chunk)) break;
      continue;
    }
    {
      std::unique_lock<std::mutex> lock(wakeMutex_);
      decoderSleeping_.store(true, std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_seq_cst);
      if (!ring_.front(chunk) && !readerDone_.load(std::memory_order_acquire))
        wake_.wait_for(lock, kDecoderIdle);
      decoderSleeping_.store(false, std::memory_order_relaxed);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    updateRate(hostNow());  // so a silent device's rate falls to 0 instead of staying stale
  }
  if (!disconnectReason_.empty()) finishAfterDisconnect();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    copyDecoderStats();
  }
  running_ = false;
  messageReady_.notify_all();
}

void StreamReader::finishAfterDisconnect() {
  decoder_->finish();  // complete frames still buffered are delivered
  if (options_.recorder)
    options_.recorder->event(options_.recorderPort, vanishedAt_, disconnectReason_);
  std::lock_guard<std::mutex> lock(mutex_);
  copyDecoderStats();
  if (!stopRequested_) {
    stats_.state = StreamState::Vanished;
    stats_.vanishedAt = vanishedAt_;
    stats_.disconnectReason = disconnectReason_;
  }
}

StreamStats StreamReader::stats() const {
  StreamStats s;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    s = stats_;
  }
  s.queueOverflow = samples_.overflowed();
  s.bytes = bytes_.load(std::memory_order_relaxed);
  s.chunks = chunks_.load(std::memory_order_relaxed);
  s.firstDataTime = firstDataTime_.load(std::memory_order_relaxed);
  s.lastDataTime = lastDataTime_.load(std::memory_order_relaxed);
  s.ringHighWater = ringHighWater_.load(std::memory_order_relaxed);
  s.ringFullWaits = ringFullWaits_.load(std::memory_order_relaxed);
  if (options_.recorder)
    if (auto failure = options_.recorder->failure()) s.recordingFailure = *failure;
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
