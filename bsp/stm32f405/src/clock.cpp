// Clock tree (RM0090 6.3): HSE 8 MHz -> PLL (M 8, N 336, P 2, Q 7) -> SYSCLK 168 MHz,
// AHB /1, APB1 /4 (42 MHz), APB2 /2 (84 MHz), flash 5 wait states. Every ready flag is
// waited for a bounded number of polls; on a timeout the board stays on the HSI and
// says so, because a robot that boots slowly is better than one that hangs.
#include "bsp/clock.hpp"

#include "bsp/rcc.hpp"
#include "bsp/regs/flash.hpp"

namespace bsp {

namespace {

constexpr std::uint32_t kHseHz = 8000000u;
constexpr std::uint32_t kHsiHz = 16000000u;
constexpr std::uint32_t kReadyPolls = 200000u;  // ~10 ms at 16 MHz: HSE starts in ~2 ms

bool wait_for(std::uint32_t mask) {
  auto& rcc = rcc::regs();
  for (std::uint32_t i = 0; i < kReadyPolls; ++i) {
    if ((rcc.CR & mask) == mask) return true;
  }
  return false;
}

ClockTree hsi_tree() {
  ClockTree t;
  t.source = ClockSource::hsi;
  t.sysclk_hz = t.hclk_hz = t.pclk1_hz = t.pclk2_hz = kHsiHz;
  t.tim_apb1_hz = t.tim_apb2_hz = kHsiHz;
  return t;
}

ClockTree pll_tree(ClockSource source) {
  ClockTree t;
  t.source = source;
  t.sysclk_hz = kDesignSysclkHz;
  t.hclk_hz = kDesignSysclkHz;
  t.pclk1_hz = kDesignPclk1Hz;
  t.pclk2_hz = kDesignPclk2Hz;
  t.tim_apb1_hz = kDesignTimApb1Hz;
  t.tim_apb2_hz = kDesignTimApb2Hz;
  return t;
}

}  // namespace

const char* clock_source_name(ClockSource source) {
  switch (source) {
    case ClockSource::hse_pll: return "HSE 8 MHz + PLL, 168 MHz";
    case ClockSource::hsi: return "HSI 16 MHz (HSE/PLL did not start: FALLBACK)";
    case ClockSource::emulated: return "emulated 168 MHz (RCC not modelled)";
  }
  return "?";
}

bool rcc_is_unmodelled() {
  auto& rcc = rcc::regs();
  // On silicon HSION and HSIRDY are 1 out of reset and CFGR/PLLCFGR have non-zero reset
  // values (PLLCFGR 0x24003010); QEMU's netduinoplus2 reads every RCC register as 0.
  return rcc.CR == 0u && rcc.PLLCFGR == 0u && rcc.CFGR == 0u;
}

ClockTree configure_clocks(bool emulator) {
  if (emulator) return pll_tree(ClockSource::emulated);

  auto& rcc = rcc::regs();
  rcc.CR = rcc.CR | rcc::kCrHseOn;
  if (!wait_for(rcc::kCrHseRdy)) {
    rcc.CR = rcc.CR & ~rcc::kCrHseOn;
    return hsi_tree();
  }

  // PLL: VCO in = HSE / M = 1 MHz, VCO = x N = 336 MHz, SYSCLK = VCO / P = 168 MHz,
  // 48 MHz domain = VCO / Q = 48 MHz. PLLSRC = HSE (bit 22).
  constexpr std::uint32_t m = kHseHz / 1000000u, n = 336u, p_bits = 0u /* P = 2 */, q = 7u;
  rcc.PLLCFGR = m | (n << 6) | (p_bits << 16) | (1u << 22) | (q << 24);
  rcc.CR = rcc.CR | rcc::kCrPllOn;
  if (!wait_for(rcc::kCrPllRdy)) {
    rcc.CR = rcc.CR & ~(rcc::kCrPllOn | rcc::kCrHseOn);
    return hsi_tree();
  }

  auto& acr = flash::regs().ACR;
  acr = flash::kAcrLatency5 | flash::kAcrPrften | flash::kAcrIcen | flash::kAcrDcen;

  // HPRE /1 (bits 7:4 = 0), PPRE1 /4 (bits 12:10 = 0b101), PPRE2 /2 (bits 15:13 = 0b100).
  std::uint32_t cfgr = rcc.CFGR;
  cfgr &= ~((0xFu << 4) | (7u << 10) | (7u << 13) | rcc::kCfgrSwMask);
  cfgr |= (5u << 10) | (4u << 13) | rcc::kCfgrSwPll;
  rcc.CFGR = cfgr;
  for (std::uint32_t i = 0; i < kReadyPolls; ++i) {
    if ((rcc.CFGR & rcc::kCfgrSwsMask) == rcc::kCfgrSwsPll) return pll_tree(ClockSource::hse_pll);
  }
  // The switch did not happen: go back to HSI and report it.
  rcc.CFGR = rcc.CFGR & ~rcc::kCfgrSwMask;
  acr = flash::kAcrPrften | flash::kAcrIcen | flash::kAcrDcen;
  return hsi_tree();
}

}  // namespace bsp
