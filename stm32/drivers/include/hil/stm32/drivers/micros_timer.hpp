#pragma once
// The firmware's microsecond clock: TIM2, a 32-bit counter free-running at 1 MHz, so it wraps
// after about 71.6 minutes like the real firmware's counter. Channel 1 compare wakes the main
// loop at the core's next event.
#include <cstdint>

namespace hil::stm32::drivers::micros_timer {

void start(std::uint32_t timer_clock_hz);
std::uint32_t now_us();
// Raises the TIM2 interrupt when the counter reaches `deadline_us`.
void wake_at(std::uint32_t deadline_us);
// TIM2's interrupt handler calls this.
void on_interrupt();

}  // namespace hil::stm32::drivers::micros_timer
