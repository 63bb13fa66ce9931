// A single-producer single-consumer byte ring of fixed capacity (a power of two), safe
// between one interrupt handler and the main loop without disabling interrupts: the
// producer alone writes head_, the consumer alone writes tail_, both free-running.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace runbot::drivers {

template <std::size_t Capacity>
class ByteRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "capacity: a power of two");
  static_assert(Capacity <= (1u << 30), "indices are 32-bit and free-running");

 public:
  static constexpr std::size_t capacity() { return Capacity; }

  std::size_t size() const {
    return static_cast<std::size_t>(head_.load(std::memory_order_acquire) -
                                    tail_.load(std::memory_order_acquire));
  }
  std::size_t free_space() const { return Capacity - size(); }
  bool empty() const { return size() == 0; }

  // Producer side.
  bool push(std::uint8_t byte) {
    const std::uint32_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) >= Capacity) return false;
    buf_[head & kMask] = byte;
    head_.store(head + 1u, std::memory_order_release);
    return true;
  }
  std::size_t push(const std::uint8_t* data, std::size_t len) {
    const std::uint32_t head = head_.load(std::memory_order_relaxed);
    const std::size_t room = Capacity - static_cast<std::size_t>(head - tail_.load(std::memory_order_acquire));
    const std::size_t n = len < room ? len : room;
    for (std::size_t i = 0; i < n; ++i) buf_[(head + static_cast<std::uint32_t>(i)) & kMask] = data[i];
    head_.store(head + static_cast<std::uint32_t>(n), std::memory_order_release);
    return n;
  }

  // Consumer side.
  bool pop(std::uint8_t& byte) {
    const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == tail) return false;
    byte = buf_[tail & kMask];
    tail_.store(tail + 1u, std::memory_order_release);
    return true;
  }
  std::size_t pop(std::uint8_t* out, std::size_t cap) {
    const std::uint32_t tail = tail_.load(std::memory_order_relaxed);
    const std::size_t avail = static_cast<std::size_t>(head_.load(std::memory_order_acquire) - tail);
    const std::size_t n = cap < avail ? cap : avail;
    for (std::size_t i = 0; i < n; ++i) out[i] = buf_[(tail + static_cast<std::uint32_t>(i)) & kMask];
    tail_.store(tail + static_cast<std::uint32_t>(n), std::memory_order_release);
    return n;
  }

  // Only when neither side runs (initialisation).
  void reset() {
    head_.store(0u, std::memory_order_relaxed);
    tail_.store(0u, std::memory_order_relaxed);
  }

 private:
  static constexpr std::uint32_t kMask = static_cast<std::uint32_t>(Capacity - 1);
  std::uint8_t buf_[Capacity] = {};
  std::atomic<std::uint32_t> head_{0u};
  std::atomic<std::uint32_t> tail_{0u};
};

}  // namespace runbot::drivers
