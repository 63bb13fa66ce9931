#include "drivers/stm32/encoder_stm32.hpp"

namespace runbot::drivers::stm32 {

namespace tmr = bsp::tim;

void Stm32QuadEncoder::configure(std::uint32_t input_filter) {
  tim_.CR1 = 0;
  tim_.SMCR = 0;
  const std::uint32_t f = (input_filter & 0xFu) << tmr::kIcFilterShift;
  tim_.CCMR1 = (tmr::kCcsInputTi | f) | ((tmr::kCcsInputTi | f) << 8);  // IC1 <- TI1, IC2 <- TI2
  tim_.CCER = 0;  // both inputs non-inverted; direction sign is the wiring's (A leads B = up)
  tim_.PSC = 0;
  tim_.ARR = 0xFFFFu;
  tim_.SMCR = tmr::kSmcrSmsEncoder3;
  tim_.CNT = 0;
  extender_.reset(0);
  tim_.CR1 = tmr::kCr1Cen;
}

}  // namespace runbot::drivers::stm32
