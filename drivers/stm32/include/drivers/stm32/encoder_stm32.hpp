// drivers::QuadEncoder on TIM4 in encoder mode 3 (both edges of both channels: x4), the
// 16-bit counter extended to 32 bits by drivers::EncoderExtender at each read.
#pragma once

#include <cstdint>

#include "bsp/regs/tim.hpp"
#include "drivers/quad_encoder.hpp"

namespace runbot::drivers::stm32 {

class Stm32QuadEncoder final : public QuadEncoder {
 public:
  explicit Stm32QuadEncoder(bsp::tim::TimRegs& tim) : tim_(tim) {}
  void configure(std::uint32_t input_filter);  // ICxF code 0..15
  std::int32_t count() override { return extender_.update(static_cast<std::uint16_t>(tim_.CNT)); }

 private:
  bsp::tim::TimRegs& tim_;
  EncoderExtender extender_;
};

}  // namespace runbot::drivers::stm32
