// Polled console on USART1 (PA9 TX / PA10 RX, AF7): the boot banner and on-target test
// output. Blocking, bounded per byte; not for the control loop (drivers/ has the
// interrupt-driven UART the serial protocol uses).
#pragma once

#include <cstdint>

#include "bsp/clock.hpp"

namespace bsp {

inline constexpr std::uint32_t kConsoleBaud = 921600u;

void console_init(const ClockTree& clocks, std::uint32_t baud = kConsoleBaud);
void console_write(const char* text);
void console_write_u32(std::uint32_t value);            // decimal
void console_write_i32(std::int32_t value);             // decimal, signed
void console_write_hex32(std::uint32_t value);          // 0x%08x

}  // namespace bsp
