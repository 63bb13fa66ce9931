// drivers::Flash on the STM32F405's own flash, for the parameter store's sectors
// (bsp::board::kParamSectorFirst.., reserved by the linker script). 32-bit programming
// (PSIZE x32, 2.7..3.6 V supply), every busy wait bounded, the data cache reset after an
// erase so reads see the erased array, every written word read back.
// While it erases (~0.25..0.5 s per 16 KiB sector) the CPU stalls on any flash fetch: the
// parameter store refuses to call this while the motors are armed.
// Under QEMU the controller is a stub (writes ignored): the read-back fails
// (verify_failed) and the firmware uses a RamFlash there instead (board init).
#pragma once

#include <cstdint>

#include "bsp/regs/flash.hpp"
#include "drivers/flash.hpp"

namespace runbot::drivers::stm32 {

class Stm32Flash final : public Flash {
 public:
  static constexpr unsigned kSectors = 2;
  static constexpr std::uint32_t kEraseSpin = 40000000u;   // > 2 s of polling at 168 MHz
  static constexpr std::uint32_t kProgramSpin = 100000u;   // a word takes ~16 us

  // first_sector: the hardware sector number of store sector 0; memory: the memory-mapped
  // start of each sector (the real flash on the part, RAM arrays in tests).
  Stm32Flash(bsp::flash::FlashRegs& regs, unsigned first_sector,
             volatile std::uint32_t* const (&memory)[kSectors], std::uint32_t sector_words,
             std::uint32_t erase_spin = kEraseSpin, std::uint32_t program_spin = kProgramSpin);

  unsigned sector_count() const override { return kSectors; }
  std::uint32_t sector_words() const override { return words_; }
  std::uint32_t read(unsigned sector, std::uint32_t word) const override;
  FlashStatus erase(unsigned sector) override;
  FlashStatus program(unsigned sector, std::uint32_t word, std::uint32_t value) override;

 private:
  void unlock();
  void lock();
  FlashStatus wait_idle(std::uint32_t spin);
  void reset_data_cache();

  bsp::flash::FlashRegs& regs_;
  unsigned first_sector_;
  volatile std::uint32_t* memory_[kSectors];
  std::uint32_t words_;
  std::uint32_t erase_spin_;
  std::uint32_t program_spin_;
};

}  // namespace runbot::drivers::stm32
