// drivers::Flash: the sectors that hold the parameter store, word-addressed (32 bits).
// NOR-flash rules, which the STM32 part and every fake follow: erase sets a whole sector
// to 0xFFFFFFFF; programming clears bits of one erased word; nothing else changes flash.
#pragma once

#include <cstdint>

namespace runbot::drivers {

inline constexpr std::uint32_t kFlashErased = 0xFFFFFFFFu;

enum class FlashStatus : std::uint8_t {
  ok = 0,
  out_of_range = 1,    // no such sector or word
  not_erased = 2,      // programming a word that is not 0xFFFFFFFF (refused)
  timeout = 3,         // the controller stayed busy past the bound
  hardware_error = 4,  // the controller flagged a programming/erase error
  verify_failed = 5,   // read-back differs (e.g. QEMU's stub controller ignores writes)
  power_lost = 6,      // test fakes only: the simulated power cut
};

const char* flash_status_name(FlashStatus s);

class Flash {
 public:
  virtual unsigned sector_count() const = 0;
  virtual std::uint32_t sector_words() const = 0;  // every store sector has this size
  virtual std::uint32_t read(unsigned sector, std::uint32_t word) const = 0;
  virtual FlashStatus erase(unsigned sector) = 0;
  virtual FlashStatus program(unsigned sector, std::uint32_t word, std::uint32_t value) = 0;

 protected:
  ~Flash() = default;
};

// RAM that behaves like flash: the store's backing under QEMU (whose flash controller is
// a stub) and the base of the test fakes. Static storage inside the object, no heap.
template <unsigned Sectors, std::uint32_t Words>
class RamFlash : public Flash {
 public:
  RamFlash() {
    for (auto& s : cells_)
      for (auto& w : s) w = kFlashErased;
  }
  unsigned sector_count() const override { return Sectors; }
  std::uint32_t sector_words() const override { return Words; }
  std::uint32_t read(unsigned sector, std::uint32_t word) const override {
    return (sector < Sectors && word < Words) ? cells_[sector][word] : 0u;
  }
  FlashStatus erase(unsigned sector) override {
    if (sector >= Sectors) return FlashStatus::out_of_range;
    for (auto& w : cells_[sector]) w = kFlashErased;
    return FlashStatus::ok;
  }
  FlashStatus program(unsigned sector, std::uint32_t word, std::uint32_t value) override {
    if (sector >= Sectors || word >= Words) return FlashStatus::out_of_range;
    if (cells_[sector][word] != kFlashErased) return FlashStatus::not_erased;
    cells_[sector][word] = value;
    return FlashStatus::ok;
  }
  // Direct access for tests (flip a bit, tear a word).
  std::uint32_t& cell(unsigned sector, std::uint32_t word) { return cells_[sector][word]; }

 private:
  std::uint32_t cells_[Sectors][Words];
};

}  // namespace runbot::drivers
