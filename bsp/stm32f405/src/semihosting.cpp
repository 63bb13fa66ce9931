// ARM semihosting calls (ARM DUI 0471, "Semihosting operations"): r0 = operation,
// r1 = argument block, BKPT 0xAB on M-profile.
#include "bsp/semihosting.hpp"

namespace bsp::semihosting {

namespace {

constexpr unsigned kSysWrite0 = 0x04u;
constexpr unsigned kSysExitExtended = 0x20u;
constexpr unsigned kAdpStoppedApplicationExit = 0x20026u;

unsigned call(unsigned op, const void* arg) {
  register unsigned r0 __asm("r0") = op;
  register const void* r1 __asm("r1") = arg;
  __asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

}  // namespace

void exit(int status) {
  const unsigned block[2] = {kAdpStoppedApplicationExit, static_cast<unsigned>(status)};
  (void)call(kSysExitExtended, block);
  for (;;) {
  }
}

void write0(const char* text) { (void)call(kSysWrite0, text); }

}  // namespace bsp::semihosting
