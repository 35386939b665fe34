#include <sstream>

#include "conformance_checks.hpp"

namespace hil::bench::conformance::detail {

namespace proto = hil::protocol;

Failure expect_ack(Probe& probe, std::uint8_t id, const session::Queued& queued,
                   proto::Error expected, const std::string& what) {
  if (queued.error != proto::Error::Ok) {
    return what + ": the suite could not encode its own message (" +
           std::string(proto::to_string(queued.error)) + ")";
  }
  const std::optional<proto::Ack> ack =
      probe.wait_for_ack(id, queued, probe.options().reply_timeout_ms, probe.mark());
  if (!ack) {
    return what + ": no Ack within " + std::to_string(probe.options().reply_timeout_ms) +
           " ms, expected " + std::string(proto::to_string(expected));
  }
  if (ack->result != expected) {
    return what + ": Ack says " + std::string(proto::to_string(ack->result)) + ", expected " +
           std::string(proto::to_string(expected));
  }
  return std::nullopt;
}

Failure expect_no_refusal(Probe& probe, std::uint8_t id, const session::Queued& queued,
                          const std::string& what) {
  const std::optional<proto::Ack> ack =
      probe.wait_for_ack(id, queued, probe.options().reply_timeout_ms, probe.mark());
  if (ack && ack->result != proto::Error::Ok) {
    return what + ": refused with " + std::string(proto::to_string(ack->result));
  }
  return std::nullopt;
}

std::optional<proto::MotorMode> latest_mode(const Probe& probe, std::uint8_t motor,
                                            std::size_t from) {
  std::optional<proto::MotorMode> mode;
  for (const proto::MotorTelemetry& telemetry : all_of<proto::MotorTelemetry>(probe, from)) {
    if (telemetry.motor == motor) {
      mode = telemetry.mode;
    }
  }
  return mode;
}

Failure expect_mode(Probe& probe, std::uint8_t motor, proto::MotorMode mode, std::uint32_t ms,
                    const std::string& what) {
  const std::size_t from = probe.mark();
  const bool found = probe
                         .wait_for(
                             [&](const session::FirmwareMessage& message) {
                               const auto* t = std::get_if<proto::MotorTelemetry>(&message);
                               return t != nullptr && t->motor == motor && t->mode == mode;
                             },
                             ms, from)
                         .has_value();
  if (found) {
    return std::nullopt;
  }
  const std::optional<proto::MotorMode> seen = latest_mode(probe, motor, from);
  return what + ": motor " + std::to_string(motor) + " did not report mode " + mode_name(mode) +
         " within " + std::to_string(ms) + " ms (" +
         (seen ? "it reports " + mode_name(*seen) : std::string("no telemetry of it")) + ")";
}

Failure expect_status_flag(Probe& probe, std::uint8_t flag, bool set, std::uint32_t ms,
                           const std::string& what) {
  const std::size_t from = probe.mark();
  const bool found = probe
                         .wait_for(
                             [&](const session::FirmwareMessage& message) {
                               const auto* s = std::get_if<proto::FirmwareStatus>(&message);
                               return s != nullptr && ((s->flags & flag) != 0) == set;
                             },
                             ms, from)
                         .has_value();
  if (found) {
    return std::nullopt;
  }
  const auto statuses = all_of<proto::FirmwareStatus>(probe, from);
  return what + ": no FirmwareStatus with flag " + flags_text(flag) + (set ? " set" : " clear") +
         " within " + std::to_string(ms) + " ms (" +
         (statuses.empty() ? std::string("no status at all")
                           : "last flags: " + flags_text(statuses.back().flags)) +
         ")";
}

std::string mode_name(proto::MotorMode mode) {
  switch (mode) {
    case proto::MotorMode::Off:
      return "Off";
    case proto::MotorMode::Brake:
      return "Brake";
    case proto::MotorMode::Pwm:
      return "Pwm";
    case proto::MotorMode::Velocity:
      return "Velocity";
    case proto::MotorMode::Position:
      return "Position";
  }
  return "mode " + std::to_string(static_cast<int>(mode));
}

std::string flags_text(std::uint8_t flags) {
  namespace flag = proto::status_flag;
  static constexpr std::pair<std::uint8_t, const char*> kNames[] = {
      {flag::kLinkWatchdogTripped, "LinkWatchdogTripped"},
      {flag::kVersionNotAgreed, "VersionNotAgreed"},
      {flag::kInvalidCommand, "InvalidCommand"},
      {flag::kBemfCycleOverrun, "BemfCycleOverrun"},
      {flag::kEmergencyStopActive, "EmergencyStopActive"},
      {flag::kSpeedModeActive, "SpeedModeActive"},
  };
  std::string text;
  for (const auto& [bit, name] : kNames) {
    if ((flags & bit) != 0) {
      text += text.empty() ? name : std::string("|") + name;
    }
  }
  return text.empty() ? "none" : text;
}

void coast_all(Probe& probe, const SuiteState& suite) {
  const std::uint8_t motors = suite.agreed ? suite.hello_reply.motor_count : proto::kMotorCount;
  for (std::uint8_t port = 0; port < motors; ++port) {
    probe.send(proto::MotorStop{port, false});
  }
}

}  // namespace hil::bench::conformance::detail
