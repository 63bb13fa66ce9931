// The control tick: SysTick at a fixed rate calls one handler in interrupt context.
// SysTick rather than TIM2..5 because QEMU fires its interrupt reliably and the timers'
// update interrupts it does not. Overruns (a tick still pending when the handler returns)
// are counted, never silent.
#pragma once

#include <cstdint>

#include "bsp/clock.hpp"

namespace bsp {

using TickHandler = void (*)(void* context);

// Returns false (and starts nothing) if the rate cannot be made from the clock.
bool start_control_tick(const ClockTree& clocks, std::uint32_t rate_hz, TickHandler handler,
                        void* context);
void stop_control_tick();

std::uint32_t control_tick_count();     // handler invocations since start
std::uint32_t control_tick_overruns();  // ticks that found the previous one still pending

}  // namespace bsp
