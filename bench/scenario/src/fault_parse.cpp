// The fault timeline: one entry per fault, `kind` plus the parameters docs/faults.md lists (with
// the same names and defaults), a start (`at`, or `at_step` plus `offset`) and an optional
// `duration`. faults::validation_error() decides which parameter values are valid.
#include <cmath>

#include "hil/bench/faults/applier.hpp"
#include "parse.hpp"

namespace hil::bench::scenario::detail {
namespace {

namespace f = faults;

std::uint64_t to_us(double seconds) { return static_cast<std::uint64_t>(std::llround(seconds * 1e6)); }

std::uint8_t port_of(Fields& entry, const char* key, std::uint8_t fallback) {
  return static_cast<std::uint8_t>(entry.integer(key, 0, kPorts - 1, fallback));
}

std::uint64_t micros(Fields& entry, const char* key, std::uint64_t fallback) {
  return static_cast<std::uint64_t>(
      entry.whole_quantity(key, "us", 0, 3'600'000'000, static_cast<std::int64_t>(fallback)));
}

f::LinkFaultKind parse_link_kind(const std::string& kind, Fields& e) {
  if (kind == "bit_errors") return f::BitErrors{e.number("rate_per_bit", Range::non_negative, f::BitErrors{}.rate_per_bit)};
  if (kind == "drop_bytes") return f::DropBytes{e.number("probability", Range::non_negative, f::DropBytes{}.probability)};
  if (kind == "drop_frames") return f::DropFrames{e.number("probability", Range::non_negative, f::DropFrames{}.probability)};
  if (kind == "duplicates") return f::Duplicates{e.number("probability", Range::non_negative, f::Duplicates{}.probability)};
  if (kind == "reorder") {
    const f::Reorder d;
    return f::Reorder{e.number("probability", Range::non_negative, d.probability), micros(e, "hold", d.hold_us)};
  }
  if (kind == "delay") {
    const f::Delay d;
    return f::Delay{micros(e, "delay", d.delay_us), micros(e, "jitter", d.jitter_us)};
  }
  if (kind == "garbage") {
    const f::Garbage d;
    return f::Garbage{e.number("probability", Range::non_negative, d.probability),
                      static_cast<std::uint32_t>(e.integer("max_bytes", 0, 4096, d.max_bytes))};
  }
  return f::Disconnect{};
}

std::optional<f::PlantFault> parse_plant(const std::string& kind, Fields& e) {
  if (kind == "ports_swapped") {
    const f::PortsSwapped d;
    return f::PortsSwapped{port_of(e, "port_a", d.port_a), port_of(e, "port_b", d.port_b)};
  }
  if (kind == "motor_reversed") return f::MotorReversed{port_of(e, "port", 0)};
  if (kind == "motor_dead") return f::MotorDead{port_of(e, "port", 0)};
  if (kind == "wheel_blocked") {
    return f::WheelBlocked{static_cast<std::uint8_t>(e.integer("wheel", 0, f::kFaultMaxWheels - 1, 0))};
  }
  if (kind == "bemf_glitches") {
    return f::BemfGlitches{e.number("probability_per_sample", Range::non_negative,
                                    f::BemfGlitches{}.probability_per_sample)};
  }
  if (kind == "noise_scale") return f::NoiseScale{e.number("factor", Range::non_negative, f::NoiseScale{}.factor)};
  if (kind == "imu_bias") {
    return f::ImuBias{e.quantity("yaw_rate_bias", "rad/s", Range::any, f::ImuBias{}.yaw_rate_bias_rad_s)};
  }
  if (kind == "imu_sign_error") return f::ImuSignError{};
  if (kind == "battery_sag") {
    const f::BatterySag d;
    return f::BatterySag{e.quantity("voltage_drop", "V", Range::non_negative, d.voltage_drop_v),
                         e.quantity("extra_resistance", "ohm", Range::non_negative, d.extra_resistance_ohm)};
  }
  if (kind == "low_friction_patch") return f::LowFrictionPatch{};
  return std::nullopt;
}

// Every kind the engine knows, by the file-facing name faults::fault_kind_name() gives it.
std::string kind_list() {
  std::string listed;
  for (const f::FaultSpec& spec : f::every_fault_kind()) {
    listed += (listed.empty() ? "" : ", ") + std::string(f::fault_kind_name(spec));
  }
  return listed;
}

bool is_link_kind(const std::string& kind) {
  for (const f::FaultSpec& spec : f::every_fault_kind()) {
    if (std::holds_alternative<f::LinkFault>(spec) && f::fault_kind_name(spec) == kind) return true;
  }
  return false;
}

f::FaultSpec parse_spec(Fields& e) {
  const std::string kind = e.text("kind");
  bool known = false;
  for (const f::FaultSpec& spec : f::every_fault_kind()) known = known || f::fault_kind_name(spec) == kind;
  if (!known) e.fail("kind", "'" + kind + "' is not a fault kind; use one of " + kind_list());
  if (is_link_kind(kind)) {
    const std::string direction =
        e.choice("direction", {"host_to_fw", "fw_to_host", "both"}, std::string("both"));
    const f::LinkDirection dir = direction == "host_to_fw"   ? f::LinkDirection::kHostToFirmware
                                 : direction == "fw_to_host" ? f::LinkDirection::kFirmwareToHost
                                                             : f::LinkDirection::kBoth;
    f::LinkFault fault;
    fault.direction = dir;
    fault.kind = parse_link_kind(kind, e);
    return fault;
  }
  if (std::optional<f::PlantFault> plant = parse_plant(kind, e)) return *plant;
  if (kind == "firmware_reset") return f::FirmwareFault{f::FirmwareReset{}};
  return f::FirmwareFault{f::WatchdogTrip{}};
}

// Every parameter name of every kind is a documented key of a fault entry.
void accept_every_parameter(Fields& e) {
  e.document("direction");
  for (const f::FaultSpec& spec : f::every_fault_kind()) {
    for (const f::FaultParameter& parameter : f::fault_parameters(spec)) {
      if (parameter.unit != "enum") e.document(std::string(parameter.name));
    }
  }
}

f::FaultEntry parse_entry(Fields& e) {
  f::FaultEntry entry;
  entry.spec = parse_spec(e);
  if (const std::optional<std::string> problem = f::validation_error(entry.spec)) {
    e.fail("kind", *problem);
  }
  if (e.has("at") && e.has("at_step")) {
    e.fail("at_step", "give either 'at' (a time) or 'at_step' (a step name, with 'offset'), not both");
  }
  if (e.has("at_step")) {
    entry.start.step = e.text("at_step");
    entry.start.offset_us = to_us(e.quantity("offset", "s", Range::non_negative, 0.0));
  } else {
    entry.start.offset_us = to_us(e.quantity("at", "s", Range::non_negative, 0.0));
    if (e.has("offset")) e.fail("offset", "only goes with 'at_step'; add the offset to 'at' instead");
  }
  e.accept("at");
  e.accept("at_step");
  e.accept("offset");
  if (e.has("duration")) entry.duration_us = to_us(e.quantity("duration", "s", Range::non_negative));
  e.accept("duration");
  accept_every_parameter(e);
  return entry;
}

}  // namespace

faults::FaultTimeline parse_faults(Fields& root) {
  faults::FaultTimeline timeline;
  for (Fields& e : root.items("faults")) {
    timeline.push_back(parse_entry(e));
    e.finish();
  }
  return timeline;
}

}  // namespace hil::bench::scenario::detail
