#pragma once
// The conformance suite's view of the link: send a message, let time pass while collecting what
// the firmware sends (with heartbeats when asked to keep the link alive), and look for replies.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hil/bench/session/clock.hpp"
#include "hil/bench/conformance/conformance.hpp"
#include "hil/bench/session/message_link.hpp"

namespace hil::bench::conformance::detail {

struct Received {
  session::Inbound inbound;
  std::uint64_t at_us = 0;
};

class Probe {
 public:
  Probe(transport::Endpoint& endpoint, session::LinkClock& clock,
        const ConformanceOptions& options);

  template <class Message>
  session::Queued send(const Message& message) {
    const session::Queued queued = link_.queue(message);
    flush();
    return queued;
  }
  session::Queued send_record(std::uint8_t id, std::span<const std::uint8_t> payload);
  void write_raw_bytes(std::span<const std::uint8_t> bytes);
  void write_raw_frame(const protocol::CanFrame& frame);

  // Lets `ms` pass, collecting everything received.
  void wait_ms(std::uint32_t ms);
  // Collects until a message since `from` matches or `ms` passed; returns the match.
  std::optional<Received> wait_for(
      const std::function<bool(const session::FirmwareMessage&)>& match, std::uint32_t ms,
      std::size_t from);
  // Waits for the firmware's Ack of the message sent with `queued`.
  std::optional<protocol::Ack> wait_for_ack(std::uint8_t id, const session::Queued& queued,
                                            std::uint32_t ms, std::size_t from);

  // Heartbeats every third of the watchdog timeout while waiting.
  void keep_alive(bool on) { keep_alive_ = on; }

  [[nodiscard]] const std::vector<Received>& received() const { return received_; }
  [[nodiscard]] std::size_t mark() const { return received_.size(); }
  [[nodiscard]] std::uint64_t now_us() const { return clock_.now_us(); }
  [[nodiscard]] const session::MessageLink& link() const { return link_; }
  [[nodiscard]] const ConformanceOptions& options() const { return options_; }
  // The first transport failure, empty if none.
  [[nodiscard]] const std::string& transport_error() const { return transport_error_; }

 private:
  void flush();
  void collect();
  void step_until(std::uint64_t deadline_us);

  session::MessageLink link_;
  session::LinkClock& clock_;
  ConformanceOptions options_;
  bool keep_alive_ = false;
  std::uint64_t last_heartbeat_us_ = 0;
  std::vector<Received> received_;
  std::string transport_error_;
};

// Received messages of one type since `from`.
template <class Message>
std::vector<Message> all_of(const Probe& probe, std::size_t from) {
  std::vector<Message> out;
  const auto& received = probe.received();
  for (std::size_t i = from; i < received.size(); ++i) {
    if (const auto* message = std::get_if<Message>(&received[i].inbound.message)) {
      out.push_back(*message);
    }
  }
  return out;
}

}  // namespace hil::bench::conformance::detail
