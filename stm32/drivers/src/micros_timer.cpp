#include "hil/stm32/drivers/micros_timer.hpp"

#include "hil/stm32/chip/cpu.hpp"
#include "hil/stm32/chip/registers.hpp"

namespace hil::stm32::drivers::micros_timer {

namespace r = chip::tim;

void start(std::uint32_t timer_clock_hz) {
  chip::reg(chip::rcc::kApb1enr) |= chip::rcc::kApb1Tim2;
  chip::reg(r::kTim2 + r::kPsc) = timer_clock_hz / 1'000'000U - 1U;
  chip::reg(r::kTim2 + r::kArr) = 0xFFFFFFFFU;
  chip::reg(r::kTim2 + r::kEgr) = r::kEgrUpdate;  // load the prescaler now
  chip::reg(r::kTim2 + r::kSr) = 0;
  chip::reg(r::kTim2 + r::kCr1) = r::kCr1Enable;
  chip::enable_irq(chip::irq::kTim2);
}

std::uint32_t now_us() { return chip::reg(r::kTim2 + r::kCnt); }

void wake_at(std::uint32_t deadline_us) {
  chip::reg(r::kTim2 + r::kCcr1) = deadline_us;
  chip::reg(r::kTim2 + r::kDier) = r::kCc1Interrupt;
}

void on_interrupt() {
  chip::reg(r::kTim2 + r::kDier) = 0;
  chip::reg(r::kTim2 + r::kSr) = 0;
}

}  // namespace hil::stm32::drivers::micros_timer
