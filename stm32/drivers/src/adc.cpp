#include "hil/stm32/drivers/adc.hpp"

#include "hil/stm32/board/board.hpp"
#include "hil/stm32/chip/registers.hpp"
#include "hil/stm32/drivers/gpio.hpp"

namespace hil::stm32::drivers::adc {
namespace {

namespace r = chip::adc;

// About 50 times a conversion's length at 168 MHz.
constexpr std::uint32_t kConversionPolls = 2000;
std::uint32_t g_timeouts = 0;

std::uintptr_t base(Unit unit) { return unit == Unit::kAdc1 ? r::kAdc1 : r::kAdc3; }

void power_on(std::uintptr_t unit) {
  // 15-cycle sampling on every channel (SMPx = 001): the divider's source impedance settles.
  chip::reg(unit + r::kSmpr1) = 0x09249249U & 0x07FFFFFFU;
  chip::reg(unit + r::kSmpr2) = 0x09249249U & 0x3FFFFFFFU;
  chip::reg(unit + r::kSqr1) = 0;  // one conversion per sequence
  chip::reg(unit + r::kCr2) = r::kCr2On;
}

}  // namespace

void start() {
  chip::reg(chip::rcc::kApb2enr) |= chip::rcc::kApb2Adc1 | chip::rcc::kApb2Adc3;
  for (const chip::Pin pin : board::kAdc1Pins) {
    gpio::analog(pin);
  }
  for (const chip::Pin pin : board::kAnalogPins) {
    gpio::analog(pin);
  }
  chip::reg(r::kCommonCcr) = 1U << 16U;  // ADCPRE: APB2 / 4 = 21 MHz, below the 36 MHz limit
  power_on(r::kAdc1);
  power_on(r::kAdc3);
}

std::uint16_t convert(Unit unit, std::uint8_t channel) {
  const std::uintptr_t at = base(unit);
  chip::reg(at + r::kSqr3) = channel;
  chip::reg(at + r::kSr) = 0;
  chip::reg(at + r::kCr2) = r::kCr2On | r::kCr2Start;
  for (std::uint32_t poll = 0; poll < kConversionPolls; ++poll) {
    if ((chip::reg(at + r::kSr) & r::kSrEndOfConversion) != 0U) {
      return static_cast<std::uint16_t>(chip::reg(at + r::kDr) & 0x0FFFU);
    }
  }
  ++g_timeouts;
  return 0;
}

std::uint32_t timeouts() { return g_timeouts; }

}  // namespace hil::stm32::drivers::adc
