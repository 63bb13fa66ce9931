// RAM fake of drivers::Uart for tests and the simulator: the "wire" side injects received
// bytes and takes what the firmware sent, with the same ring sizes and counters.
#pragma once

#include <cstddef>
#include <cstdint>

#include "drivers/byte_ring.hpp"
#include "drivers/uart.hpp"

namespace runbot::drivers::fake {

template <std::size_t RxCapacity = 1024, std::size_t TxCapacity = 2048>
class FakeUart : public Uart {
 public:
  std::size_t write(const std::uint8_t* data, std::size_t len) override {
    const std::size_t n = tx_.push(data, len);
    counters_.tx_refused += static_cast<std::uint32_t>(len - n);
    return n;
  }
  std::size_t read(std::uint8_t* buf, std::size_t capacity) override { return rx_.pop(buf, capacity); }
  std::size_t tx_free() const override { return tx_.free_space(); }
  std::size_t tx_pending() const override { return tx_.size(); }
  std::size_t rx_available() const override { return rx_.size(); }
  UartCounters counters() const override { return counters_; }

  // Wire side: bytes arriving from the host (dropped and counted when the ring is full).
  std::size_t inject_rx(const std::uint8_t* data, std::size_t len) {
    const std::size_t n = rx_.push(data, len);
    counters_.rx_bytes += static_cast<std::uint32_t>(n);
    counters_.rx_ring_dropped += static_cast<std::uint32_t>(len - n);
    return n;
  }
  // Wire side: what the firmware sent, as if transmitted.
  std::size_t take_tx(std::uint8_t* out, std::size_t capacity) {
    const std::size_t n = tx_.pop(out, capacity);
    counters_.tx_bytes += static_cast<std::uint32_t>(n);
    return n;
  }

 private:
  ByteRing<RxCapacity> rx_;
  ByteRing<TxCapacity> tx_;
  UartCounters counters_{};
};

}  // namespace runbot::drivers::fake
