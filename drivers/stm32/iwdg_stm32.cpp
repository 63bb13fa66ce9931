#include "drivers/stm32/iwdg_stm32.hpp"

namespace runbot::drivers::stm32 {

namespace iw = bsp::iwdg;

bool Stm32Watchdog::start(std::uint32_t timeout_ms) {
  const IwdgDivider d = iwdg_divider(timeout_ms, iw::kLsiNominalHz);
  if (!d.ok) return false;
  divider_ = d;
  iwdg_.KR = iw::kKeyStart;   // starts the LSI and the counter (RM0090 21.3.2)
  iwdg_.KR = iw::kKeyUnlock;  // PR and RLR writable
  iwdg_.PR = d.pr;
  iwdg_.RLR = d.rlr;
  // The new values reach the LSI domain a few LSI cycles later; bounded (QEMU: a stub).
  std::uint32_t spin = kUpdateSpin;
  while ((iwdg_.SR & (iw::kSrPvu | iw::kSrRvu)) != 0 && spin != 0) --spin;
  iwdg_.KR = iw::kKeyReload;
  running_ = true;
  return true;
}

}  // namespace runbot::drivers::stm32
