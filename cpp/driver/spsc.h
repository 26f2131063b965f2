// Lock-free single-producer single-consumer hand-offs between the real-time thread and
// the vision/servo thread: a bounded ring (set-points and events, in order) and a
// latest-value triple buffer (the hand's state). Fixed storage, no allocation, no lock,
// no system call; each side touches only its own index and the shared atomics.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace vgrasp {

/// A bounded queue of N - 1 elements (N a power of two). push() fails when full; pop()
/// fails when empty. One producer thread, one consumer thread.
template <class T, std::size_t N>
class SpscRing {
  static_assert(N >= 2 && (N & (N - 1)) == 0, "SpscRing: N must be a power of two");

 public:
  bool push(const T& v) noexcept {
    const std::size_t h = head_.load(std::memory_order_relaxed);
    const std::size_t next = (h + 1) & (N - 1);
    if (next == tail_.load(std::memory_order_acquire)) return false;
    buf_[h] = v;
    head_.store(next, std::memory_order_release);
    return true;
  }
  bool pop(T& out) noexcept {
    const std::size_t t = tail_.load(std::memory_order_relaxed);
    if (t == head_.load(std::memory_order_acquire)) return false;
    out = buf_[t];
    tail_.store((t + 1) & (N - 1), std::memory_order_release);
    return true;
  }
  bool empty() const noexcept { return tail_.load(std::memory_order_acquire) == head_.load(std::memory_order_acquire); }

 private:
  std::array<T, N> buf_{};
  alignas(64) std::atomic<std::size_t> head_{0};  ///< written by the producer
  alignas(64) std::atomic<std::size_t> tail_{0};  ///< written by the consumer
};

/// The newest value from one writer to one reader: three slots, the writer fills its own
/// and swaps it with the middle one; the reader swaps the middle one for its own when it
/// is marked fresh. Neither side ever waits.
template <class T>
class TripleBuffer {
 public:
  void write(const T& v) noexcept {
    slots_[write_] = v;
    const std::uint8_t prev = middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel);
    write_ = prev & kIndex;
  }
  /// True (and `out` set) when a value newer than the last read was written.
  bool read(T& out) noexcept {
    if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return false;
    const std::uint8_t prev = middle_.exchange(read_, std::memory_order_acq_rel);
    read_ = prev & kIndex;
    out = slots_[read_];
    return true;
  }

 private:
  static constexpr std::uint8_t kFresh = 0x4, kIndex = 0x3;
  std::array<T, 3> slots_{};
  std::uint8_t write_ = 0;  ///< writer's slot
  std::uint8_t read_ = 1;   ///< reader's slot
  alignas(64) std::atomic<std::uint8_t> middle_{2};
};

}  // namespace vgrasp
