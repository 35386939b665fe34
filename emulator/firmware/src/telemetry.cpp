// Periodic telemetry of the firmware core, at the protocol's budget rates. Values are clamped to
// their wire ranges here, so encoding cannot fail on a plausible reading.
#include <algorithm>
#include <cmath>

#include "hil/emulator/firmware/firmware_core.hpp"
#include "hil/emulator/firmware/timing.hpp"

namespace hil::emulator::firmware {

namespace proto = hil::protocol;

namespace {

constexpr float kMaxRateDps = 2000.0F;     // the wire range of ImuAttitude.yaw_rate_cw_deg_s
constexpr float kMaxAccelM_s2 = 160.0F;    // the wire range of ImuAccel
constexpr std::int32_t kMaxBemfWire = 2000;
constexpr std::int32_t kMinPositionWire = -2147483647;  // the wire range omits INT32_MIN

proto::MotorMode wire_mode(MotorMode mode) {
  return static_cast<proto::MotorMode>(static_cast<std::uint8_t>(mode));
}

std::uint8_t wire_faults(CycleOutcome outcome) {
  switch (outcome) {
    case CycleOutcome::kDiscarded:
      return proto::motor_fault::kBemfSampleDiscarded;
    case CycleOutcome::kAborted:
      return proto::motor_fault::kBemfCycleAborted;
    case CycleOutcome::kMeasured:
      break;
  }
  return 0;
}

// [0, 360) at the wire's 0.01 deg resolution: a value that would round up to 360 is 0.
float wire_heading(float heading_cw_deg) {
  float heading = std::fmod(heading_cw_deg, 360.0F);
  if (heading < 0.0F) {
    heading += 360.0F;
  }
  return heading >= 359.995F ? 0.0F : heading;
}

std::uint16_t sixteen_bits(std::uint32_t counter) { return static_cast<std::uint16_t>(counter); }

}  // namespace

void FirmwareCore::send_telemetry(std::uint32_t now_us) {
  if (!time_reached(now_us, next_telemetry_us_)) {
    return;
  }
  next_telemetry_us_ += kTelemetryTickUs;
  if (time_reached(now_us, next_telemetry_us_)) {
    next_telemetry_us_ = now_us + kTelemetryTickUs;
  }
  const std::uint32_t tick = telemetry_tick_++;
  if (tick % kStatusEveryTicks == 0) {
    send_status();
  }
  // Until the versions agree the host may not even parse these; the status says why.
  if (!versions_agreed_) {
    return;
  }
  for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
    const MotorChannel& channel = motors_.channel(port);
    send(proto::MotorTelemetry{port, wire_mode(channel.mode()), channel.done(),
                               wire_faults(motors_.cycle_outcome(port)),
                               static_cast<std::int16_t>(std::clamp(channel.bemf_counts(),
                                                                    -kMaxBemfWire, kMaxBemfWire)),
                               std::max(channel.position_ticks(), kMinPositionWire)});
  }
  send(proto::ImuAttitude{std::clamp(-imu_.gyro_dps[2], -kMaxRateDps, kMaxRateDps),
                          wire_heading(imu_.heading_cw_deg)});
  send(proto::ImuAccel{std::clamp(imu_.accel_m_s2[0], -kMaxAccelM_s2, kMaxAccelM_s2),
                       std::clamp(imu_.accel_m_s2[1], -kMaxAccelM_s2, kMaxAccelM_s2),
                       std::clamp(imu_.accel_m_s2[2], -kMaxAccelM_s2, kMaxAccelM_s2)});
  if (tick % kSensorInputsEveryTicks == 0) {
    std::uint16_t inputs = 0;
    for (std::uint8_t channel = 0; channel < kDigitalPorts; ++channel) {
      inputs = static_cast<std::uint16_t>(inputs | (hardware_.read_digital(channel) ? 1U << channel : 0U));
    }
    send(proto::DigitalInputs{inputs});
    for (std::uint8_t bank = 0; bank < kAnalogPorts / 4; ++bank) {
      const auto base = static_cast<std::uint8_t>(4 * bank);
      send(proto::AnalogInputs{bank, hardware_.read_analog(base),
                               hardware_.read_analog(static_cast<std::uint8_t>(base + 1)),
                               hardware_.read_analog(static_cast<std::uint8_t>(base + 2)),
                               hardware_.read_analog(static_cast<std::uint8_t>(base + 3))});
    }
  }
  if (tick % kStatusEveryTicks == 0) {
    const auto millivolts =
        static_cast<float>(hardware_.read_battery_adc()) * static_cast<float>(kBatteryAdcFullScaleMillivolts) /
        static_cast<float>(kAdcFullScaleCounts);
    send(proto::Battery{millivolts * 1e-3F});
  }
  if (tick % kLinkStatisticsEveryTicks == 0) {
    const proto::LinkCounters& counters = link().counters();
    send(proto::LinkStatistics{sixteen_bits(counters.frames_ok), sixteen_bits(counters.rejected()),
                               sixteen_bits(counters.frames_lost), counters.last_error});
  }
}

void FirmwareCore::send_status() {
  send(proto::FirmwareStatus{status_flags(),
                             static_cast<std::uint32_t>(uptime_us_ / 1000U)});
  // The "since the last status" flags restart; a watchdog trip stays reported while the link
  // is still down, so the host sees it once it is back.
  invalid_command_seen_ = false;
  reported_aborts_ = motors_.aborted_cycles();
  if (!watchdog_.tripped()) {
    watchdog_fault_ = false;
  }
}

}  // namespace hil::emulator::firmware
