// A flash fake that loses power in the middle of the k-th erase/program step (issue 5
// tests): the torn step leaves what a real NOR array can hold after an interrupted
// operation, and every later step fails as if the board were dead, until power_on().
//   torn program: only some of the bits that should clear have cleared
//   torn erase:   a prefix of the sector erased, the rest as it was (TornErase::prefix),
//                 or every word random (TornErase::garbage)
#pragma once

#include <cstdint>

#include "drivers/flash.hpp"

namespace runbot::drivers::fake {

class PowerCutFlash : public Flash {
 public:
  static constexpr unsigned kSectors = 2;
  static constexpr std::uint32_t kWords = 4096;  // 16 KiB, like STM32F405 sectors 2 and 3

  enum class TornErase : std::uint8_t { prefix, garbage };

  unsigned sector_count() const override { return kSectors; }
  std::uint32_t sector_words() const override { return kWords; }
  std::uint32_t read(unsigned sector, std::uint32_t word) const override;
  FlashStatus erase(unsigned sector) override;
  FlashStatus program(unsigned sector, std::uint32_t word, std::uint32_t value) override;

  // The k-th step from now (1-based) is torn, every later one fails. k = 0: no cut.
  void cut_at_step(std::uint32_t k, std::uint32_t seed, TornErase mode = TornErase::prefix);
  void power_on();  // the next boot: everything works again, flash keeps its contents
  bool power_lost() const { return lost_; }
  std::uint32_t steps() const { return steps_; }  // steps attempted since the last cut_at_step/power_on
  std::uint32_t erases() const { return erases_; }
  std::uint32_t& cell(unsigned sector, std::uint32_t word) { return mem_[sector][word]; }

 private:
  bool step_allowed(bool& torn);
  std::uint32_t next_random();

  std::uint32_t mem_[kSectors][kWords] = {};
  std::uint32_t cut_at_ = 0;
  std::uint32_t steps_ = 0;
  std::uint32_t erases_ = 0;
  std::uint32_t rng_ = 1;
  TornErase torn_erase_ = TornErase::prefix;
  bool lost_ = false;

 public:
  PowerCutFlash();
};

}  // namespace runbot::drivers::fake
