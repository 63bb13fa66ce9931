// Boom encoder: 16-bit wrap-around of the timer counter, TIM4 encoder mode, walking speed.
#include <cstdint>
#include <cstdlib>

#include "check.hpp"
#include "drivers/quad_encoder.hpp"
#include "drivers/stm32/encoder_stm32.hpp"

using namespace runbot::drivers;
namespace tmr = bsp::tim;

TEST_CASE("encoder: the 16-bit counter wraps both ways without losing counts") {
  EncoderExtender e;
  e.reset(65530);
  CHECK_EQ(e.update(4), 10);        // forward through 65535 -> 0
  CHECK_EQ(e.update(65534), 4);     // back through 0: -6
  CHECK_EQ(e.update(static_cast<std::uint16_t>((65534 + 32767) % 65536)), 4 + 32767);  // largest legal step
}

TEST_CASE("encoder: random walk of the raw counter matches a 64-bit reference") {
  EncoderExtender e;
  e.reset(0);
  std::uint16_t raw = 0;
  std::int64_t reference = 0;
  std::uint32_t rng = 12345;
  for (int i = 0; i < 200000; ++i) {
    rng = rng * 1664525u + 1013904223u;
    const std::int32_t step = static_cast<std::int32_t>(rng >> 16) % 30001 - 15000;
    reference += step;
    raw = static_cast<std::uint16_t>(raw + static_cast<std::uint16_t>(step));
    e.update(raw);
  }
  CHECK_EQ(static_cast<std::int64_t>(e.total()), reference);
}

TEST_CASE("encoder: TIM4 in encoder mode 3, full 16-bit range, counting read through") {
  tmr::TimRegs t{};
  stm32::Stm32QuadEncoder enc(t);
  enc.configure(6);
  CHECK_EQ(t.SMCR, 3u);
  CHECK_EQ(t.ARR, 0xFFFFu);
  CHECK_EQ(t.CCMR1, 0x6161u);  // CC1S = CC2S = 01 (TI1, TI2), filter 6
  CHECK_EQ(t.CCER, 0u);
  CHECK((t.CR1 & tmr::kCr1Cen) != 0);
  t.CNT = 65000;
  CHECK_EQ(enc.count(), 65000 - 65536);  // read as -536: the counter went backwards from 0
  t.CNT = 200;
  CHECK_EQ(enc.count(), 200);
}
