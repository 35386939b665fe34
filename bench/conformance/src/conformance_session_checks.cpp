// The session rules of protocol/SPEC.md section 3 around the handshake: what flows before the
// versions agree, the watchdog's timeout before any Heartbeat, a later Hello that revokes the
// agreement, and the Heartbeat accepted before the handshake. They run before the handshake
// check, in this order, because each needs a board that has not yet seen what a later one sends.
#include "conformance_checks.hpp"
#include "hil/protocol/descriptor.hpp"

namespace hil::bench::conformance::detail {

namespace proto = hil::protocol;

namespace {

// SPEC section 3: the watchdog's timeout until a Heartbeat states one.
constexpr std::uint32_t kDefaultWatchdogMs = 500;
// Status goes out at 10 Hz: 350 ms sees at least three.
constexpr std::uint32_t kUnagreedWindowMs = 350;

bool allowed_before_agreement(const session::FirmwareMessage& message) {
  return std::holds_alternative<proto::FirmwareStatus>(message) ||
         std::holds_alternative<proto::HelloReply>(message) ||
         std::holds_alternative<proto::Ack>(message);
}

std::string message_name(const session::FirmwareMessage& message) {
  return std::visit(
      [](const auto& m) {
        const proto::MessageDescriptor* info = proto::find_message(id_of<std::decay_t<decltype(m)>>());
        return info != nullptr ? std::string(info->name) : std::string("an unknown message");
      },
      message);
}

// The first message since `from` that a board must not send while the versions disagree.
std::optional<std::string> forbidden_since(const Probe& probe, std::size_t from,
                                           std::uint64_t after_us) {
  for (std::size_t i = from; i < probe.received().size(); ++i) {
    const Received& r = probe.received()[i];
    if (r.at_us >= after_us && !allowed_before_agreement(r.inbound.message)) {
      return message_name(r.inbound.message);
    }
  }
  return std::nullopt;
}

}  // namespace

Failure check_only_status_before_agreement(Probe& probe, SuiteState&) {
  const std::size_t from = probe.mark();
  probe.wait_ms(kUnagreedWindowMs);
  if (std::optional<std::string> name = forbidden_since(probe, from, 0)) {
    return "the firmware sent " + *name + " before the versions agreed (only FirmwareStatus, " +
           "HelloReply and Ack may flow)";
  }
  if (all_of<proto::FirmwareStatus>(probe, from).size() < 3) {
    return "fewer than 3 FirmwareStatus in " + std::to_string(kUnagreedWindowMs) +
           " ms before the versions agreed (10 Hz from boot, agreed or not)";
  }
  return std::nullopt;
}

Failure check_default_watchdog_timeout(Probe& probe, SuiteState& suite) {
  const session::Queued hello = probe.send(proto::Hello{proto::kProtocolVersion});
  if (Failure f = expect_ack(probe, id_of<proto::Hello>(), hello, proto::Error::Ok,
                             "Hello with the firmware's version")) {
    return f;
  }
  const std::uint64_t fed_us = probe.now_us();
  probe.send(proto::MotorPwm{suite.motor, 120});
  if (Failure f = expect_mode(probe, suite.motor, proto::MotorMode::Pwm,
                              probe.options().reply_timeout_ms, "MotorPwm 120, no Heartbeat yet")) {
    return f;
  }
  const std::size_t from = probe.mark();
  if (Failure f = expect_mode(probe, suite.motor, proto::MotorMode::Off,
                              2U * kDefaultWatchdogMs, "link silent, no Heartbeat ever sent")) {
    return *f + " (a board that got a Heartbeat since power-up keeps that timeout: power-cycle it)";
  }
  std::uint64_t off_us = probe.now_us();
  for (std::size_t i = from; i < probe.received().size(); ++i) {
    const auto* t = std::get_if<proto::MotorTelemetry>(&probe.received()[i].inbound.message);
    if (t != nullptr && t->motor == suite.motor && t->mode == proto::MotorMode::Off) {
      off_us = probe.received()[i].at_us;
      break;
    }
  }
  // The board was fed no earlier than the MotorPwm left, so a conforming one stops at 500 ms or
  // later; 5 ms below covers the millisecond rounding of both ends. Above, one reply timeout
  // covers the telemetry period and the link's latency.
  const std::uint64_t after_ms = (off_us - fed_us) / 1000U;
  if (after_ms + 5U < kDefaultWatchdogMs ||
      after_ms > kDefaultWatchdogMs + probe.options().reply_timeout_ms) {
    return "the motor stopped " + std::to_string(after_ms) + " ms after the last host record, " +
           "expected the 500 ms timeout that holds until a Heartbeat states one";
  }
  return std::nullopt;
}

Failure check_later_hello_revokes(Probe& probe, SuiteState& suite) {
  probe.keep_alive(true);
  probe.send(proto::MotorPwm{suite.motor, 120});
  if (Failure f = expect_mode(probe, suite.motor, proto::MotorMode::Pwm,
                              probe.options().reply_timeout_ms, "MotorPwm 120 while agreed")) {
    return f;
  }
  const auto wrong_version = static_cast<std::uint8_t>(proto::kProtocolVersion + 1);
  const session::Queued hello = probe.send(proto::Hello{wrong_version});
  if (Failure f = expect_ack(probe, id_of<proto::Hello>(), hello, proto::Error::VersionNotAgreed,
                             "a later Hello with version " + std::to_string(wrong_version))) {
    return f;
  }
  const std::uint64_t revoked_us = probe.now_us();
  const std::size_t from = probe.mark();
  if (Failure f = expect_status_flag(probe, proto::status_flag::kVersionNotAgreed, true,
                                     probe.options().reply_timeout_ms + 100U,
                                     "status after the revoking Hello")) {
    return f;
  }
  probe.wait_ms(kUnagreedWindowMs);
  // Telemetry already on its way when the Ack was read may still arrive for a reply timeout.
  if (std::optional<std::string> name =
          forbidden_since(probe, from, revoked_us + 1000U * probe.options().reply_timeout_ms)) {
    return "the firmware still sends " + *name + " after a Hello of another version";
  }
  const session::Queued pwm = probe.send(proto::MotorPwm{suite.motor, 120});
  return expect_ack(probe, id_of<proto::MotorPwm>(), pwm, proto::Error::VersionNotAgreed,
                    "MotorPwm after the agreement was revoked");
}

Failure check_heartbeat_before_handshake(Probe& probe, SuiteState&) {
  const session::Queued heartbeat =
      probe.send(proto::Heartbeat{probe.options().watchdog_timeout_ms});
  return expect_ack(probe, id_of<proto::Heartbeat>(), heartbeat, proto::Error::Ok,
                    "Heartbeat before the versions agree");
}

}  // namespace hil::bench::conformance::detail
