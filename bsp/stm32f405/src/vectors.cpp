// Vector table of the STM32F405 (RM0090 table 61): 16 system exceptions + 82 interrupts.
// Every handler is a weak alias of Default_Handler, so a driver defines one by name
// (e.g. extern "C" void USART1_IRQHandler()) and nothing else changes.
#include <cstdint>

extern "C" {
extern std::uint32_t _stack_top;
void Reset_Handler();
void Default_Handler();

#define RUNBOT_WEAK_HANDLER(name) void name() __attribute__((weak, alias("Default_Handler")));
#define RUNBOT_HANDLERS(X)                                                               \
  X(NMI_Handler) X(HardFault_Handler) X(MemManage_Handler) X(BusFault_Handler)           \
  X(UsageFault_Handler) X(SVC_Handler) X(DebugMon_Handler) X(PendSV_Handler)             \
  X(SysTick_Handler)                                                                     \
  X(WWDG_IRQHandler) X(PVD_IRQHandler) X(TAMP_STAMP_IRQHandler) X(RTC_WKUP_IRQHandler)   \
  X(FLASH_IRQHandler) X(RCC_IRQHandler) X(EXTI0_IRQHandler) X(EXTI1_IRQHandler)          \
  X(EXTI2_IRQHandler) X(EXTI3_IRQHandler) X(EXTI4_IRQHandler)                            \
  X(DMA1_Stream0_IRQHandler) X(DMA1_Stream1_IRQHandler) X(DMA1_Stream2_IRQHandler)       \
  X(DMA1_Stream3_IRQHandler) X(DMA1_Stream4_IRQHandler) X(DMA1_Stream5_IRQHandler)       \
  X(DMA1_Stream6_IRQHandler) X(ADC_IRQHandler) X(CAN1_TX_IRQHandler)                     \
  X(CAN1_RX0_IRQHandler) X(CAN1_RX1_IRQHandler) X(CAN1_SCE_IRQHandler)                   \
  X(EXTI9_5_IRQHandler) X(TIM1_BRK_TIM9_IRQHandler) X(TIM1_UP_TIM10_IRQHandler)          \
  X(TIM1_TRG_COM_TIM11_IRQHandler) X(TIM1_CC_IRQHandler) X(TIM2_IRQHandler)              \
  X(TIM3_IRQHandler) X(TIM4_IRQHandler) X(I2C1_EV_IRQHandler) X(I2C1_ER_IRQHandler)      \
  X(I2C2_EV_IRQHandler) X(I2C2_ER_IRQHandler) X(SPI1_IRQHandler) X(SPI2_IRQHandler)      \
  X(USART1_IRQHandler) X(USART2_IRQHandler) X(USART3_IRQHandler)                         \
  X(EXTI15_10_IRQHandler) X(RTC_Alarm_IRQHandler) X(OTG_FS_WKUP_IRQHandler)              \
  X(TIM8_BRK_TIM12_IRQHandler) X(TIM8_UP_TIM13_IRQHandler)                               \
  X(TIM8_TRG_COM_TIM14_IRQHandler) X(TIM8_CC_IRQHandler) X(DMA1_Stream7_IRQHandler)      \
  X(FSMC_IRQHandler) X(SDIO_IRQHandler) X(TIM5_IRQHandler) X(SPI3_IRQHandler)            \
  X(UART4_IRQHandler) X(UART5_IRQHandler) X(TIM6_DAC_IRQHandler) X(TIM7_IRQHandler)      \
  X(DMA2_Stream0_IRQHandler) X(DMA2_Stream1_IRQHandler) X(DMA2_Stream2_IRQHandler)       \
  X(DMA2_Stream3_IRQHandler) X(DMA2_Stream4_IRQHandler) X(ETH_IRQHandler)                \
  X(ETH_WKUP_IRQHandler) X(CAN2_TX_IRQHandler) X(CAN2_RX0_IRQHandler)                    \
  X(CAN2_RX1_IRQHandler) X(CAN2_SCE_IRQHandler) X(OTG_FS_IRQHandler)                     \
  X(DMA2_Stream5_IRQHandler) X(DMA2_Stream6_IRQHandler) X(DMA2_Stream7_IRQHandler)       \
  X(USART6_IRQHandler) X(I2C3_EV_IRQHandler) X(I2C3_ER_IRQHandler)                       \
  X(OTG_HS_EP1_OUT_IRQHandler) X(OTG_HS_EP1_IN_IRQHandler) X(OTG_HS_WKUP_IRQHandler)     \
  X(OTG_HS_IRQHandler) X(DCMI_IRQHandler) X(CRYP_IRQHandler) X(HASH_RNG_IRQHandler)      \
  X(FPU_IRQHandler)
RUNBOT_HANDLERS(RUNBOT_WEAK_HANDLER)
}

namespace {
using Vector = void (*)();
}

// An unexpected interrupt: park here (the watchdog, when running, resets the board).
extern "C" void Default_Handler() {
  for (;;) {
  }
}

extern "C" __attribute__((section(".isr_vector"), used)) const Vector g_vector_table[16 + 82] = {
    reinterpret_cast<Vector>(&_stack_top),
    Reset_Handler,
    NMI_Handler,
    HardFault_Handler,
    MemManage_Handler,
    BusFault_Handler,
    UsageFault_Handler,
    nullptr, nullptr, nullptr, nullptr,
    SVC_Handler,
    DebugMon_Handler,
    nullptr,
    PendSV_Handler,
    SysTick_Handler,
    WWDG_IRQHandler, PVD_IRQHandler, TAMP_STAMP_IRQHandler, RTC_WKUP_IRQHandler,
    FLASH_IRQHandler, RCC_IRQHandler, EXTI0_IRQHandler, EXTI1_IRQHandler, EXTI2_IRQHandler,
    EXTI3_IRQHandler, EXTI4_IRQHandler, DMA1_Stream0_IRQHandler, DMA1_Stream1_IRQHandler,
    DMA1_Stream2_IRQHandler, DMA1_Stream3_IRQHandler, DMA1_Stream4_IRQHandler,
    DMA1_Stream5_IRQHandler, DMA1_Stream6_IRQHandler, ADC_IRQHandler, CAN1_TX_IRQHandler,
    CAN1_RX0_IRQHandler, CAN1_RX1_IRQHandler, CAN1_SCE_IRQHandler, EXTI9_5_IRQHandler,
    TIM1_BRK_TIM9_IRQHandler, TIM1_UP_TIM10_IRQHandler, TIM1_TRG_COM_TIM11_IRQHandler,
    TIM1_CC_IRQHandler, TIM2_IRQHandler, TIM3_IRQHandler, TIM4_IRQHandler,
    I2C1_EV_IRQHandler, I2C1_ER_IRQHandler, I2C2_EV_IRQHandler, I2C2_ER_IRQHandler,
    SPI1_IRQHandler, SPI2_IRQHandler, USART1_IRQHandler, USART2_IRQHandler,
    USART3_IRQHandler, EXTI15_10_IRQHandler, RTC_Alarm_IRQHandler, OTG_FS_WKUP_IRQHandler,
    TIM8_BRK_TIM12_IRQHandler, TIM8_UP_TIM13_IRQHandler, TIM8_TRG_COM_TIM14_IRQHandler,
    TIM8_CC_IRQHandler, DMA1_Stream7_IRQHandler, FSMC_IRQHandler, SDIO_IRQHandler,
    TIM5_IRQHandler, SPI3_IRQHandler, UART4_IRQHandler, UART5_IRQHandler,
    TIM6_DAC_IRQHandler, TIM7_IRQHandler, DMA2_Stream0_IRQHandler, DMA2_Stream1_IRQHandler,
    DMA2_Stream2_IRQHandler, DMA2_Stream3_IRQHandler, DMA2_Stream4_IRQHandler,
    ETH_IRQHandler, ETH_WKUP_IRQHandler, CAN2_TX_IRQHandler, CAN2_RX0_IRQHandler,
    CAN2_RX1_IRQHandler, CAN2_SCE_IRQHandler, OTG_FS_IRQHandler, DMA2_Stream5_IRQHandler,
    DMA2_Stream6_IRQHandler, DMA2_Stream7_IRQHandler, USART6_IRQHandler,
    I2C3_EV_IRQHandler, I2C3_ER_IRQHandler, OTG_HS_EP1_OUT_IRQHandler,
    OTG_HS_EP1_IN_IRQHandler, OTG_HS_WKUP_IRQHandler, OTG_HS_IRQHandler, DCMI_IRQHandler,
    CRYP_IRQHandler, HASH_RNG_IRQHandler, FPU_IRQHandler,
};
