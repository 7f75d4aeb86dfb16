#include "device/stream/chunk_ring.h"

#include <algorithm>
#include <stdexcept>

namespace magcal::device {

ChunkRing::ChunkRing(std::size_t byteCapacity, std::size_t maxChunks)
    : buffer_(byteCapacity), descriptors_(maxChunks) {
  if (byteCapacity == 0 || maxChunks == 0)
    throw std::invalid_argument("ChunkRing: capacity and chunk count must be positive");
}

ChunkRing::Span ChunkRing::writable(std::size_t minSize) {
  const std::uint64_t capacity = buffer_.size();
  minSize = std::max<std::size_t>(1, std::min<std::size_t>(minSize, buffer_.size()));
  if (head_.load(std::memory_order_relaxed) - tail_.load(std::memory_order_acquire) >=
      descriptors_.size())
    return {};
  const std::uint64_t freedTo = readPos_.load(std::memory_order_acquire);
  std::uint64_t used = writePos_ - freedTo;
  std::uint64_t offset = writePos_ % capacity;
  if (capacity - offset < minSize) {  // not enough before the end: skip to the start
    if (used + (capacity - offset) + minSize > capacity) return {};
    writePos_ += capacity - offset;
    used = writePos_ - freedTo;
    offset = 0;
  }
  const std::uint64_t room = std::min(capacity - offset, capacity - used);
  if (room < minSize) return {};
  return {buffer_.data() + offset, static_cast<std::size_t>(room)};
}

void ChunkRing::commit(std::size_t size, double hostTime) {
  const std::uint64_t head = head_.load(std::memory_order_relaxed);
  descriptors_[head % descriptors_.size()] = {writePos_, size, hostTime};
  writePos_ += size;
  queued_.fetch_add(size, std::memory_order_relaxed);
  head_.store(head + 1, std::memory_order_release);
}

bool ChunkRing::front(Chunk& chunk) const {
  const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  if (tail == head_.load(std::memory_order_acquire)) return false;
  const Descriptor& d = descriptors_[tail % descriptors_.size()];
  chunk = {buffer_.data() + d.start % buffer_.size(), d.size, d.hostTime};
  return true;
}

void ChunkRing::pop() {
  const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
  const Descriptor& d = descriptors_[tail % descriptors_.size()];
  queued_.fetch_sub(d.size, std::memory_order_relaxed);
  readPos_.store(d.start + d.size, std::memory_order_release);
  tail_.store(tail + 1, std::memory_order_release);
}

}  // namespace magcal::device
