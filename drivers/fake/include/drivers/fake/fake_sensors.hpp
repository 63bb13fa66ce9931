// RAM fakes of the sensor interfaces: a settable analog snapshot and encoder count.
#pragma once

#include <cstdint>

#include "drivers/analog_inputs.hpp"
#include "drivers/quad_encoder.hpp"

namespace runbot::drivers::fake {

class FakeAnalogInputs : public AnalogInputs {
 public:
  bool snapshot(AnalogSnapshot& out) override {
    if (fail_) return false;
    out = value_;
    out.sequence = ++sequence_;
    return true;
  }
  AnalogSnapshot& value() { return value_; }
  void set_failing(bool fail) { fail_ = fail; }

 private:
  AnalogSnapshot value_{};
  std::uint32_t sequence_ = 0;
  bool fail_ = false;
};

// Models the 16-bit hardware counter: set the raw counter, count() extends it.
class FakeQuadEncoder : public QuadEncoder {
 public:
  std::int32_t count() override { return extender_.update(raw_); }
  void set_raw(std::uint16_t raw) { raw_ = raw; }
  void move(std::int32_t counts) { raw_ = static_cast<std::uint16_t>(raw_ + static_cast<std::uint16_t>(counts)); }

 private:
  std::uint16_t raw_ = 0;
  EncoderExtender extender_;
};

}  // namespace runbot::drivers::fake
