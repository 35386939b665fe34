#include "conformance_probe.hpp"

#include <algorithm>

namespace hil::bench::conformance::detail {

namespace proto = hil::protocol;

namespace {
// Simulated-time granularity of waiting: fine enough that collected timestamps are within a
// telemetry period of the truth, coarse enough that a 2 s window is a few hundred steps. Real
// time returns as soon as data arrives, so there it only bounds a wait.
constexpr std::uint64_t kWaitStepUs = 2000;
}  // namespace

Probe::Probe(transport::Endpoint& endpoint, session::LinkClock& clock,
             const ConformanceOptions& options)
    : link_(endpoint), clock_(clock), options_(options) {}

session::Queued Probe::send_record(std::uint8_t id, std::span<const std::uint8_t> payload) {
  const session::Queued queued = link_.queue_record(id, payload);
  flush();
  return queued;
}

void Probe::flush() {
  if (transport::Status sent = link_.flush(options_.write_timeout);
      !sent && transport_error_.empty()) {
    transport_error_ = sent.error().message;
  }
}

void Probe::write_raw_bytes(std::span<const std::uint8_t> bytes) {
  if (transport::Status sent = link_.write_raw_bytes(bytes, options_.write_timeout);
      !sent && transport_error_.empty()) {
    transport_error_ = sent.error().message;
  }
}

void Probe::write_raw_frame(const proto::CanFrame& frame) {
  if (transport::Status sent = link_.write_raw_frame(frame, options_.write_timeout);
      !sent && transport_error_.empty()) {
    transport_error_ = sent.error().message;
  }
}

void Probe::collect() {
  const std::uint64_t at = clock_.now_us();
  transport::Result<std::size_t> got = link_.receive([&](const session::Inbound& inbound) {
    received_.push_back({inbound, at});
  });
  if (!got && transport_error_.empty()) {
    transport_error_ = got.error().message;
  }
}

void Probe::step_until(std::uint64_t deadline_us) {
  const std::uint64_t heartbeat_period_us = options_.watchdog_timeout_ms * 1000ULL / 3U;
  std::uint64_t next = std::min(deadline_us, clock_.now_us() + kWaitStepUs);
  if (keep_alive_) {
    next = std::min(next, last_heartbeat_us_ + heartbeat_period_us);
  }
  clock_.wait_until(next);
  collect();
  if (keep_alive_ && clock_.now_us() >= last_heartbeat_us_ + heartbeat_period_us) {
    send(proto::Heartbeat{options_.watchdog_timeout_ms});
    last_heartbeat_us_ = clock_.now_us();
  }
}

void Probe::wait_ms(std::uint32_t ms) {
  const std::uint64_t deadline = clock_.now_us() + ms * 1000ULL;
  collect();
  while (clock_.now_us() < deadline) {
    step_until(deadline);
  }
}

std::optional<Received> Probe::wait_for(
    const std::function<bool(const session::FirmwareMessage&)>& match, std::uint32_t ms,
    std::size_t from) {
  const std::uint64_t deadline = clock_.now_us() + ms * 1000ULL;
  std::size_t checked = from;
  collect();
  for (;;) {
    for (; checked < received_.size(); ++checked) {
      if (match(received_[checked].inbound.message)) {
        return received_[checked];
      }
    }
    if (clock_.now_us() >= deadline) {
      return std::nullopt;
    }
    step_until(deadline);
  }
}

std::optional<proto::Ack> Probe::wait_for_ack(std::uint8_t id, const session::Queued& queued,
                                              std::uint32_t ms, std::size_t from) {
  const std::optional<Received> found = wait_for(
      [&](const session::FirmwareMessage& message) {
        const auto* ack = std::get_if<proto::Ack>(&message);
        return ack != nullptr && ack->message_id == id && ack->sequence == queued.sequence;
      },
      ms, from);
  if (!found) {
    return std::nullopt;
  }
  return std::get<proto::Ack>(found->inbound.message);
}

}  // namespace hil::bench::conformance::detail
