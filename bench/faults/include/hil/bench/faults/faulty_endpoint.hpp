#pragma once
// A transport endpoint with the fault channels in front of it: what is written goes through the
// outgoing channel before it reaches the real endpoint, what the real endpoint receives goes
// through the incoming channel before it can be read. This is how link faults apply over real
// links (pty, serial device, SocketCAN) and over the in-process pair alike; the FaultEngine
// toggles the faults through outgoing() and incoming().
//
// Time comes from `now_us`: the simulated clock in process, monotonic microseconds over a
// real link (monotonic_clock_from_now()). The endpoint has no thread: delayed units reach the
// real endpoint during the next call on this endpoint, and wait_readable() wakes up in time for
// the next due unit of either direction, so a control loop that waits on it every tick keeps
// delays accurate to the real endpoint's wait (microseconds, plus the scheduler's wake-up).
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "hil/bench/faults/can_fault_channel.hpp"
#include "hil/bench/faults/serial_fault_channel.hpp"
#include "hil/transport/endpoint.hpp"

namespace hil::bench::faults {

class FaultyEndpoint final : public transport::Endpoint {
 public:
  using Clock = std::function<std::uint64_t()>;

  // Microseconds of the steady clock since this call.
  static Clock monotonic_clock_from_now();

  FaultyEndpoint(std::unique_ptr<transport::Endpoint> inner, Clock now_us,
                 CanBusConfig can_bus = {});

  // On the bench's end outgoing is host-to-firmware and incoming firmware-to-host.
  LinkFaultTarget& outgoing();
  LinkFaultTarget& incoming();
  const LinkStats& outgoing_stats() const;
  const LinkStats& incoming_stats() const;

  [[nodiscard]] transport::Medium medium() const noexcept override;
  [[nodiscard]] const std::string& description() const noexcept override;
  transport::Result<bool> wait_readable(std::chrono::microseconds timeout) override;
  transport::Result<std::size_t> read_bytes(std::span<std::uint8_t> out) override;
  transport::Status write_bytes(std::span<const std::uint8_t> bytes,
                                std::chrono::milliseconds timeout) override;
  transport::Result<std::optional<protocol::CanFrame>> read_frame() override;
  transport::Status write_frame(const protocol::CanFrame& frame,
                                std::chrono::milliseconds timeout) override;

 private:
  // Writes every outgoing unit due now, pulls everything the real endpoint has into the
  // incoming channel and moves the incoming units due now to the read buffers.
  transport::Status service(std::chrono::milliseconds write_timeout);
  transport::Status flush_outgoing(std::uint64_t now_us, std::chrono::milliseconds timeout);
  void pull_incoming(std::uint64_t now_us);
  bool has_ready() const;
  std::optional<std::uint64_t> next_due_us() const;

  std::unique_ptr<transport::Endpoint> inner_;
  Clock now_us_;
  SerialFaultChannel serial_out_;
  SerialFaultChannel serial_in_;
  CanFaultChannel can_out_;
  CanFaultChannel can_in_;
  std::deque<std::uint8_t> ready_bytes_;
  std::deque<protocol::CanFrame> ready_frames_;
  // A read error of the real endpoint (e.g. the peer closed) is reported once what was already
  // received has been read.
  std::optional<transport::Error> pending_read_error_;
};

}  // namespace hil::bench::faults
