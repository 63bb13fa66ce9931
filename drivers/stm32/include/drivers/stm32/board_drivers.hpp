// The drivers of the RunBot board, wired to the STM32F405's peripherals as bsp/board.hpp
// says (firmware build only). Under QEMU the parts the emulator does not model are
// replaced, and banner_line() says so:
//   ADC + DMA -> drivers::SyntheticGait (documented test pattern, docs/board.md)
//   boom encoder -> drivers::SyntheticBoomEncoder (QEMU's TIM4 counts the clock)
//   flash -> a RAM flash (the store works, LoadReport::ram_backed, lost at exit)
//   UART -> RXNE interrupt receive, polled transmit (no DMA, no TXE interrupt in QEMU 7.2)
#pragma once

#include "bsp/boot.hpp"
#include "drivers/analog_inputs.hpp"
#include "drivers/hbridge.hpp"
#include "drivers/param_store.hpp"
#include "drivers/quad_encoder.hpp"
#include "drivers/uart.hpp"
#include "drivers/watchdog.hpp"

namespace runbot::drivers::board {

struct BoardDrivers {
  Uart& uart;
  AnalogInputs& analog;
  QuadEncoder& encoder;
  HBridges& bridges;   // configured, all off (standby) until enable()
  Watchdog& watchdog;  // not started: the app starts it when its main loop runs
  ParamStore& params;  // not loaded: the app loads it into its ParamSet
  bool emulator;
  bool adc_ok;   // false: ADC trigger rate impossible from this clock (ADC not running)
  bool pwm_ok;   // false: PWM rate impossible from this clock (bridges stay off)
};

// Once, after bsp::init() and before the control tick starts. Enables the peripheral
// clocks, configures pins and peripherals, enables the drivers' interrupts. The polled
// console (bsp/console.hpp) must not be used after this: USART1 belongs to drivers::Uart.
BoardDrivers& init(const bsp::BootInfo& boot);

// One line for the boot banner: which drivers are real and which are emulator stand-ins.
const char* banner_line(bool emulator);

}  // namespace runbot::drivers::board
