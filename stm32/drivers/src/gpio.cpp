#include "hil/stm32/drivers/gpio.hpp"

#include "hil/stm32/chip/registers.hpp"

namespace hil::stm32::drivers::gpio {
namespace {

namespace r = chip::gpio;

std::uintptr_t base(chip::Pin pin) {
  return r::kBase + r::kStride * static_cast<std::uintptr_t>(pin.port);
}

void set_field(std::uintptr_t address, std::uint32_t bits, std::uint32_t index, std::uint32_t value) {
  const std::uint32_t mask = ((1U << bits) - 1U) << (index * bits);
  chip::reg(address) = (chip::reg(address) & ~mask) | ((value << (index * bits)) & mask);
}

void mode(chip::Pin pin, std::uint32_t value) { set_field(base(pin) + r::kModer, 2, pin.number, value); }

}  // namespace

void enable_ports() {
  constexpr std::uint32_t kPortsAtoI = 0x1FF;
  chip::reg(chip::rcc::kAhb1enr) |= kPortsAtoI;
}

void output(chip::Pin pin) {
  set(pin, false);
  mode(pin, 1);
}

void input(chip::Pin pin, Pull pull) {
  set_field(base(pin) + r::kPupdr, 2, pin.number, static_cast<std::uint32_t>(pull));
  mode(pin, 0);
}

void analog(chip::Pin pin) { mode(pin, 3); }

void alternate(chip::Pin pin, std::uint8_t function) {
  const std::uintptr_t afr = base(pin) + r::kAfrl + (pin.number >= 8 ? 4U : 0U);
  set_field(afr, 4, pin.number % 8U, function);
  set_field(base(pin) + r::kOspeedr, 2, pin.number, 2);  // fast: edges for 1 Mbit/s links
  mode(pin, 2);
}

void set(chip::Pin pin, bool high) {
  chip::reg(base(pin) + r::kBsrr) = 1U << (pin.number + (high ? 0U : 16U));
}

bool read(chip::Pin pin) { return ((chip::reg(base(pin) + r::kIdr) >> pin.number) & 1U) != 0U; }

}  // namespace hil::stm32::drivers::gpio
