#pragma once
// Single conversions on ADC1 (motor terminals, battery) and ADC3 (analog sensor ports), 12 bits
// against the 3.3 V reference. A conversion takes 15 + 12 ADC clocks (about 1.3 us at 21 MHz);
// the wait for it is bounded, and a conversion that does not end reads 0 and is counted.
#include <cstdint>

namespace hil::stm32::drivers::adc {

enum class Unit : std::uint8_t { kAdc1, kAdc3 };

void start();
std::uint16_t convert(Unit unit, std::uint8_t channel);
std::uint32_t timeouts();

}  // namespace hil::stm32::drivers::adc
