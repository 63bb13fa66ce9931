// TIM2 (32-bit, APB1) free-running with PSC = 0 and ARR = 0xFFFFFFFF (RM0090 18.4).
#include "bsp/instruction_counter.hpp"

#include "bsp/rcc.hpp"
#include "bsp/regs/tim.hpp"

namespace bsp {

void instruction_counter_start() {
  auto& rcc = rcc::regs();
  rcc.APB1ENR = rcc.APB1ENR | rcc::kApb1EnTim2;
  auto& t = tim::tim2();
  t.CR1 = 0u;
  t.PSC = 0u;
  t.ARR = 0xFFFFFFFFu;
  t.EGR = tim::kEgrUg;  // load PSC now
  t.CNT = 0u;
  t.CR1 = tim::kCr1Cen;
}

std::uint32_t instruction_counter_read() { return tim::tim2().CNT; }

}  // namespace bsp
