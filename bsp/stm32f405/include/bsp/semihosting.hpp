// ARM semihosting (BKPT 0xAB): on-target tests end QEMU with their exit status.
// Only for programs run under a debugger or QEMU with -semihosting-config enable=on: on a
// bare board without a debugger the BKPT faults. The firmware image never calls it.
#pragma once

#include <cstdint>

namespace bsp::semihosting {

[[noreturn]] void exit(int status);   // SYS_EXIT_EXTENDED, ADP_Stopped_ApplicationExit
void write0(const char* text);        // SYS_WRITE0: text to the host's stdout

}  // namespace bsp::semihosting
