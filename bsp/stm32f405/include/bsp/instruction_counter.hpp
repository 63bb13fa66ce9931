// TIM2 as a free-running 32-bit counter at the timer clock with PSC = 0. Under
// `qemu-system-arm -icount shift=0` one count is one executed instruction (QEMU does not
// model the DWT cycle counter), which is how bench-tick measures the controller tick.
#pragma once

#include <cstdint>

namespace bsp {

void instruction_counter_start();
std::uint32_t instruction_counter_read();

}  // namespace bsp
