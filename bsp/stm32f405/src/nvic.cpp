// NVIC enable/priority (ARMv7-M B3.4). Priorities use the 4 implemented upper bits.
#include "bsp/cortex_m4.hpp"

namespace bsp::cm4 {

void nvic_enable(unsigned irq, unsigned priority) {
  auto* ipr = reinterpret_cast<volatile std::uint8_t*>(kNvicIpr);
  ipr[irq] = static_cast<std::uint8_t>((priority & 0xFu) << 4);
  auto* iser = reinterpret_cast<volatile std::uint32_t*>(kNvicIser);
  iser[irq / 32u] = 1u << (irq % 32u);
}

void nvic_disable(unsigned irq) {
  auto* icer = reinterpret_cast<volatile std::uint32_t*>(kNvicIcer);
  icer[irq / 32u] = 1u << (irq % 32u);
  dsb();
  isb();
}

void set_systick_priority(unsigned priority) {
  // SHPR3 bits 31:24 hold SysTick's priority.
  auto& scb_regs = scb();
  scb_regs.SHPR[2] = (scb_regs.SHPR[2] & 0x00FFFFFFu) | (((priority & 0xFu) << 4) << 24);
}

}  // namespace bsp::cm4
