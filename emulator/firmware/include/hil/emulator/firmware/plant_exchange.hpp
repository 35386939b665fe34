#pragma once
// The hardware boundary on a wire, for the processor-in-the-loop variant: the STM32 image in
// QEMU (stm32/pil) asks the host's plant (hilemu --pil-channel) for every Hardware reading and
// to advance simulated time to the core's next event, and its bridge states ride along with
// every request, so the plant sees each one before the reading or the time step that follows
// it. Simulated time is the plant's: the reply to an advance carries the present, which is the
// core's micros(). One request is answered by exactly one reply; both are fixed-size
// little-endian records, so the guest waits on one read of known size. Both ends build this file.
#include <array>
#include <cstddef>
#include <cstdint>

#include "hil/emulator/firmware/hardware.hpp"

namespace hil::emulator::firmware::exchange {

// Sent in the hello so that a guest and a plant from different builds refuse each other.
inline constexpr std::uint32_t kMagic = 0x31504948;  // "HIP1"

enum class Op : std::uint8_t {
  kHello = 1,      // first request: the reply carries the firmware configuration
  kAdvance,        // run the plant to wake_us, or say how long until the wall clock gets there
  kReadTerminals,  // channel = motor port
  kReadBattery,
  kReadImu,
  // Every digital port, then every analog port, in port order: the core reads them all at each
  // sensor-input tick, so one exchange gives the plant the same calls in the same order.
  kReadSensorPorts,
};

struct Bridge {
  BridgeState state = BridgeState::kCoast;
  std::int16_t duty_counts = 0;
};

struct Request {
  Op op = Op::kHello;
  std::uint8_t channel = 0;
  std::uint32_t magic = 0;               // kHello
  std::uint32_t wake_us = 0;             // kAdvance: the core's next event (its micros() clock)
  std::uint32_t event_instructions = 0;  // kAdvance: guest instructions since the last advance
  std::array<Bridge, kMotorPorts> bridges{};
};

enum class Status : std::uint8_t {
  kValue = 1,  // a reading (or the hello's configuration)
  kReached,    // time_us is the present: the core's event is due
  kWait,       // time_us is how long, in wall-clock microseconds, until the wake time
};

// The MCU faults the plant side holds (firmware::McuFaults), delivered with every advance.
inline constexpr std::uint8_t kHeldInReset = 1U << 0U;
inline constexpr std::uint8_t kLinkWatchdogTripped = 1U << 1U;
inline constexpr std::uint8_t kResetNow = 1U << 2U;  // one power-on reset, delivered once

struct Reply {
  Status status = Status::kValue;
  std::uint8_t mcu_faults = 0;
  std::uint32_t time_us = 0;
  // kHello
  std::uint32_t watchdog_timeout_ms = 0;
  bool speed_mode_at_boot = false;
  // readings
  TerminalSample terminals{};
  std::uint16_t counts = 0;  // battery ADC counts
  ImuSample imu{};
  // kReadSensorPorts
  std::array<std::uint16_t, kAnalogPorts> analog{};
  std::uint16_t digital_bits = 0;  // bit n: digital port n
};

inline constexpr std::size_t kRequestBytes = 32;
inline constexpr std::size_t kReplyBytes = 68;
using RequestBytes = std::array<std::uint8_t, kRequestBytes>;
using ReplyBytes = std::array<std::uint8_t, kReplyBytes>;

RequestBytes encode(const Request& request);
// False when the bytes are not a request (unknown op or bridge state).
bool decode(const RequestBytes& bytes, Request& request);
ReplyBytes encode(const Reply& reply);
bool decode(const ReplyBytes& bytes, Reply& reply);

}  // namespace hil::emulator::firmware::exchange
