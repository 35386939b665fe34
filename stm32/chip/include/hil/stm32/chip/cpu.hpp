#pragma once
// The Cortex-M4 core: interrupts on and off, sleeping until the next interrupt, the NVIC.
#include <cstdint>

#include "hil/stm32/chip/registers.hpp"

namespace hil::stm32::chip {

inline void disable_interrupts() { __asm__ volatile("cpsid i" ::: "memory"); }
inline void enable_interrupts() { __asm__ volatile("cpsie i" ::: "memory"); }
// Sleeps until an interrupt is pending. Called with interrupts disabled, so that a condition
// checked just before cannot be changed by an interrupt that then goes unnoticed: a pending
// interrupt still ends the sleep and runs once interrupts are enabled again.
inline void wait_for_interrupt() { __asm__ volatile("wfi" ::: "memory"); }

// Every interrupt this port uses runs at the same priority, so handlers never nest and the
// worst-case stack is the main path plus the deepest single handler (ci/firmware-images).
inline constexpr std::uint8_t kIrqPriority = 0x80;

inline void enable_irq(std::uint8_t number) {
  *(reinterpret_cast<volatile std::uint8_t*>(nvic::kIpr) + number) = kIrqPriority;
  reg(nvic::kIser + 4U * (number / 32U)) = 1U << (number % 32U);
}

// Short sections that share a register with an interrupt handler (read-modify-write).
class CriticalSection {
 public:
  CriticalSection() {
    __asm__ volatile("mrs %0, primask" : "=r"(primask_));
    disable_interrupts();
  }
  ~CriticalSection() { __asm__ volatile("msr primask, %0" ::"r"(primask_) : "memory"); }
  CriticalSection(const CriticalSection&) = delete;
  CriticalSection& operator=(const CriticalSection&) = delete;

 private:
  std::uint32_t primask_ = 0;
};

}  // namespace hil::stm32::chip
