#pragma once
// What a fault does: one value type per fault kind, with its parameters in named units and the
// defaults docs/faults.md lists. Faults are data: the scheduler decides when, the link channels
// and the FaultApplier decide how.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace hil::bench::faults {

// ---- link faults (applied by SerialFaultChannel / CanFaultChannel) ----

// Each transmitted data bit is flipped with this probability (CAN: the frame is then rejected
// by the bus and retransmitted, see CanFaultChannel).
struct BitErrors {
  double rate_per_bit = 1.0e-4;
};
// Each byte is lost with this probability (serial: the byte vanishes from the stream; CAN: the
// frame arrives short, fails its CRC and is handled like a bit error).
struct DropBytes {
  double probability = 0.01;
};
// Each unit (a serial write chunk or a CAN frame) is lost whole with this probability.
struct DropFrames {
  double probability = 0.01;
};
// Each unit is delivered twice with this probability, the copy right after the original.
struct Duplicates {
  double probability = 0.01;
};
// Each unit is held back by hold_us with this probability, so later units overtake it. Without
// this fault a channel is FIFO whatever the delay and jitter.
struct Reorder {
  double probability = 0.05;
  std::uint64_t hold_us = 5000;
};
// Every unit is delivered delay_us plus a uniform draw in [0, jitter_us] after it was sent.
struct Delay {
  std::uint64_t delay_us = 20000;
  std::uint64_t jitter_us = 0;
};
// Nothing passes while active: units sent during the window and units still in flight when it
// opens are lost. Traffic resumes when the window closes.
struct Disconnect {};
// With this probability per unit, 1..max_bytes random bytes are inserted before it (CAN: packed
// into frames of up to 8 bytes with random standard identifiers).
struct Garbage {
  double probability = 0.01;
  std::uint32_t max_bytes = 16;
};

using LinkFaultKind =
    std::variant<BitErrors, DropBytes, DropFrames, Duplicates, Reorder, Delay, Disconnect, Garbage>;

enum class LinkDirection : std::uint8_t {
  kHostToFirmware,
  kFirmwareToHost,
  kBoth,
};

struct LinkFault {
  LinkDirection direction = LinkDirection::kBoth;
  LinkFaultKind kind;
};

// ---- plant faults (applied through FaultApplier::apply(const PlantFaultState&)) ----

// The two ports' motor cables are exchanged at the board.
struct PortsSwapped {
  std::uint8_t port_a = 0;
  std::uint8_t port_b = 1;
};
// The motor on `port` has its leads swapped (on top of the plant's wiring polarity).
struct MotorReversed {
  std::uint8_t port = 0;
};
// The wheel (plant wheel order: mecanum FL, FR, BL, BR; differential left, right) cannot turn.
struct WheelBlocked {
  std::uint8_t wheel = 0;
};
// The motor on `port` is an open circuit: no torque, no back-EMF.
struct MotorDead {
  std::uint8_t port = 0;
};
// Each BEMF sample is a random full-range value with this probability (added to the plant's).
struct BemfGlitches {
  double probability_per_sample = 0.01;
};
// Every sensor noise of the plant is multiplied by `factor`.
struct NoiseScale {
  double factor = 2.0;
};
// The IMU's yaw rate gains this bias (CCW positive), so its heading drifts.
struct ImuBias {
  double yaw_rate_bias_rad_s = 0.01;
};
// The IMU's yaw axis is reported negated (a mounting matrix with the wrong sign).
struct ImuSignError {};
// The battery's open-circuit voltage drops and its internal resistance grows.
struct BatterySag {
  double voltage_drop_v = 0.5;
  double extra_resistance_ohm = 0.0;
};
// The map's low-friction patches take effect only while a fault of this kind is active.
struct LowFrictionPatch {};

using PlantFault = std::variant<PortsSwapped, MotorReversed, WheelBlocked, MotorDead, BemfGlitches,
                                NoiseScale, ImuBias, ImuSignError, BatterySag, LowFrictionPatch>;

// ---- firmware faults (applied through FaultApplier::apply(const FirmwareFaultState&)) ----

// The MCU resets when the window opens and is held in reset until it closes (duration 0: it
// reboots at once). It comes back as from power-up: the host must handshake again.
struct FirmwareReset {};
// The firmware's link watchdog trips when the window opens and stays tripped while it lasts, as
// if the host had gone silent: motors stop and the link-timeout fault flag is raised.
struct WatchdogTrip {};

using FirmwareFault = std::variant<FirmwareReset, WatchdogTrip>;

using FaultSpec = std::variant<LinkFault, PlantFault, FirmwareFault>;

// One parameter of a fault for traces, reports and the documentation check.
struct FaultParameter {
  std::string_view name;
  double value = 0.0;
  std::string_view unit;  // "" for dimensionless values, "enum" for the link direction
};

// The file-facing name of a kind ("bit_errors", "ports_swapped", ...), one per alternative.
std::string_view fault_kind_name(const FaultSpec& spec);
std::string_view link_direction_name(LinkDirection direction);
std::vector<FaultParameter> fault_parameters(const FaultSpec& spec);
// "bit_errors(direction=host_to_fw, rate_per_bit=0.001)": the text of a trace fault marker.
std::string describe(const FaultSpec& spec);
// Why the parameters are invalid (what and what to do), or nothing when they are fine. Loaders
// throw with this message prefixed by file:line.
std::optional<std::string> validation_error(const FaultSpec& spec);
// One default-constructed instance of every kind, in declaration order.
std::vector<FaultSpec> every_fault_kind();

}  // namespace hil::bench::faults
