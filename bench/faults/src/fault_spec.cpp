#include "hil/bench/faults/fault_spec.hpp"

#include <cmath>
#include <cstdio>

#include "hil/emulator/firmware/hardware.hpp"

namespace hil::bench::faults {
namespace {

// The plant's wheel order has at most four driven wheels (mecanum FL, FR, BL, BR).
constexpr std::uint8_t kMaxWheels = 4;

using Params = std::vector<FaultParameter>;
using Problem = std::optional<std::string>;

std::string_view name_of(const BitErrors&) { return "bit_errors"; }
std::string_view name_of(const DropBytes&) { return "drop_bytes"; }
std::string_view name_of(const DropFrames&) { return "drop_frames"; }
std::string_view name_of(const Duplicates&) { return "duplicates"; }
std::string_view name_of(const Reorder&) { return "reorder"; }
std::string_view name_of(const Delay&) { return "delay"; }
std::string_view name_of(const Disconnect&) { return "disconnect"; }
std::string_view name_of(const Garbage&) { return "garbage"; }
std::string_view name_of(const PortsSwapped&) { return "ports_swapped"; }
std::string_view name_of(const MotorReversed&) { return "motor_reversed"; }
std::string_view name_of(const WheelBlocked&) { return "wheel_blocked"; }
std::string_view name_of(const MotorDead&) { return "motor_dead"; }
std::string_view name_of(const BemfGlitches&) { return "bemf_glitches"; }
std::string_view name_of(const NoiseScale&) { return "noise_scale"; }
std::string_view name_of(const ImuBias&) { return "imu_bias"; }
std::string_view name_of(const ImuSignError&) { return "imu_sign_error"; }
std::string_view name_of(const BatterySag&) { return "battery_sag"; }
std::string_view name_of(const LowFrictionPatch&) { return "low_friction_patch"; }
std::string_view name_of(const FirmwareReset&) { return "firmware_reset"; }
std::string_view name_of(const WatchdogTrip&) { return "watchdog_trip"; }

template <class T>
double num(T value) {
  return static_cast<double>(value);
}

Params params_of(const BitErrors& f) { return {{"rate_per_bit", f.rate_per_bit, "1/bit"}}; }
Params params_of(const DropBytes& f) { return {{"probability", f.probability, ""}}; }
Params params_of(const DropFrames& f) { return {{"probability", f.probability, ""}}; }
Params params_of(const Duplicates& f) { return {{"probability", f.probability, ""}}; }
Params params_of(const Reorder& f) {
  return {{"probability", f.probability, ""}, {"hold", num(f.hold_us), "us"}};
}
Params params_of(const Delay& f) {
  return {{"delay", num(f.delay_us), "us"}, {"jitter", num(f.jitter_us), "us"}};
}
Params params_of(const Disconnect&) { return {}; }
Params params_of(const Garbage& f) {
  return {{"probability", f.probability, ""}, {"max_bytes", num(f.max_bytes), "bytes"}};
}
Params params_of(const PortsSwapped& f) {
  return {{"port_a", num(f.port_a), "port"}, {"port_b", num(f.port_b), "port"}};
}
Params params_of(const MotorReversed& f) { return {{"port", num(f.port), "port"}}; }
Params params_of(const WheelBlocked& f) { return {{"wheel", num(f.wheel), "wheel"}}; }
Params params_of(const MotorDead& f) { return {{"port", num(f.port), "port"}}; }
Params params_of(const BemfGlitches& f) {
  return {{"probability_per_sample", f.probability_per_sample, ""}};
}
Params params_of(const NoiseScale& f) { return {{"factor", f.factor, ""}}; }
Params params_of(const ImuBias& f) {
  return {{"yaw_rate_bias", f.yaw_rate_bias_rad_s, "rad/s"}};
}
Params params_of(const ImuSignError&) { return {}; }
Params params_of(const BatterySag& f) {
  return {{"voltage_drop", f.voltage_drop_v, "V"},
          {"extra_resistance", f.extra_resistance_ohm, "ohm"}};
}
Params params_of(const LowFrictionPatch&) { return {}; }
Params params_of(const FirmwareReset&) { return {}; }
Params params_of(const WatchdogTrip&) { return {}; }

Problem probability_problem(std::string_view kind, std::string_view param, double p) {
  if (std::isfinite(p) && p >= 0.0 && p <= 1.0) {
    return std::nullopt;
  }
  return std::string(kind) + ": " + std::string(param) + " = " + std::to_string(p) +
         " is not a probability; give a value from 0 to 1";
}

Problem port_problem(std::string_view kind, std::string_view param, std::uint8_t port) {
  if (port < emulator::firmware::kMotorPorts) {
    return std::nullopt;
  }
  return std::string(kind) + ": " + std::string(param) + " = " + std::to_string(port) +
         " is not a motor port; give 0 to " + std::to_string(emulator::firmware::kMotorPorts - 1);
}

Problem problem_of(const BitErrors& f) {
  return probability_problem("bit_errors", "rate_per_bit", f.rate_per_bit);
}
Problem problem_of(const DropBytes& f) {
  return probability_problem("drop_bytes", "probability", f.probability);
}
Problem problem_of(const DropFrames& f) {
  return probability_problem("drop_frames", "probability", f.probability);
}
Problem problem_of(const Duplicates& f) {
  return probability_problem("duplicates", "probability", f.probability);
}
Problem problem_of(const Reorder& f) {
  if (auto p = probability_problem("reorder", "probability", f.probability)) {
    return p;
  }
  if (f.probability > 0.0 && f.hold_us == 0) {
    return std::string("reorder: hold = 0 us cannot let later units overtake; give the time a "
                       "held unit waits, e.g. 5 ms");
  }
  return std::nullopt;
}
Problem problem_of(const Delay&) { return std::nullopt; }
Problem problem_of(const Disconnect&) { return std::nullopt; }
Problem problem_of(const Garbage& f) {
  if (auto p = probability_problem("garbage", "probability", f.probability)) {
    return p;
  }
  if (f.max_bytes == 0) {
    return std::string("garbage: max_bytes = 0 inserts nothing; give at least 1");
  }
  return std::nullopt;
}
Problem problem_of(const PortsSwapped& f) {
  if (auto p = port_problem("ports_swapped", "port_a", f.port_a)) {
    return p;
  }
  if (auto p = port_problem("ports_swapped", "port_b", f.port_b)) {
    return p;
  }
  if (f.port_a == f.port_b) {
    return "ports_swapped: port_a and port_b are both " + std::to_string(f.port_a) +
           "; give two different ports";
  }
  return std::nullopt;
}
Problem problem_of(const MotorReversed& f) { return port_problem("motor_reversed", "port", f.port); }
Problem problem_of(const WheelBlocked& f) {
  if (f.wheel < kMaxWheels) {
    return std::nullopt;
  }
  return "wheel_blocked: wheel = " + std::to_string(f.wheel) +
         " is not a wheel; give 0 to 3 in the plant's wheel order (mecanum FL, FR, BL, BR; "
         "differential left, right)";
}
Problem problem_of(const MotorDead& f) { return port_problem("motor_dead", "port", f.port); }
Problem problem_of(const BemfGlitches& f) {
  return probability_problem("bemf_glitches", "probability_per_sample", f.probability_per_sample);
}
Problem problem_of(const NoiseScale& f) {
  if (std::isfinite(f.factor) && f.factor >= 0.0) {
    return std::nullopt;
  }
  return "noise_scale: factor = " + std::to_string(f.factor) +
         " must be a finite value >= 0 (1 leaves the noise as configured)";
}
Problem problem_of(const ImuBias& f) {
  if (std::isfinite(f.yaw_rate_bias_rad_s)) {
    return std::nullopt;
  }
  return std::string("imu_bias: yaw_rate_bias must be a finite number of rad/s");
}
Problem problem_of(const ImuSignError&) { return std::nullopt; }
Problem problem_of(const BatterySag& f) {
  if (!std::isfinite(f.voltage_drop_v) || f.voltage_drop_v < 0.0) {
    return "battery_sag: voltage_drop = " + std::to_string(f.voltage_drop_v) +
           " must be >= 0 V (a sag lowers the voltage)";
  }
  if (!std::isfinite(f.extra_resistance_ohm) || f.extra_resistance_ohm < 0.0) {
    return "battery_sag: extra_resistance = " + std::to_string(f.extra_resistance_ohm) +
           " must be >= 0 ohm";
  }
  return std::nullopt;
}
Problem problem_of(const LowFrictionPatch&) { return std::nullopt; }
Problem problem_of(const FirmwareReset&) { return std::nullopt; }
Problem problem_of(const WatchdogTrip&) { return std::nullopt; }

// Calls `f` with the innermost alternative of a FaultSpec.
template <class F>
decltype(auto) visit_kind(const FaultSpec& spec, F&& f) {
  return std::visit(
      [&](const auto& group) -> decltype(auto) {
        using Group = std::decay_t<decltype(group)>;
        if constexpr (std::is_same_v<Group, LinkFault>) {
          return std::visit(f, group.kind);
        } else {
          return std::visit(f, group);
        }
      },
      spec);
}

template <class Variant, class Out, std::size_t... I>
void append_defaults(Out& out, std::index_sequence<I...>) {
  if constexpr (std::is_same_v<Variant, LinkFaultKind>) {
    (out.push_back(FaultSpec{LinkFault{LinkDirection::kBoth, std::variant_alternative_t<I, Variant>{}}}),
     ...);
  } else {
    (out.push_back(FaultSpec{Variant{std::variant_alternative_t<I, Variant>{}}}), ...);
  }
}

template <class Variant>
void append_defaults(std::vector<FaultSpec>& out) {
  append_defaults<Variant>(out, std::make_index_sequence<std::variant_size_v<Variant>>{});
}

std::string format_value(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

}  // namespace

std::string_view fault_kind_name(const FaultSpec& spec) {
  return visit_kind(spec, [](const auto& kind) { return name_of(kind); });
}

std::string_view link_direction_name(LinkDirection direction) {
  switch (direction) {
    case LinkDirection::kHostToFirmware:
      return "host_to_fw";
    case LinkDirection::kFirmwareToHost:
      return "fw_to_host";
    case LinkDirection::kBoth:
      return "both";
  }
  return "both";
}

std::vector<FaultParameter> fault_parameters(const FaultSpec& spec) {
  return visit_kind(spec, [](const auto& kind) { return params_of(kind); });
}

std::string describe(const FaultSpec& spec) {
  std::string text(fault_kind_name(spec));
  text += '(';
  bool first = true;
  if (const auto* link = std::get_if<LinkFault>(&spec)) {
    text += "direction=";
    text += link_direction_name(link->direction);
    first = false;
  }
  for (const FaultParameter& p : fault_parameters(spec)) {
    if (!first) {
      text += ", ";
    }
    first = false;
    text += p.name;
    text += '=';
    text += format_value(p.value);
  }
  text += ')';
  return text;
}

std::optional<std::string> validation_error(const FaultSpec& spec) {
  return visit_kind(spec, [](const auto& kind) { return problem_of(kind); });
}

std::vector<FaultSpec> every_fault_kind() {
  std::vector<FaultSpec> all;
  append_defaults<LinkFaultKind>(all);
  append_defaults<PlantFault>(all);
  append_defaults<FirmwareFault>(all);
  return all;
}

}  // namespace hil::bench::faults
