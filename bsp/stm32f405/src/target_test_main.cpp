// main() of every on-target test program: boot the board, run the test, print a verdict
// on the console and end QEMU with the test's status through semihosting.
#include "bsp/boot.hpp"
#include "bsp/console.hpp"
#include "bsp/semihosting.hpp"
#include "bsp/target_test.hpp"

namespace bsp {
namespace {
BootInfo g_boot;  // written once, before target_test_main() runs
}
const BootInfo& target_test_boot() { return g_boot; }
}  // namespace bsp

int main() {
  bsp::g_boot = bsp::init();
  bsp::console_init(bsp::g_boot.clocks);
  const int status = target_test_main();
  bsp::console_write(status == 0 ? "TARGET TEST PASS\n" : "TARGET TEST FAIL\n");
  bsp::semihosting::exit(status);
}
