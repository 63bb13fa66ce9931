// IWDG prescaler/reload, and the STM32 flash sequence against fake registers and a RAM
// "array" (including what QEMU's stub controller looks like: writes that do nothing).
#include <cstdint>

#include "check.hpp"
#include "drivers/stm32/flash_stm32.hpp"
#include "drivers/stm32/iwdg_stm32.hpp"

using namespace runbot::drivers;
namespace iw = bsp::iwdg;
namespace fl = bsp::flash;

TEST_CASE("iwdg: prescaler and reload for the timeout at the nominal 32 kHz LSI") {
  auto d = stm32::iwdg_divider(100, 32000);
  CHECK(d.ok);
  CHECK_EQ(d.pr, 0u);   // /4: 8 kHz
  CHECK_EQ(d.rlr, 799u);
  d = stm32::iwdg_divider(1000, 32000);
  CHECK_EQ(d.pr, 1u);   // /8: 4 kHz, 4000 ticks
  CHECK_EQ(d.rlr, 3999u);
  d = stm32::iwdg_divider(32000, 32000);
  CHECK_EQ(d.pr, 6u);   // /256: 125 Hz
  CHECK_EQ(d.rlr, 3999u);
  CHECK(!stm32::iwdg_divider(40000, 32000).ok);  // beyond 4096 x 256 / 32 kHz
  CHECK(!stm32::iwdg_divider(0, 32000).ok);
}

TEST_CASE("iwdg: start programs PR/RLR and reloads; kick reloads; never hangs") {
  iw::IwdgRegs r{};
  stm32::Stm32Watchdog w(r);
  CHECK(!w.running());
  REQUIRE(w.start(100));
  CHECK(w.running());
  CHECK_EQ(r.PR, 0u);
  CHECK_EQ(r.RLR, 799u);
  CHECK_EQ(r.KR, iw::kKeyReload);
  r.KR = 0;
  w.kick();
  CHECK_EQ(r.KR, iw::kKeyReload);
  iw::IwdgRegs stuck{};
  stuck.SR = iw::kSrPvu | iw::kSrRvu;  // update never completes: bounded wait
  stm32::Stm32Watchdog w2(stuck);
  CHECK(w2.start(250));
  CHECK(!w2.start(0));
}

namespace {
struct FlashRig {
  fl::FlashRegs regs{};
  volatile std::uint32_t mem0[64];
  volatile std::uint32_t mem1[64];
  volatile std::uint32_t* const mem[2] = {mem0, mem1};
  stm32::Stm32Flash flash{regs, 2, mem, 64, 1000, 1000};
  FlashRig() {
    for (auto& w : mem0) w = 0xFFFFFFFFu;
    for (auto& w : mem1) w = 0xFFFFFFFFu;
    regs.CR = fl::kCrLock;  // reset state
  }
};
}  // namespace

TEST_CASE("flash: program unlocks, writes the word, relocks, reads back") {
  FlashRig r;
  CHECK(r.flash.program(1, 5, 0x12345678u) == FlashStatus::ok);
  CHECK_EQ(r.mem1[5], 0x12345678u);
  CHECK_EQ(r.regs.KEYR, fl::kKey2);  // second key written last
  CHECK_EQ(r.regs.CR, fl::kCrLock);  // locked again after the operation
  CHECK(r.flash.read(1, 5) == 0x12345678u);
  CHECK(r.flash.program(1, 5, 0u) == FlashStatus::not_erased);
  CHECK(r.flash.program(2, 0, 0u) == FlashStatus::out_of_range);
  CHECK(r.flash.program(0, 64, 0u) == FlashStatus::out_of_range);
}

TEST_CASE("flash: erase verifies; a stub controller (QEMU) is caught by the read-back") {
  FlashRig r;
  CHECK(r.flash.erase(0) == FlashStatus::ok);  // already erased: verify passes
  r.mem0[10] = 0;  // the fake never erases, like QEMU's stub
  CHECK(r.flash.erase(0) == FlashStatus::verify_failed);
  CHECK_EQ(r.regs.CR, fl::kCrLock);
}

TEST_CASE("flash: data cache reset around an erase when it was enabled") {
  FlashRig r;
  r.regs.ACR = fl::kAcrDcen | 5u;  // caches on, 5 wait states
  CHECK(r.flash.erase(1) == FlashStatus::ok);
  CHECK_EQ(r.regs.ACR, fl::kAcrDcen | 5u);  // back as it was, reset bit released
}

TEST_CASE("flash: busy forever times out, error flags report hardware_error") {
  FlashRig r;
  r.regs.SR = fl::kSrBsy;
  CHECK(r.flash.program(0, 0, 1u) == FlashStatus::timeout);
  CHECK(r.flash.erase(0) == FlashStatus::timeout);
  FlashRig e;
  e.regs.SR = fl::kSrPgserr;  // a fake SR keeps what is written: the error stays visible
  CHECK(e.flash.program(0, 0, 1u) == FlashStatus::hardware_error);
}
