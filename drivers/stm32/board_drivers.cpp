// Board wiring of the drivers (firmware only): clocks, pins, instances at the real
// register addresses, the interrupt handlers (they override bsp's weak vectors by name).
#include "drivers/stm32/board_drivers.hpp"

#include "bsp/board.hpp"
#include "bsp/cortex_m4.hpp"
#include "bsp/irq_priorities.hpp"
#include "bsp/rcc.hpp"
#include "bsp/regs/adc.hpp"
#include "bsp/regs/dma.hpp"
#include "bsp/regs/flash.hpp"
#include "bsp/regs/gpio.hpp"
#include "bsp/regs/iwdg.hpp"
#include "bsp/regs/tim.hpp"
#include "bsp/regs/usart.hpp"
#include "drivers/stm32/adc_stm32.hpp"
#include "drivers/stm32/encoder_stm32.hpp"
#include "drivers/stm32/flash_stm32.hpp"
#include "drivers/stm32/hbridge_stm32.hpp"
#include "drivers/stm32/iwdg_stm32.hpp"
#include "drivers/stm32/uart_stm32.hpp"
#include "drivers/synthetic_gait.hpp"

namespace runbot::drivers::board {

namespace bd = bsp::board;
namespace gp = bsp::gpio;

namespace {

constexpr unsigned kAdcDmaIrq = 56u;  // DMA2_Stream0

stm32::Stm32Uart* g_uart = nullptr;
stm32::Stm32AnalogInputs* g_adc = nullptr;

void enable_clocks() {
  auto& rcc = bsp::rcc::regs();
  rcc.AHB1ENR = rcc.AHB1ENR | bd::kAhb1Enables;
  rcc.APB1ENR = rcc.APB1ENR | bd::kApb1Enables;
  rcc.APB2ENR = rcc.APB2ENR | bd::kApb2Enables;
  (void)rcc.APB2ENR;  // RM0090 7.3: a read-back lets the enable take effect before use
}

void configure_pins() {
  for (const bd::Pin& p : bd::kAdcPin) {
    gp::GpioRegs& g = gp::port(p.port);
    gp::set_pull(g, p.pin, gp::Pull::none);  // external pull-downs define the rail
    gp::set_mode(g, p.pin, gp::Mode::analog);
  }
  for (const bd::Pin& p : bd::kPwmPin) {
    gp::set_speed_high(gp::port(p.port), p.pin);
    gp::set_alternate(gp::port(p.port), p.pin, bd::kPwmAf);
  }
  gp::set_alternate(gp::port(bd::kEncoderAPin.port), bd::kEncoderAPin.pin, bd::kEncoderAf);
  gp::set_alternate(gp::port(bd::kEncoderBPin.port), bd::kEncoderBPin.pin, bd::kEncoderAf);
  gp::set_speed_high(gp::port(bd::kUartTxPin.port), bd::kUartTxPin.pin);
  gp::set_alternate(gp::port(bd::kUartTxPin.port), bd::kUartTxPin.pin, bd::kUartAf);
  gp::set_pull(gp::port(bd::kUartRxPin.port), bd::kUartRxPin.pin, gp::Pull::up);  // idle high
  gp::set_alternate(gp::port(bd::kUartRxPin.port), bd::kUartRxPin.pin, bd::kUartAf);
  gp::set_mode(gp::port(bd::kStatusLedPin.port), bd::kStatusLedPin.pin, gp::Mode::output);
  gp::set_pull(gp::port(bd::kArmButtonPin.port), bd::kArmButtonPin.pin, gp::Pull::up);
  gp::set_mode(gp::port(bd::kArmButtonPin.port), bd::kArmButtonPin.pin, gp::Mode::input);
}

}  // namespace

const char* banner_line(bool emulator) {
  return emulator
             ? "drivers: EMULATOR: ADC = synthetic gait test pattern (2 s cycle), boom = "
               "synthetic 0.4 m/s, parameters in RAM (flash is a stub), UART RX irq / TX polled"
             : "drivers: ADC1+DMA2 8 kHz x8 scan, PWM TIM8 20 kHz, encoder TIM4, UART1 DMA RX "
               "921600, parameters in flash sectors 2-3";
}

BoardDrivers& init(const bsp::BootInfo& boot) {
  const bool emu = boot.emulator;
  enable_clocks();
  configure_pins();

  // H-bridges first, so every motor output is defined-off as early as possible.
  static stm32::Stm32HBridges bridges(bsp::tim::tim8(), gp::port(bd::kDirPort),
                                      gp::port(bd::kBridgeStandbyPin.port));
  const bool pwm_ok = bridges.configure(boot.clocks.tim_apb2_hz);
  bridges.all_off();

  static stm32::Stm32Uart uart(bsp::usart::usart1(), emu ? nullptr : &bsp::dma::dma2(),
                               bd::kUartRxDmaStream, bd::kUartRxDmaChannel);
  uart.configure(boot.clocks.pclk2_hz, bd::kUartBaud,
                 emu ? stm32::Stm32Uart::RxMode::rxne_interrupt : stm32::Stm32Uart::RxMode::dma,
                 emu ? stm32::Stm32Uart::TxMode::polled : stm32::Stm32Uart::TxMode::txe_interrupt);
  g_uart = &uart;
  bsp::cm4::nvic_enable(bsp::usart::kUsart1Irq, bsp::irq_priority::kUart);
  if (!emu) bsp::cm4::nvic_enable(bd::kUartRxDmaIrq, bsp::irq_priority::kUart);

  static stm32::Stm32AnalogInputs adc(bsp::adc::adc1(), bsp::adc::common(), bsp::dma::dma2(),
                                      bsp::tim::tim3());
  static SyntheticGait synthetic_gait;
  bool adc_ok = true;
  AnalogInputs* analog = &synthetic_gait;
  if (!emu) {
    adc_ok = adc.configure(boot.clocks.pclk2_hz, boot.clocks.tim_apb1_hz);
    if (adc_ok) {
      g_adc = &adc;
      bsp::cm4::nvic_enable(kAdcDmaIrq, bsp::irq_priority::kAdcDma);
      adc.start();
    }
    analog = &adc;
  }

  static stm32::Stm32QuadEncoder encoder(bsp::tim::tim4());
  static SyntheticBoomEncoder synthetic_boom;
  QuadEncoder* boom = &synthetic_boom;
  if (!emu) {
    encoder.configure(bd::kEncoderInputFilter);
    boom = &encoder;
  }

  static stm32::Stm32Watchdog watchdog(bsp::iwdg::regs());

  static volatile std::uint32_t* const kSectorMemory[2] = {
      reinterpret_cast<volatile std::uint32_t*>(bsp::flash::sector_address(bd::kParamSectorFirst)),
      reinterpret_cast<volatile std::uint32_t*>(bsp::flash::sector_address(bd::kParamSectorFirst + 1u))};
  static stm32::Stm32Flash flash(bsp::flash::regs(), bd::kParamSectorFirst, kSectorMemory,
                                 bsp::flash::sector_size(bd::kParamSectorFirst) / 4u);
  // Under QEMU only; big enough for the largest record (ParamStore::record_words(kParamMaxPairs)).
  static RamFlash<2, ParamStore::record_words(kParamMaxPairs)> ram_flash;
  static ParamStore store_flash(flash, false);
  static ParamStore store_ram(ram_flash, true);

  static BoardDrivers drivers{uart,     *analog,  *boom, bridges, watchdog,
                              emu ? store_ram : store_flash, emu, adc_ok, pwm_ok};
  return drivers;
}

}  // namespace runbot::drivers::board

extern "C" void USART1_IRQHandler() {
  if (runbot::drivers::board::g_uart != nullptr) runbot::drivers::board::g_uart->on_usart_irq();
}

extern "C" void DMA2_Stream2_IRQHandler() {
  if (runbot::drivers::board::g_uart != nullptr) runbot::drivers::board::g_uart->on_dma_rx_irq();
}

extern "C" void DMA2_Stream0_IRQHandler() {
  if (runbot::drivers::board::g_adc != nullptr) runbot::drivers::board::g_adc->on_dma_irq();
}
