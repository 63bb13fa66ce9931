#include "drivers/stm32/flash_stm32.hpp"

namespace runbot::drivers::stm32 {

namespace fl = bsp::flash;

Stm32Flash::Stm32Flash(fl::FlashRegs& regs, unsigned first_sector,
                       volatile std::uint32_t* const (&memory)[kSectors], std::uint32_t sector_words,
                       std::uint32_t erase_spin, std::uint32_t program_spin)
    : regs_(regs),
      first_sector_(first_sector),
      memory_{memory[0], memory[1]},
      words_(sector_words),
      erase_spin_(erase_spin),
      program_spin_(program_spin) {}

std::uint32_t Stm32Flash::read(unsigned sector, std::uint32_t word) const {
  if (sector >= kSectors || word >= words_) return 0u;
  return memory_[sector][word];
}

void Stm32Flash::unlock() {
  if (regs_.CR & fl::kCrLock) {
    regs_.KEYR = fl::kKey1;
    regs_.KEYR = fl::kKey2;
  }
}

void Stm32Flash::lock() { regs_.CR = fl::kCrLock; }

FlashStatus Stm32Flash::wait_idle(std::uint32_t spin) {
  while ((regs_.SR & fl::kSrBsy) != 0) {
    if (spin-- == 0) return FlashStatus::timeout;
  }
  return (regs_.SR & fl::kSrErrors) != 0 ? FlashStatus::hardware_error : FlashStatus::ok;
}

void Stm32Flash::reset_data_cache() {
  // RM0090 3.5.2: the data cache may hold words of the erased sector; reset it (only
  // while it is disabled), then enable it again if it was on.
  const std::uint32_t acr = regs_.ACR;
  if ((acr & fl::kAcrDcen) == 0) return;
  regs_.ACR = acr & ~fl::kAcrDcen;
  regs_.ACR = (acr & ~fl::kAcrDcen) | fl::kAcrDcrst;
  regs_.ACR = acr & ~fl::kAcrDcrst;
}

FlashStatus Stm32Flash::erase(unsigned sector) {
  if (sector >= kSectors) return FlashStatus::out_of_range;
  FlashStatus st = wait_idle(program_spin_);
  if (st == FlashStatus::timeout) return st;
  if (regs_.SR & fl::kSrErrors) regs_.SR = fl::kSrErrors;  // stale flags: write 1 to clear
  unlock();
  const std::uint32_t snb = ((first_sector_ + sector) << fl::kCrSnbShift) & fl::kCrSnbMask;
  regs_.CR = fl::kCrPsizeX32 | fl::kCrSer | snb;
  regs_.CR = fl::kCrPsizeX32 | fl::kCrSer | snb | fl::kCrStrt;
  st = wait_idle(erase_spin_);
  lock();
  reset_data_cache();
  if (st != FlashStatus::ok) return st;
  for (std::uint32_t w = 0; w < words_; ++w) {
    if (memory_[sector][w] != kFlashErased) return FlashStatus::verify_failed;
  }
  return FlashStatus::ok;
}

FlashStatus Stm32Flash::program(unsigned sector, std::uint32_t word, std::uint32_t value) {
  if (sector >= kSectors || word >= words_) return FlashStatus::out_of_range;
  if (memory_[sector][word] != kFlashErased) return FlashStatus::not_erased;
  FlashStatus st = wait_idle(program_spin_);
  if (st == FlashStatus::timeout) return st;
  if (regs_.SR & fl::kSrErrors) regs_.SR = fl::kSrErrors;
  unlock();
  regs_.CR = fl::kCrPsizeX32 | fl::kCrPg;
  memory_[sector][word] = value;  // the write itself starts the programming
  st = wait_idle(program_spin_);
  lock();
  if (st != FlashStatus::ok) return st;
  return memory_[sector][word] == value ? FlashStatus::ok : FlashStatus::verify_failed;
}

}  // namespace runbot::drivers::stm32
