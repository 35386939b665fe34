// Scheduling, watchdog, IMU polling and power-on reset of the firmware core.
#include "hil/emulator/firmware/firmware_core.hpp"

#include "hil/emulator/firmware/timing.hpp"

namespace hil::emulator::firmware {

FirmwareCore::FirmwareCore(Hardware& hardware, const FirmwareConfig& config)
    : hardware_(hardware),
      config_(config),
      motors_(hardware, config.speed_mode_at_boot),
      watchdog_(config.watchdog_timeout_ms) {
  reset();
}

void FirmwareCore::reset() {
  const std::uint32_t now = hardware_.micros();
  motors_.reset(config_.speed_mode_at_boot);
  watchdog_ = LinkWatchdog(config_.watchdog_timeout_ms);
  serial_.reset();
  can_.reset();
  versions_agreed_ = false;
  emergency_stop_ = false;
  watchdog_fault_ = false;
  invalid_command_seen_ = false;
  reported_aborts_ = 0;
  position_sequences_ = {};
  uptime_us_ = 0;
  last_service_us_ = now;
  next_imu_us_ = now;
  next_telemetry_us_ = now + kTelemetryTickUs;
  telemetry_tick_ = 0;
  imu_ = ImuSample{};
}

LinkAdapter& FirmwareCore::link() {
  if (config_.link == LinkKind::kCan) {
    return can_;
  }
  return serial_;
}

std::uint32_t FirmwareCore::next_event_us() const {
  const std::uint32_t now = hardware_.micros();
  std::uint32_t next = earlier(now, motors_.next_event_us(), next_imu_us_);
  next = earlier(now, next, next_telemetry_us_);
  if (watchdog_.pending()) {
    next = earlier(now, next, watchdog_.deadline_us());
  }
  return next;
}

void FirmwareCore::service() {
  const std::uint32_t now = hardware_.micros();
  advance_uptime(now);
  // The link first, so a command that arrived by now counts for the watchdog and the control
  // update of this very event.
  const std::uint32_t rejected_before = link().counters().rejected();
  link().poll(hardware_, *this);
  if (const std::uint32_t rejected = link().counters().rejected() - rejected_before;
      observer_ != nullptr && rejected > 0) {
    observer_->on_rejected(rejected);
  }
  check_watchdog(now);
  motors_.service();
  report_abandoned_moves();
  poll_imu(now);
  send_telemetry(now);
  if (!link().flush(hardware_)) {
    ++dropped_sends_;
  }
}

void FirmwareCore::advance_uptime(std::uint32_t now_us) {
  uptime_us_ += now_us - last_service_us_;
  last_service_us_ = now_us;
}

void FirmwareCore::check_watchdog(std::uint32_t now_us) {
  if (watchdog_.check_trip(now_us)) {
    on_watchdog_trip();
  }
}

void FirmwareCore::trip_link_watchdog() {
  watchdog_.trip();
  on_watchdog_trip();
}

void FirmwareCore::on_watchdog_trip() {
  motors_.coast_all();
  watchdog_fault_ = true;
}

void FirmwareCore::poll_imu(std::uint32_t now_us) {
  if (!time_reached(now_us, next_imu_us_)) {
    return;
  }
  imu_ = hardware_.read_imu();
  next_imu_us_ += kImuPollPeriodUs;
  if (time_reached(now_us, next_imu_us_)) {
    next_imu_us_ = now_us + kImuPollPeriodUs;
  }
}

std::uint8_t FirmwareCore::status_flags() const {
  namespace flag = hil::protocol::status_flag;
  const auto bit = [](bool set, std::uint8_t mask) { return set ? mask : std::uint8_t{0}; };
  return static_cast<std::uint8_t>(
      bit(watchdog_fault_, flag::kLinkWatchdogTripped) |
      bit(!versions_agreed_, flag::kVersionNotAgreed) |
      bit(invalid_command_seen_, flag::kInvalidCommand) |
      bit(motors_.aborted_cycles() != reported_aborts_, flag::kBemfCycleOverrun) |
      bit(emergency_stop_, flag::kEmergencyStopActive) |
      bit(motors_.speed_mode(), flag::kSpeedModeActive));
}

}  // namespace hil::emulator::firmware
