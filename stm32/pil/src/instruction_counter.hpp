#pragma once
// Counts the guest's instructions: QEMU runs this image with -icount shift=0, so virtual time
// advances exactly 1 ns per instruction, and QEMU's TIM2 counts virtual time at 1 GHz with a
// prescaler of 0. The difference of two reads is the instructions executed between them, as
// long as the CPU did not sleep in between (asleep, virtual time follows the wall clock).
// There is no cycle counter to use instead: QEMU does not model the DWT.
#include <cstdint>

namespace hil::stm32::pil::instruction_counter {

void start();
std::uint32_t now();

}  // namespace hil::stm32::pil::instruction_counter
