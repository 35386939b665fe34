#pragma once
// The system clock: a crystal through the main PLL to the core clock. The plan is data, given by
// the board (board.hpp); the bus dividers are fixed here (AHB /1, APB1 /4, APB2 /2), which at
// 168 MHz puts both buses at their maximum.
#include <cstdint>

namespace hil::stm32::chip {

struct ClockPlan {
  std::uint32_t hse_hz;        // crystal
  std::uint32_t pll_m;         // crystal / M must be 1..2 MHz
  std::uint32_t pll_n;         // VCO = crystal / M * N
  std::uint32_t pll_p;         // core clock = VCO / P (2, 4, 6 or 8)
  std::uint32_t pll_q;         // 48 MHz domain = VCO / Q
  std::uint32_t flash_wait_states;

  constexpr std::uint32_t sysclk_hz() const { return hse_hz / pll_m * pll_n / pll_p; }
  constexpr std::uint32_t apb1_hz() const { return sysclk_hz() / 4U; }
  constexpr std::uint32_t apb2_hz() const { return sysclk_hz() / 2U; }
  // Timers on a divided bus run at twice the bus clock.
  constexpr std::uint32_t apb1_timer_hz() const { return apb1_hz() * 2U; }
  constexpr std::uint32_t apb2_timer_hz() const { return apb2_hz() * 2U; }
};

// Starts the crystal and the PLL, sets the flash wait states and the bus dividers, and switches
// the core to the PLL. False when the crystal or the PLL does not report ready within its
// start-up budget: the core then still runs from the internal 16 MHz oscillator, and the caller
// must not start peripherals whose rates assume the plan.
bool start_system_clock(const ClockPlan& plan);

}  // namespace hil::stm32::chip
