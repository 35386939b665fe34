#include "hil/stm32/drivers/hbridge.hpp"

#include "hil/stm32/board/board.hpp"
#include "hil/stm32/chip/registers.hpp"
#include "hil/stm32/drivers/gpio.hpp"

namespace hil::stm32::drivers::hbridge {
namespace {

namespace r = chip::tim;
namespace fw = emulator::firmware;

// The core's duty counts are of a 400-count period (399 = 99.75 %).
constexpr std::uint32_t kCorePeriodCounts = 400;
std::uint32_t g_period_counts = kCorePeriodCounts;

void set_compare(std::uint8_t channel, std::uint32_t counts) {
  chip::reg(r::kTim1 + r::kCcr1 + 4U * (channel - 1U)) = counts;
}

}  // namespace

void start(std::uint32_t timer_clock_hz) {
  chip::reg(chip::rcc::kApb2enr) |= chip::rcc::kApb2Tim1;
  for (const board::Bridge& bridge : board::kBridges) {
    gpio::output(bridge.d0);
    gpio::output(bridge.d1);
    gpio::alternate(bridge.pwm, board::kPwmAlternateFunction);
  }
  g_period_counts = timer_clock_hz / board::kPwmHz;
  chip::reg(r::kTim1 + r::kPsc) = 0;
  chip::reg(r::kTim1 + r::kArr) = g_period_counts - 1U;
  // PWM mode 1 with preload on all four channels: OCxM = 110, OCxPE.
  constexpr std::uint32_t kPwm1Preload = (6U << 4U) | (1U << 3U);
  chip::reg(r::kTim1 + r::kCcmr1) = kPwm1Preload | (kPwm1Preload << 8U);
  chip::reg(r::kTim1 + r::kCcmr2) = kPwm1Preload | (kPwm1Preload << 8U);
  chip::reg(r::kTim1 + r::kCcer) = (1U << 0U) | (1U << 4U) | (1U << 8U) | (1U << 12U);
  chip::reg(r::kTim1 + r::kBdtr) = r::kBdtrMainOutputEnable;
  chip::reg(r::kTim1 + r::kEgr) = r::kEgrUpdate;
  chip::reg(r::kTim1 + r::kCr1) = r::kCr1AutoReloadPreload | r::kCr1Enable;
}

void set(std::uint8_t port, fw::BridgeState state, std::int16_t duty_counts) {
  if (port >= fw::kMotorPorts) {
    return;
  }
  const board::Bridge& bridge = board::kBridges[port];
  const auto magnitude = static_cast<std::uint32_t>(duty_counts < 0 ? -duty_counts : duty_counts);
  // The duty is kept while coasting: a BEMF window coasts the motor with its duty unchanged.
  set_compare(bridge.pwm_channel, magnitude * g_period_counts / kCorePeriodCounts);
  const bool forward = duty_counts >= 0;
  switch (state) {
    case fw::BridgeState::kCoast:
      gpio::set(bridge.d0, false);
      gpio::set(bridge.d1, false);
      break;
    case fw::BridgeState::kDrive:
      gpio::set(bridge.d0, forward);
      gpio::set(bridge.d1, !forward);
      break;
    case fw::BridgeState::kShortBrake:
      gpio::set(bridge.d0, true);
      gpio::set(bridge.d1, true);
      break;
  }
}

void coast_all() {
  for (const board::Bridge& bridge : board::kBridges) {
    gpio::set(bridge.d0, false);
    gpio::set(bridge.d1, false);
  }
}

}  // namespace hil::stm32::drivers::hbridge
