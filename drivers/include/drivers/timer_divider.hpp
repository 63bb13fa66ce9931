// Prescaler and auto-reload for a timer update rate: rate = clock / ((PSC+1) * (ARR+1)).
// The smallest prescaler that fits the counter keeps the finest PWM resolution.
#pragma once

#include <cstdint>

namespace runbot::drivers {

struct TimerDivider {
  std::uint32_t psc = 0;
  std::uint32_t arr = 0;
  bool ok = false;
  // Achieved rate in millihertz (to see rounding in tests and the docs).
  std::uint64_t rate_mhz = 0;
};

constexpr TimerDivider timer_divider(std::uint32_t timer_clock_hz, std::uint32_t rate_hz,
                                     std::uint32_t arr_max) {
  TimerDivider d;
  if (rate_hz == 0 || timer_clock_hz < rate_hz) return d;
  const std::uint64_t total = (static_cast<std::uint64_t>(timer_clock_hz) + rate_hz / 2) / rate_hz;
  const std::uint64_t psc = (total - 1) / (static_cast<std::uint64_t>(arr_max) + 1);
  if (psc > 0xFFFFu) return d;
  const std::uint64_t arr = (total + (psc + 1) / 2) / (psc + 1) - 1;
  d.psc = static_cast<std::uint32_t>(psc);
  d.arr = static_cast<std::uint32_t>(arr > arr_max ? arr_max : arr);
  d.ok = true;
  d.rate_mhz = static_cast<std::uint64_t>(timer_clock_hz) * 1000u / ((psc + 1) * (d.arr + 1u));
  return d;
}

}  // namespace runbot::drivers
