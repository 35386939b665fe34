#pragma once
// The firmware core: motor control, IMU polling, telemetry and the command handlers
// (command_handlers.cpp) with their version gate, link watchdog and emergency stop, behind the
// narrow Hardware interface.
//
// Scheduling contract: the core is event driven against hardware.micros(). next_event_us() is
// the absolute time of its next timer event; service() runs every event due now and drains the
// link. An emulator advances its plant exactly to each event, then calls service(); a real
// STM32 port calls service() from its timer and link interrupts.
#include <array>
#include <cstdint>
#include <span>

#include "hil/emulator/firmware/can_link.hpp"
#include "hil/emulator/firmware/command_observer.hpp"
#include "hil/emulator/firmware/firmware_config.hpp"
#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/firmware/link_adapter.hpp"
#include "hil/emulator/firmware/link_watchdog.hpp"
#include "hil/emulator/firmware/motor_control.hpp"
#include "hil/emulator/firmware/serial_link.hpp"
#include "hil/protocol/codec.hpp"
#include "hil/protocol/messages.hpp"

namespace hil::emulator::firmware {

// Telemetry is sent on a 200 Hz base tick; slower messages every n-th tick, so the rates are
// the protocol's budget rates: 200 Hz motors and IMU, 50 Hz sensor inputs, 10 Hz battery and
// status, 1 Hz link statistics.
inline constexpr std::uint32_t kTelemetryTickUs = 5000;
inline constexpr std::uint32_t kSensorInputsEveryTicks = 4;
inline constexpr std::uint32_t kStatusEveryTicks = 20;
inline constexpr std::uint32_t kLinkStatisticsEveryTicks = 200;

class FirmwareCore final : private RecordReceiver {
 public:
  FirmwareCore(Hardware& hardware, const FirmwareConfig& config);

  // Power-on reset: everything the firmware keeps in RAM is lost (used for fault injection).
  void reset();
  // Trips the link watchdog now, as a silence past its timeout would (fault injection).
  void trip_link_watchdog();
  std::uint32_t next_event_us() const;
  void service();
  // Not RAM of the firmware: a reset keeps it. nullptr: none.
  void set_command_observer(CommandObserver* observer) { observer_ = observer; }

  std::uint8_t status_flags() const;
  bool versions_agreed() const { return versions_agreed_; }
  bool emergency_stop_latched() const { return emergency_stop_; }
  const MotorControl& motors() const { return motors_; }
  const LinkWatchdog& watchdog() const { return watchdog_; }
  const hil::protocol::LinkCounters& link_counters() { return link().counters(); }
  std::uint64_t uptime_us() const { return uptime_us_; }
  // Outgoing records or frames the link could not take, or that failed to encode.
  std::uint32_t dropped_sends() const { return dropped_sends_; }

 private:
  LinkAdapter& link();
  void on_record(std::uint8_t id, std::uint8_t sequence,
                 std::span<const std::uint8_t> payload) override;
  void on_rejected(std::uint8_t id, std::uint8_t sequence, hil::protocol::Error error) override;
  void refuse(std::uint8_t id, std::uint8_t sequence, hil::protocol::Error error);
  void advance_uptime(std::uint32_t now_us);
  void check_watchdog(std::uint32_t now_us);
  void on_watchdog_trip();
  void poll_imu(std::uint32_t now_us);
  void send_telemetry(std::uint32_t now_us);
  void send_status();
  // Ack{MotorPosition, MoveCannotFinish} for every move-to-position that gave up.
  void report_abandoned_moves();
  void send_ack(std::uint8_t id, std::uint8_t sequence, hil::protocol::Error result);
  template <class Message>
  void send(const Message& message);

  // Handlers return the result the Ack carries; accepted motor commands and SpeedMode (answered
  // by SpeedModeAck) are not acknowledged.
  enum class Reply : std::uint8_t { kAck, kSilent };
  struct Outcome {
    hil::protocol::Error error = hil::protocol::Error::Ok;
    Reply reply = Reply::kAck;
  };
  Outcome handle(const hil::protocol::EmergencyStop& message);
  Outcome handle(const hil::protocol::MotorStop& message);
  Outcome handle(const hil::protocol::MotorPwm& message);
  Outcome handle(const hil::protocol::MotorVelocity& message);
  Outcome handle(const hil::protocol::MotorPosition& message);
  Outcome handle(const hil::protocol::Heartbeat& message);
  Outcome handle(const hil::protocol::Hello& message);
  Outcome handle(const hil::protocol::SpeedMode& message);
  Outcome handle(const hil::protocol::PositionReset& message);
  Outcome handle(const hil::protocol::PidGains& message);
  Outcome handle(const hil::protocol::ControlLimits& message);
  Outcome handle(const hil::protocol::BemfOffset& message);
  // The version gate (everything but Hello, Heartbeat and EmergencyStop) and the emergency-stop latch
  // (motor commands), checked before any handler runs.
  Outcome gate(hil::protocol::MessageId id) const;
  static Outcome result_of(CommandResult result, Reply on_success);

  Hardware& hardware_;
  FirmwareConfig config_;
  MotorControl motors_;
  LinkWatchdog watchdog_;
  SerialLink serial_;
  CanLink can_;

  bool versions_agreed_ = false;
  bool emergency_stop_ = false;
  bool watchdog_fault_ = false;        // latched until a status reports it with the link back
  bool invalid_command_seen_ = false;  // since the last status
  std::uint32_t reported_aborts_ = 0;
  // Sequence (serial) or rolling counter (CAN) of each motor's latest accepted MotorPosition.
  std::array<std::uint8_t, kMotorPorts> position_sequences_{};
  std::uint64_t uptime_us_ = 0;
  std::uint32_t last_service_us_ = 0;
  std::uint32_t next_imu_us_ = 0;
  std::uint32_t next_telemetry_us_ = 0;
  std::uint32_t telemetry_tick_ = 0;
  ImuSample imu_{};
  std::uint32_t dropped_sends_ = 0;
  CommandObserver* observer_ = nullptr;
};

template <class Message>
void FirmwareCore::send(const Message& message) {
  const bool sent = config_.link == LinkKind::kCan ? can_.send(hardware_, message)
                                                   : serial_.send(hardware_, message);
  if (!sent) {
    ++dropped_sends_;
  }
}

}  // namespace hil::emulator::firmware
