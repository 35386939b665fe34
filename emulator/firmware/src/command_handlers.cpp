// The firmware core's command handlers: decoding each host record, the version gate, the
// emergency-stop latch, the watchdog feed, and one handler per host message mapping it to the
// command interface (motor modes, Speed Mode, gains, limits), with the Ack each one earns.
#include <type_traits>

#include "hil/emulator/firmware/firmware_core.hpp"

namespace hil::emulator::firmware {

namespace proto = hil::protocol;

void FirmwareCore::on_record(std::uint8_t id, std::uint8_t sequence,
                             std::span<const std::uint8_t> payload) {
  Outcome outcome{};
  const proto::Error decoded =
      proto::dispatch(id, payload, proto::Direction::HostToFirmware, [&](const auto& message) {
        using Message = std::decay_t<decltype(message)>;
        if constexpr (Message::kDirection == proto::Direction::HostToFirmware) {
          outcome = gate(Message::kId);
          if (outcome.error == proto::Error::Ok) {
            outcome = handle(message);
          }
          if constexpr (std::is_same_v<Message, proto::MotorPosition>) {
            if (outcome.error == proto::Error::Ok) {
              position_sequences_[message.motor] = sequence;  // what a give-up's Ack names
            }
          }
        }
      });
  if (decoded != proto::Error::Ok) {
    link().counters().count(decoded);
    refuse(id, sequence, decoded);
    return;
  }
  if (observer_ != nullptr) {
    observer_->on_command(id, sequence, payload);
  }
  if (versions_agreed_) {
    // Any valid host record proves the link alive, even one refused for what it asks.
    watchdog_.feed(hardware_.micros());
  }
  if (outcome.error != proto::Error::Ok) {
    refuse(id, sequence, outcome.error);
  } else if (outcome.reply == Reply::kAck) {
    send_ack(id, sequence, proto::Error::Ok);
  }
}

void FirmwareCore::on_rejected(std::uint8_t id, std::uint8_t sequence, proto::Error error) {
  refuse(id, sequence, error);
}

void FirmwareCore::refuse(std::uint8_t id, std::uint8_t sequence, proto::Error error) {
  invalid_command_seen_ = true;
  send_ack(id, sequence, error);
}

FirmwareCore::Outcome FirmwareCore::gate(proto::MessageId id) const {
  using Id = proto::MessageId;
  if (id == Id::Hello || id == Id::EmergencyStop || id == Id::Heartbeat) {
    // The handshake itself and stopping are always possible; a heartbeat may start before the
    // handshake ends, and its timeout then holds from the moment the versions agree.
    return Outcome{};
  }
  if (!versions_agreed_) {
    return Outcome{proto::Error::VersionNotAgreed, Reply::kAck};
  }
  const bool motor_command = id == Id::MotorStop || id == Id::MotorPwm ||
                             id == Id::MotorVelocity || id == Id::MotorPosition;
  if (motor_command && emergency_stop_) {
    return Outcome{proto::Error::EmergencyStopActive, Reply::kAck};
  }
  return Outcome{};
}

FirmwareCore::Outcome FirmwareCore::result_of(CommandResult result, Reply on_success) {
  switch (result) {
    case CommandResult::kOk:
      return Outcome{proto::Error::Ok, on_success};
    case CommandResult::kRefusedInSpeedMode:
      return Outcome{proto::Error::NotAllowedInSpeedMode, Reply::kAck};
    case CommandResult::kInvalidPort:
    case CommandResult::kOutOfRange:
      break;
  }
  return Outcome{proto::Error::OutOfRange, Reply::kAck};
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::EmergencyStop& message) {
  emergency_stop_ = message.engage;
  if (message.engage) {
    motors_.coast_all();
  }
  return Outcome{};
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::MotorStop& message) {
  return result_of(message.brake ? motors_.set_brake(message.motor)
                                  : motors_.set_off(message.motor),
                   Reply::kSilent);
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::MotorPwm& message) {
  return result_of(motors_.set_pwm(message.motor, message.duty_counts), Reply::kSilent);
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::MotorVelocity& message) {
  return result_of(motors_.set_velocity(message.motor, message.target_bemf_counts),
                   Reply::kSilent);
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::MotorPosition& message) {
  return result_of(
      motors_.set_position_goal(message.motor, message.goal_ticks, message.speed_limit_counts),
      Reply::kSilent);
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::Heartbeat& message) {
  watchdog_.set_timeout_ms(message.link_timeout_ms);
  return Outcome{};
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::Hello& message) {
  const bool agreed = message.protocol_version == proto::kProtocolVersion;
  if (versions_agreed_ && !agreed) {
    // A host speaking another version must not inherit motors it cannot command.
    motors_.coast_all();
    watchdog_.disarm();
  }
  versions_agreed_ = agreed;
  namespace cap = proto::capability;
  send(proto::HelloReply{proto::kProtocolVersion, config_.firmware_major, config_.firmware_minor,
                         static_cast<std::uint16_t>(cap::kSpeedMode | cap::kMoveToPosition |
                                                    cap::kImu | cap::kBattery |
                                                    cap::kSensorInputs | cap::kLinkWatchdog),
                         proto::kMotorCount});
  return Outcome{agreed ? proto::Error::Ok : proto::Error::VersionNotAgreed, Reply::kAck};
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::SpeedMode& message) {
  motors_.set_speed_mode(message.enable);
  send(proto::SpeedModeAck{motors_.speed_mode()});
  return Outcome{proto::Error::Ok, Reply::kSilent};
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::PositionReset& message) {
  for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
    if (((message.motor_mask >> port) & 1U) != 0) {
      motors_.reset_position(port);
    }
  }
  return Outcome{};
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::PidGains& message) {
  return result_of(motors_.set_gains(message.motor, PidGains{message.kp, message.ki, message.kd}),
                   Reply::kAck);
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::ControlLimits& message) {
  return result_of(motors_.set_limits(PidLimits{static_cast<float>(message.output_limit_counts),
                                                static_cast<float>(message.integral_limit_counts)}),
                   Reply::kAck);
}

FirmwareCore::Outcome FirmwareCore::handle(const proto::BemfOffset& message) {
  return result_of(motors_.set_offset(message.motor, message.offset_counts), Reply::kAck);
}

void FirmwareCore::report_abandoned_moves() {
  for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
    if (motors_.take_abandoned_move(port)) {
      send_ack(static_cast<std::uint8_t>(proto::MessageId::MotorPosition),
               position_sequences_[port], proto::Error::MoveCannotFinish);
    }
  }
}

void FirmwareCore::send_ack(std::uint8_t id, std::uint8_t sequence, proto::Error result) {
  send(proto::Ack{static_cast<std::uint8_t>(id & proto::kMaxMessageId), sequence, result});
}

}  // namespace hil::emulator::firmware
