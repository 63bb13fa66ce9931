// Fault handlers: record what happened (kind, stacked PC/LR, fault status registers) in
// no-init RAM, then reset. The next boot reports it in the banner and in telemetry.
#include <cstdint>

#include "bsp/cortex_m4.hpp"
#include "noinit_area.hpp"

namespace {

// Exception stack frame (ARMv7-M B1.5.6): r0-r3, r12, lr, pc, xpsr.
struct StackFrame {
  std::uint32_t r0, r1, r2, r3, r12, lr, pc, xpsr;
};

}  // namespace

extern "C" __attribute__((used, noreturn)) void runbot_fault_record(const StackFrame* frame,
                                                                    std::uint32_t kind) {
  auto& scb = bsp::cm4::scb();
  auto& area = bsp::detail::noinit_area();
  area.fault.kind = static_cast<bsp::FaultKind>(kind);
  area.fault.pc = frame->pc;
  area.fault.lr = frame->lr;
  area.fault.cfsr = scb.CFSR;
  area.fault.hfsr = scb.HFSR;
  area.fault.bfar = scb.BFAR;
  area.fault.mmfar = scb.MMFAR;
  // Keep the no-init area valid even on a fault during the very first boot.
  area.magic = bsp::detail::kNoInitMagic;
  area.check = ~area.magic ^ area.boot_count;
  bsp::cm4::dsb();
  scb.AIRCR = bsp::cm4::kAircrVectKey | (scb.AIRCR & (7u << 8)) | bsp::cm4::kAircrSysResetReq;
  bsp::cm4::dsb();
  for (;;) {
  }
}

// Each handler picks the stack the faulting code used (EXC_RETURN bit 2) and passes it on.
#define RUNBOT_FAULT_HANDLER(name, kind)                                  \
  extern "C" __attribute__((naked, used)) void name() {                   \
    __asm volatile(                                                       \
        "tst lr, #4\n\t"                                                  \
        "ite eq\n\t"                                                      \
        "mrseq r0, msp\n\t"                                               \
        "mrsne r0, psp\n\t"                                               \
        "mov r1, #" #kind "\n\t"                                          \
        "b runbot_fault_record\n\t");                                     \
  }

RUNBOT_FAULT_HANDLER(HardFault_Handler, 1)
RUNBOT_FAULT_HANDLER(MemManage_Handler, 2)
RUNBOT_FAULT_HANDLER(BusFault_Handler, 3)
RUNBOT_FAULT_HANDLER(UsageFault_Handler, 4)
