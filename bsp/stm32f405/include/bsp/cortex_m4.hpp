// Cortex-M4 system registers used by the BSP (ARMv7-M Architecture Reference Manual B3).
#pragma once

#include <cstdint>

#include "bsp/mmio.hpp"

namespace bsp::cm4 {

struct SysTickRegs {   // 0xE000E010
  Reg CTRL;
  Reg LOAD;
  Reg VAL;
  Reg CALIB;
};

struct ScbRegs {       // 0xE000ED00
  Reg CPUID, ICSR, VTOR, AIRCR, SCR, CCR;
  Reg SHPR[3];
  Reg SHCSR, CFSR, HFSR, DFSR, MMFAR, BFAR, AFSR;
};

inline constexpr std::uintptr_t kSysTickBase = 0xE000E010u;
inline constexpr std::uintptr_t kScbBase = 0xE000ED00u;
inline constexpr std::uintptr_t kCpacr = 0xE000ED88u;
inline constexpr std::uintptr_t kNvicIser = 0xE000E100u;
inline constexpr std::uintptr_t kNvicIcer = 0xE000E180u;
inline constexpr std::uintptr_t kNvicIpr = 0xE000E400u;

inline SysTickRegs& systick() { return block_at<SysTickRegs>(kSysTickBase); }
inline ScbRegs& scb() { return block_at<ScbRegs>(kScbBase); }

inline constexpr std::uint32_t kAircrVectKey = 0x05FAu << 16;
inline constexpr std::uint32_t kAircrSysResetReq = 1u << 2;

// Priorities: 4 bits implemented on the STM32F4 (values 0..15, lower = more urgent).
void nvic_enable(unsigned irq, unsigned priority);
void nvic_disable(unsigned irq);
void set_systick_priority(unsigned priority);

inline void disable_irq() { __asm volatile("cpsid i" ::: "memory"); }
inline void enable_irq() { __asm volatile("cpsie i" ::: "memory"); }
inline void dsb() { __asm volatile("dsb" ::: "memory"); }
inline void isb() { __asm volatile("isb" ::: "memory"); }
inline void wfi() { __asm volatile("wfi"); }

}  // namespace bsp::cm4
