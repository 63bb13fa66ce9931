// drivers::QuadEncoder: the boom's central-axis encoder (section 3.5: the learner's speed
// signal). count() is the quadrature count since start, extended from the 16-bit timer
// counter to 32 bits; EncoderExtender is that extension, portable so it is tested alone.
#pragma once

#include <cstdint>

namespace runbot::drivers {

class QuadEncoder {
 public:
  // Signed count since start (x4 quadrature). Called from one context (the control tick)
  // at least once per 32767 counts of travel, which keeps the 16-bit wrap unambiguous.
  virtual std::int32_t count() = 0;

 protected:
  ~QuadEncoder() = default;
};

// 16-bit hardware counter -> 32-bit count: the signed 16-bit difference to the previous
// reading is the motion since then, whatever wrapped in between (if |motion| < 32768).
class EncoderExtender {
 public:
  void reset(std::uint16_t raw) {
    last_raw_ = raw;
    total_ = 0;
  }
  std::int32_t update(std::uint16_t raw) {
    const auto delta = static_cast<std::int16_t>(static_cast<std::uint16_t>(raw - last_raw_));
    last_raw_ = raw;
    // Unsigned add so a 32-bit wrap after ~2^31 counts is defined, like the 16-bit one.
    total_ = static_cast<std::int32_t>(static_cast<std::uint32_t>(total_) +
                                       static_cast<std::uint32_t>(static_cast<std::int32_t>(delta)));
    return total_;
  }
  std::int32_t total() const { return total_; }

 private:
  std::uint16_t last_raw_ = 0;
  std::int32_t total_ = 0;
};

}  // namespace runbot::drivers
