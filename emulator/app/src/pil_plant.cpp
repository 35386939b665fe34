#include "pil_plant.hpp"

#include <algorithm>

namespace hil::emulator::app {

namespace fw = firmware;
namespace ex = firmware::exchange;

PilPlant::PilPlant(const PlantConfig& plant, std::uint64_t seed, const fw::FirmwareConfig& firmware)
    : plant_(plant, seed), firmware_(firmware) {}

void PilPlant::apply_bridges(const ex::Request& request) {
  if (held_in_reset_) {
    return;  // the pins float: the bridges stay coasting whatever the image last set
  }
  for (std::uint8_t port = 0; port < fw::kMotorPorts; ++port) {
    plant_.set_bridge(port, request.bridges[port].state, request.bridges[port].duty_counts);
  }
}

void PilPlant::set_held_in_reset(bool held) {
  held_in_reset_ = held;
  if (held) {
    for (std::uint8_t port = 0; port < fw::kMotorPorts; ++port) {
      plant_.set_bridge(port, fw::BridgeState::kCoast, 0);
    }
  }
}

ex::Reply PilPlant::answer(const ex::Request& request) {
  apply_bridges(request);
  ex::Reply reply;
  reply.status = ex::Status::kValue;
  switch (request.op) {
    case ex::Op::kHello:
      reply.watchdog_timeout_ms = firmware_.watchdog_timeout_ms;
      reply.speed_mode_at_boot = firmware_.speed_mode_at_boot;
      break;
    case ex::Op::kReadTerminals:
      reply.terminals = plant_.read_terminals(request.channel);
      break;
    case ex::Op::kReadBattery:
      reply.counts = plant_.read_battery_adc();
      break;
    case ex::Op::kReadImu:
      reply.imu = plant_.read_imu();
      break;
    case ex::Op::kReadSensorPorts:
      for (std::uint8_t port = 0; port < fw::kDigitalPorts; ++port) {
        reply.digital_bits = static_cast<std::uint16_t>(
            reply.digital_bits | (plant_.read_digital(port) ? 1U << port : 0U));
      }
      for (std::uint8_t port = 0; port < fw::kAnalogPorts; ++port) {
        reply.analog[port] = plant_.read_analog(port);
      }
      break;
    case ex::Op::kAdvance:
      break;  // begin_advance() and reached() answer it
  }
  return reply;
}

std::uint64_t PilPlant::begin_advance(const ex::Request& request) {
  apply_bridges(request);
  book(request.event_instructions);
  const auto ahead = static_cast<std::int32_t>(request.wake_us - static_cast<std::uint32_t>(now_us_));
  return ahead > 0 ? now_us_ + static_cast<std::uint64_t>(ahead) : now_us_;
}

void PilPlant::advance_to(std::uint64_t t_us) {
  while (now_us_ < t_us) {
    // The image's events are at most one BEMF slot apart; a longer step is cut to fit 32 bits.
    const std::uint64_t step = std::min<std::uint64_t>(t_us - now_us_, 1'000'000);
    plant_.advance(static_cast<std::uint32_t>(step));
    now_us_ += step;
  }
}

ex::Reply PilPlant::reached() {
  ex::Reply reply;
  reply.status = ex::Status::kReached;
  reply.time_us = static_cast<std::uint32_t>(now_us_);
  reply.mcu_faults = static_cast<std::uint8_t>((held_in_reset_ ? ex::kHeldInReset : 0U) |
                                               (watchdog_tripped_ ? ex::kLinkWatchdogTripped : 0U) |
                                               (reset_pending_ ? ex::kResetNow : 0U));
  reset_pending_ = false;
  last_event_us_ = now_us_;
  return reply;
}

void PilPlant::book(std::uint32_t instructions) {
  if (instructions == 0) {
    return;  // a repeated request after a wait: its event was booked with the first
  }
  ++cost_.events;
  cost_.instructions += instructions;
  cost_.max_per_event = std::max(cost_.max_per_event, instructions);
  const std::uint64_t ms = last_event_us_ / 1000U;
  if (ms != open_ms_) {
    cost_.max_per_ms = std::max(cost_.max_per_ms, open_ms_instructions_);
    cost_.milliseconds += ms - open_ms_;  // milliseconds without an event cost nothing
    open_ms_ = ms;
    open_ms_instructions_ = 0;
  }
  open_ms_instructions_ += instructions;
}

}  // namespace hil::emulator::app
