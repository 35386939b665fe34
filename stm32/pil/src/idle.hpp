#pragma once
// Waiting for the wall clock to reach the core's next event, with QEMU free to run: the plant
// says how long, SysTick counts it down, and the CPU sleeps until SysTick or a USART byte ends
// the sleep. QEMU runs this image with -icount sleep=on, where virtual time follows the wall
// clock while the CPU sleeps; its main loop meanwhile receives from the pty one byte per turn.
#include <cstdint>

namespace hil::stm32::pil::idle {

void sleep_for(std::uint32_t wall_us);
// SysTick's handler calls this.
void on_systick();

}  // namespace hil::stm32::pil::idle
