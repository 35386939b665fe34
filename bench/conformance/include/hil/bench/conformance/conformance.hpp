#pragma once
// The protocol conformance suite: checks any firmware endpoint against protocol/SPEC.md, one
// line per check (`PASS name` or `FAIL name: why`). Time is abstracted behind a LinkClock, so the
// same checks run in simulated time against the in-process emulator and in real time over a pty,
// vcan or a real board's serial port.
//
// The suite drives motor 0 with small PWM duties and leaves every motor coasting at the end;
// run it with the wheels off the ground on a real robot.
#include <chrono>
#include <cstdint>
#include <ostream>

#include "hil/bench/session/clock.hpp"
#include "hil/emulator/firmware/firmware_config.hpp"
#include "hil/emulator/plant.hpp"
#include "hil/transport/endpoint.hpp"

namespace hil::bench::conformance {

struct ConformanceOptions {
  // Watchdog timeout the suite asks for (Heartbeat.link_timeout_ms); heartbeats go out at a
  // third of it, so one late heartbeat does not trip a conforming firmware.
  std::uint16_t watchdog_timeout_ms = 200;
  // Telemetry is counted over this window; at 2 s even the 1 Hz LinkStatistics is seen twice.
  std::uint32_t rate_window_ms = 2000;
  // Allowed relative deviation of a measured rate from the budget rate, plus one message for
  // where the window's edges fall. 15 % covers scheduling jitter of a host OS over USB serial.
  double rate_tolerance = 0.15;
  // Longest wait for a reply (Ack, HelloReply, SpeedModeAck, a telemetry change). Real links
  // add USB and OS latency to the firmware's own 5 ms telemetry period.
  std::uint32_t reply_timeout_ms = 150;
  std::chrono::milliseconds write_timeout{50};
};

struct ConformanceResult {
  int passed = 0;
  int failed = 0;
  [[nodiscard]] bool ok() const { return failed == 0 && passed > 0; }
};

// Runs every check in order against the firmware at the other end of `endpoint`.
ConformanceResult run_conformance(transport::Endpoint& endpoint, session::LinkClock& clock,
                                  const ConformanceOptions& options, std::ostream& out);

// Real time over a real endpoint: steady_clock, waiting on the endpoint.
ConformanceResult run_conformance(transport::Endpoint& endpoint, const ConformanceOptions& options,
                                  std::ostream& out);

// The emulator in-process, in simulated time (firmware.link picks serial or CAN).
ConformanceResult run_conformance_in_process(const emulator::PlantConfig& plant,
                                             const emulator::firmware::FirmwareConfig& firmware,
                                             std::uint64_t seed, const ConformanceOptions& options,
                                             std::ostream& out);

}  // namespace hil::bench::conformance
