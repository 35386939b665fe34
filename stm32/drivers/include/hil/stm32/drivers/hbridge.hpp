#pragma once
// Four H-bridges: TIM1's four channels give 25 kHz PWM on each bridge's enable input; two
// direction pins per bridge select coast, drive forward or back, or short brake (hardware.hpp).
// The core's duty range 0..kMaxDutyCounts (of 400) is scaled to the timer's period.
#include <cstdint>

#include "hil/emulator/firmware/hardware.hpp"

namespace hil::stm32::drivers::hbridge {

// Every bridge coasts from the start.
void start(std::uint32_t timer_clock_hz);
void set(std::uint8_t port, emulator::firmware::BridgeState state, std::int16_t duty_counts);
// All four bridges coast at once (a fault, a held reset): safe whatever the core was doing.
void coast_all();

}  // namespace hil::stm32::drivers::hbridge
