// For on-target test programs: the runtime's main() has already called bsp::init() and
// bsp::console_init(); a test reads what boot found here instead of booting twice.
#pragma once

#include "bsp/boot.hpp"

extern "C" int target_test_main();  // defined by each test program: 0 = pass

namespace bsp {
const BootInfo& target_test_boot();
}
