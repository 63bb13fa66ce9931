#include "drivers/fake/power_cut_flash.hpp"

namespace runbot::drivers::fake {

PowerCutFlash::PowerCutFlash() {
  for (auto& s : mem_)
    for (auto& w : s) w = kFlashErased;
}

std::uint32_t PowerCutFlash::next_random() {
  // xorshift32: deterministic tears, so a failing k reproduces.
  rng_ ^= rng_ << 13;
  rng_ ^= rng_ >> 17;
  rng_ ^= rng_ << 5;
  return rng_;
}

void PowerCutFlash::cut_at_step(std::uint32_t k, std::uint32_t seed, TornErase mode) {
  cut_at_ = k;
  steps_ = 0;
  rng_ = seed == 0 ? 0x9E3779B9u : seed;
  torn_erase_ = mode;
  lost_ = false;
}

void PowerCutFlash::power_on() {
  cut_at_ = 0;
  steps_ = 0;
  lost_ = false;
}

bool PowerCutFlash::step_allowed(bool& torn) {
  torn = false;
  if (lost_) return false;
  ++steps_;
  if (cut_at_ != 0 && steps_ == cut_at_) {
    torn = true;
    lost_ = true;
  }
  return true;
}

std::uint32_t PowerCutFlash::read(unsigned sector, std::uint32_t word) const {
  return (sector < kSectors && word < kWords) ? mem_[sector][word] : 0u;
}

FlashStatus PowerCutFlash::erase(unsigned sector) {
  if (sector >= kSectors) return FlashStatus::out_of_range;
  bool torn = false;
  if (!step_allowed(torn)) return FlashStatus::power_lost;
  ++erases_;
  if (!torn) {
    for (auto& w : mem_[sector]) w = kFlashErased;
    return FlashStatus::ok;
  }
  if (torn_erase_ == TornErase::prefix) {
    const std::uint32_t upto = next_random() % kWords;
    for (std::uint32_t w = 0; w < upto; ++w) mem_[sector][w] = kFlashErased;
  } else {
    for (auto& w : mem_[sector]) w = next_random();
  }
  return FlashStatus::power_lost;
}

FlashStatus PowerCutFlash::program(unsigned sector, std::uint32_t word, std::uint32_t value) {
  if (sector >= kSectors || word >= kWords) return FlashStatus::out_of_range;
  if (lost_) return FlashStatus::power_lost;
  if (mem_[sector][word] != kFlashErased) return FlashStatus::not_erased;
  bool torn = false;
  step_allowed(torn);
  if (!torn) {
    mem_[sector][word] = value;
    return FlashStatus::ok;
  }
  // Some of the bits that had to clear are still set (value | r keeps 1s where r has them).
  const std::uint32_t partial = value | (next_random() & ~value);
  mem_[sector][word] &= partial;
  return FlashStatus::power_lost;
}

}  // namespace runbot::drivers::fake
