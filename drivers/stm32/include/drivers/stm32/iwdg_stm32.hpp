// drivers::Watchdog on the STM32F405 independent watchdog (IWDG), LSI-clocked.
// The LSI is 32 kHz nominal but 17..47 kHz over parts and temperature (datasheet), so a
// 100 ms setting fires somewhere in 68..188 ms: pick the timeout for the slow end.
#pragma once

#include <cstdint>

#include "bsp/regs/iwdg.hpp"
#include "drivers/watchdog.hpp"

namespace runbot::drivers::stm32 {

struct IwdgDivider {
  std::uint32_t pr = 0;   // prescaler code: divider = 4 << pr
  std::uint32_t rlr = 0;  // reload, 0..4095
  bool ok = false;
};

// Smallest prescaler whose 12-bit reload reaches the timeout (finest resolution).
constexpr IwdgDivider iwdg_divider(std::uint32_t timeout_ms, std::uint32_t lsi_hz) {
  IwdgDivider d;
  if (timeout_ms == 0) return d;
  for (std::uint32_t pr = 0; pr <= bsp::iwdg::kPrMax; ++pr) {
    const std::uint64_t ticks = static_cast<std::uint64_t>(timeout_ms) * lsi_hz / (1000ull * (4ull << pr));
    if (ticks >= 1 && ticks - 1 <= bsp::iwdg::kRlrMax) {
      d.pr = pr;
      d.rlr = static_cast<std::uint32_t>(ticks - 1);
      d.ok = true;
      return d;
    }
  }
  return d;
}

class Stm32Watchdog final : public Watchdog {
 public:
  static constexpr std::uint32_t kUpdateSpin = 100000;  // bound of the PVU/RVU wait

  explicit Stm32Watchdog(bsp::iwdg::IwdgRegs& iwdg) : iwdg_(iwdg) {}
  bool start(std::uint32_t timeout_ms) override;
  void kick() override { iwdg_.KR = bsp::iwdg::kKeyReload; }
  bool running() const override { return running_; }
  const IwdgDivider& divider() const { return divider_; }

 private:
  bsp::iwdg::IwdgRegs& iwdg_;
  IwdgDivider divider_{};
  bool running_ = false;
};

}  // namespace runbot::drivers::stm32
