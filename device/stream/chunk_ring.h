#pragma once
// Single-producer single-consumer ring of byte chunks with their host time stamps: the reader
// thread reads straight into it and the decode thread takes chunks out, so reading never waits
// on decoding, recording or a consumer (no lock, no allocation on either side). Each chunk is
// contiguous: when too little room is left before the end of the buffer, the producer skips to
// the start (the skipped bytes are freed with the next chunk taken).
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace magcal::device {

class ChunkRing {
 public:
  /// byteCapacity: the buffer; maxChunks: how many chunks may wait (both > 0).
  ChunkRing(std::size_t byteCapacity, std::size_t maxChunks);
  ChunkRing(const ChunkRing&) = delete;
  ChunkRing& operator=(const ChunkRing&) = delete;

  struct Span {
    std::uint8_t* data = nullptr;
    std::size_t size = 0;  ///< 0: the ring is full
  };
  struct Chunk {
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
    double hostTime = 0.0;
  };

  // Producer side (one thread).
  /// Contiguous free space of at least `minSize` bytes (up to all that is free), or size 0.
  [[nodiscard]] Span writable(std::size_t minSize);
  /// Publishes the first `size` bytes of the last writable() span as one chunk.
  void commit(std::size_t size, double hostTime);

  // Consumer side (one thread).
  /// The oldest chunk, valid until pop(); false when empty.
  [[nodiscard]] bool front(Chunk& chunk) const;
  void pop();

  /// Bytes in chunks waiting to be taken; any thread.
  [[nodiscard]] std::size_t bytesQueued() const { return queued_.load(std::memory_order_relaxed); }
  [[nodiscard]] std::size_t byteCapacity() const { return buffer_.size(); }

 private:
  struct Descriptor {
    std::uint64_t start = 0;  ///< logical position (grows forever; modulo the capacity)
    std::size_t size = 0;
    double hostTime = 0.0;
  };
  std::vector<std::uint8_t> buffer_;
  std::vector<Descriptor> descriptors_;
  std::uint64_t writePos_ = 0;             // producer only
  std::atomic<std::uint64_t> head_{0};     // chunks published (producer writes)
  std::atomic<std::uint64_t> tail_{0};     // chunks taken (consumer writes)
  std::atomic<std::uint64_t> readPos_{0};  // bytes freed up to (consumer writes)
  std::atomic<std::size_t> queued_{0};
};

}  // namespace magcal::device
