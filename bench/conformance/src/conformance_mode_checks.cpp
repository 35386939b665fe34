// Speed Mode, emergency stop and resynchronisation after corrupted input.
#include <array>

#include "conformance_checks.hpp"

namespace hil::bench::conformance::detail {

namespace proto = hil::protocol;

namespace {

Failure expect_speed_mode_ack(Probe& probe, bool enabled) {
  const std::size_t from = probe.mark();
  probe.send(proto::SpeedMode{enabled});
  const std::optional<Received> ack = probe.wait_for(
      [](const session::FirmwareMessage& message) {
        return std::holds_alternative<proto::SpeedModeAck>(message);
      },
      probe.options().reply_timeout_ms, from);
  if (!ack) {
    return "no SpeedModeAck within " + std::to_string(probe.options().reply_timeout_ms) +
           " ms of SpeedMode " + (enabled ? "on" : "off");
  }
  if (std::get<proto::SpeedModeAck>(ack->inbound.message).enabled != enabled) {
    return std::string("SpeedModeAck reports the other state than requested (") +
           (enabled ? "on" : "off") + ")";
  }
  return std::nullopt;
}

Failure speed_mode_refusals(Probe& probe, SuiteState& suite) {
  const session::Queued velocity = probe.send(proto::MotorVelocity{suite.motor, 300});
  if (Failure f = expect_ack(probe, id_of<proto::MotorVelocity>(), velocity,
                             proto::Error::NotAllowedInSpeedMode, "MotorVelocity in Speed Mode")) {
    return f;
  }
  const session::Queued position = probe.send(proto::MotorPosition{suite.motor, 1000, 0});
  if (Failure f = expect_ack(probe, id_of<proto::MotorPosition>(), position,
                             proto::Error::NotAllowedInSpeedMode, "MotorPosition in Speed Mode")) {
    return f;
  }
  const session::Queued pwm = probe.send(proto::MotorPwm{suite.motor, 120});
  if (Failure f =
          expect_no_refusal(probe, id_of<proto::MotorPwm>(), pwm, "MotorPwm in Speed Mode")) {
    return f;
  }
  return expect_mode(probe, suite.motor, proto::MotorMode::Pwm, probe.options().reply_timeout_ms,
                     "MotorPwm in Speed Mode");
}

}  // namespace

Failure check_speed_mode(Probe& probe, SuiteState& suite) {
  if ((suite.hello_reply.capabilities & proto::capability::kSpeedMode) == 0) {
    return std::string("the firmware does not advertise the Speed Mode capability");
  }
  if (Failure f = expect_speed_mode_ack(probe, true)) {
    return f;
  }
  if (Failure f = expect_status_flag(probe, proto::status_flag::kSpeedModeActive, true,
                                     probe.options().reply_timeout_ms + 100U, "Speed Mode on")) {
    return f;
  }
  const Failure refusals = speed_mode_refusals(probe, suite);
  // Off again whatever happened, so the checks after this one start from normal mode.
  const Failure off = expect_speed_mode_ack(probe, false);
  return refusals ? refusals : off;
}

Failure check_emergency_stop(Probe& probe, SuiteState& suite) {
  probe.send(proto::MotorPwm{suite.motor, 120});
  if (Failure f = expect_mode(probe, suite.motor, proto::MotorMode::Pwm,
                              probe.options().reply_timeout_ms, "MotorPwm before the stop")) {
    return f;
  }
  const session::Queued engage = probe.send(proto::EmergencyStop{true});
  if (Failure f = expect_ack(probe, id_of<proto::EmergencyStop>(), engage, proto::Error::Ok,
                             "EmergencyStop engage")) {
    return f;
  }
  if (Failure f = expect_mode(probe, suite.motor, proto::MotorMode::Off,
                              probe.options().reply_timeout_ms, "emergency stop engaged")) {
    return f;
  }
  if (Failure f =
          expect_status_flag(probe, proto::status_flag::kEmergencyStopActive, true,
                             probe.options().reply_timeout_ms + 100U, "emergency stop engaged")) {
    return f;
  }
  const session::Queued refused = probe.send(proto::MotorPwm{suite.motor, 120});
  const Failure latched = expect_ack(probe, id_of<proto::MotorPwm>(), refused,
                                     proto::Error::EmergencyStopActive, "MotorPwm while latched");
  // Cleared whatever happened, so the checks after this one can drive.
  const session::Queued clear = probe.send(proto::EmergencyStop{false});
  if (Failure f = expect_ack(probe, id_of<proto::EmergencyStop>(), clear, proto::Error::Ok,
                             "EmergencyStop clear")) {
    return f;
  }
  if (latched) {
    return latched;
  }
  probe.send(proto::MotorPwm{suite.motor, 120});
  return expect_mode(probe, suite.motor, proto::MotorMode::Pwm, probe.options().reply_timeout_ms,
                     "MotorPwm after the latch was cleared");
}

Failure check_resync_after_corruption(Probe& probe, SuiteState&) {
  const std::size_t from = probe.mark();
  if (probe.link().medium() == transport::Medium::kByteStream) {
    // A frame that cannot be valid (bad COBS, bad CRC), ended by a delimiter; the next frame
    // must be received as if nothing happened.
    const std::array<std::uint8_t, 9> garbage{0x05, 0x13, 0x37, 0xFF, 0x42, 0x99, 0x07, 0x21, 0x00};
    probe.write_raw_bytes(garbage);
  } else {
    // A Hello frame of the wrong length: rejected, and the next frame is taken normally.
    proto::CanFrame frame;
    frame.id = proto::can_identifier(id_of<proto::Hello>(), proto::kDefaultNodeId);
    frame.len = 8;
    probe.write_raw_frame(frame);
  }
  const session::Queued hello = probe.send(proto::Hello{proto::kProtocolVersion});
  if (Failure f = expect_ack(probe, id_of<proto::Hello>(), hello, proto::Error::Ok,
                             "Hello right after a corrupted frame")) {
    return f;
  }
  // The firmware reports its receive counters at 1 Hz: the rejected frame must show.
  const std::optional<Received> statistics = probe.wait_for(
      [](const session::FirmwareMessage& message) {
        const auto* s = std::get_if<proto::LinkStatistics>(&message);
        return s != nullptr && s->frames_rejected > 0;
      },
      1100U + probe.options().reply_timeout_ms, from);
  if (!statistics) {
    return std::string("LinkStatistics did not count the corrupted frame as rejected within 1.1 s");
  }
  return std::nullopt;
}

}  // namespace hil::bench::conformance::detail
