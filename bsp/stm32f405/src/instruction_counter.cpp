// TIM2 (32-bit, APB1) free-running with PSC = 0 and ARR = 0xFFFFFFFF (RM0090 18.4).
#include "bsp/instruction_counter.hpp"

#include "bsp/mmio.hpp"
#include "bsp/rcc.hpp"

namespace bsp {

namespace {

struct Tim2Regs {  // 0x40000000
  Reg CR1, CR2, SMCR, DIER, SR, EGR, CCMR1, CCMR2, CCER, CNT, PSC, ARR;
};
constexpr std::uintptr_t kTim2 = 0x40000000u;

}  // namespace

void instruction_counter_start() {
  auto& rcc = rcc::regs();
  rcc.APB1ENR = rcc.APB1ENR | rcc::kApb1EnTim2;
  auto& tim = block_at<Tim2Regs>(kTim2);
  tim.CR1 = 0u;
  tim.PSC = 0u;
  tim.ARR = 0xFFFFFFFFu;
  tim.EGR = 1u;   // UG: load PSC now
  tim.CNT = 0u;
  tim.CR1 = 1u;   // CEN
}

std::uint32_t instruction_counter_read() { return block_at<Tim2Regs>(kTim2).CNT; }

}  // namespace bsp
