// The vector table at the start of flash: the initial stack pointer, the Cortex-M4 exceptions
// and the STM32F405's 82 interrupts. Every handler is a weak alias of the default handler, so an
// image defines only the handlers it uses; an interrupt nobody expects ends in the fault handler.
#include <cstddef>
#include <cstdint>
#include <utility>

#include "hil/stm32/chip/registers.hpp"

extern "C" {
extern std::uint32_t _estack;
void Reset_Handler();

// A fault or an unexpected interrupt: the image's fault handler makes the outputs safe.
void hil_fault_handler();
void Default_Handler() { hil_fault_handler(); }

#define HIL_WEAK_HANDLER(name) void name() __attribute__((weak, alias("Default_Handler")))
HIL_WEAK_HANDLER(NMI_Handler);
HIL_WEAK_HANDLER(HardFault_Handler);
HIL_WEAK_HANDLER(MemManage_Handler);
HIL_WEAK_HANDLER(BusFault_Handler);
HIL_WEAK_HANDLER(UsageFault_Handler);
HIL_WEAK_HANDLER(SVC_Handler);
HIL_WEAK_HANDLER(DebugMon_Handler);
HIL_WEAK_HANDLER(PendSV_Handler);
HIL_WEAK_HANDLER(SysTick_Handler);
HIL_WEAK_HANDLER(CAN1_RX0_IRQHandler);
HIL_WEAK_HANDLER(TIM2_IRQHandler);
HIL_WEAK_HANDLER(USART1_IRQHandler);
#undef HIL_WEAK_HANDLER
}

namespace {

using Handler = void (*)();
constexpr std::size_t kExceptions = 16;

struct VectorTable {
  void* initial_stack;
  Handler entries[kExceptions - 1 + hil::stm32::chip::irq::kCount];
};

constexpr Handler irq_entry(std::size_t number) {
  namespace irq = hil::stm32::chip::irq;
  switch (number) {
    case irq::kCan1Rx0:
      return CAN1_RX0_IRQHandler;
    case irq::kTim2:
      return TIM2_IRQHandler;
    case irq::kUsart1:
      return USART1_IRQHandler;
    default:
      return Default_Handler;
  }
}

template <std::size_t... Irq>
constexpr VectorTable make_table(std::index_sequence<Irq...>) {
  return VectorTable{&_estack,
                     {Reset_Handler, NMI_Handler, HardFault_Handler, MemManage_Handler,
                      BusFault_Handler, UsageFault_Handler, nullptr, nullptr, nullptr, nullptr,
                      SVC_Handler, DebugMon_Handler, nullptr, PendSV_Handler, SysTick_Handler,
                      irq_entry(Irq)...}};
}

}  // namespace

extern "C" __attribute__((section(".isr_vector"), used)) const VectorTable hil_vector_table =
    make_table(std::make_index_sequence<hil::stm32::chip::irq::kCount>{});
