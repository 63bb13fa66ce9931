// Interrupt priorities of the whole board, in one place (0 = most urgent, 15 = least).
// The control tick preempts everything; the ADC/DMA completion that feeds it comes next;
// serial traffic can wait a few microseconds.
#pragma once

namespace bsp::irq_priority {

inline constexpr unsigned kControlTick = 0;  // SysTick: the controller ISR
inline constexpr unsigned kAdcDma = 1;       // sensor snapshot complete
inline constexpr unsigned kEncoder = 2;      // boom encoder overflow (if used)
inline constexpr unsigned kUart = 4;         // host link RX/TX
inline constexpr unsigned kBackground = 15;

}  // namespace bsp::irq_priority
