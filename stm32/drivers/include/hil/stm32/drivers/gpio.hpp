#pragma once
// GPIO pin set-up and access. Clocks of every port are enabled once by enable_ports().
#include <cstdint>

#include "hil/stm32/chip/pin.hpp"

namespace hil::stm32::drivers::gpio {

enum class Pull : std::uint8_t { kNone, kUp, kDown };

void enable_ports();
void output(chip::Pin pin);
void input(chip::Pin pin, Pull pull);
void analog(chip::Pin pin);
void alternate(chip::Pin pin, std::uint8_t function);
void set(chip::Pin pin, bool high);
bool read(chip::Pin pin);

}  // namespace hil::stm32::drivers::gpio
