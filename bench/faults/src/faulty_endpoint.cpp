#include "hil/bench/faults/faulty_endpoint.hpp"

#include <algorithm>
#include <array>

namespace hil::bench::faults {
namespace {

using transport::Medium;
using std::chrono::milliseconds;

// How long a write of a due unit may take when it is flushed from a read or a wait.
constexpr milliseconds kFlushWriteTimeout{10};

std::optional<std::uint64_t> earlier(std::optional<std::uint64_t> a,
                                     std::optional<std::uint64_t> b) {
  if (!a) {
    return b;
  }
  if (!b) {
    return a;
  }
  return std::min(*a, *b);
}

}  // namespace

FaultyEndpoint::Clock FaultyEndpoint::monotonic_clock_from_now() {
  const auto start = std::chrono::steady_clock::now();
  return [start] {
    const auto elapsed = std::chrono::steady_clock::now() - start;
    return static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(elapsed).count());
  };
}

FaultyEndpoint::FaultyEndpoint(std::unique_ptr<transport::Endpoint> inner, Clock now_us,
                               CanBusConfig can_bus)
    : inner_(std::move(inner)), now_us_(std::move(now_us)), can_out_(can_bus), can_in_(can_bus) {}

LinkFaultTarget& FaultyEndpoint::outgoing() {
  return medium() == Medium::kCanFrames ? static_cast<LinkFaultTarget&>(can_out_) : serial_out_;
}

LinkFaultTarget& FaultyEndpoint::incoming() {
  return medium() == Medium::kCanFrames ? static_cast<LinkFaultTarget&>(can_in_) : serial_in_;
}

const LinkStats& FaultyEndpoint::outgoing_stats() const {
  return medium() == Medium::kCanFrames ? can_out_.stats() : serial_out_.stats();
}

const LinkStats& FaultyEndpoint::incoming_stats() const {
  return medium() == Medium::kCanFrames ? can_in_.stats() : serial_in_.stats();
}

transport::Medium FaultyEndpoint::medium() const noexcept { return inner_->medium(); }

const std::string& FaultyEndpoint::description() const noexcept { return inner_->description(); }

transport::Status FaultyEndpoint::flush_outgoing(std::uint64_t now_us, milliseconds timeout) {
  if (medium() == Medium::kCanFrames) {
    for (const CanDelivery& d : can_out_.pop(now_us)) {
      if (auto s = inner_->write_frame(d.unit, timeout); !s) {
        return s;
      }
    }
  } else {
    for (const SerialDelivery& d : serial_out_.pop(now_us)) {
      if (auto s = inner_->write_bytes(d.unit, timeout); !s) {
        return s;
      }
    }
  }
  return transport::Done{};
}

void FaultyEndpoint::pull_incoming(std::uint64_t now_us) {
  if (pending_read_error_) {
    return;
  }
  if (medium() == Medium::kCanFrames) {
    for (;;) {
      auto frame = inner_->read_frame();
      if (!frame) {
        pending_read_error_ = frame.error();
        break;
      }
      if (!frame.value()) {
        break;
      }
      can_in_.push(now_us, *frame.value());
    }
  } else {
    std::array<std::uint8_t, 512> buffer{};
    for (;;) {
      auto count = inner_->read_bytes(buffer);
      if (!count) {
        pending_read_error_ = count.error();
        break;
      }
      if (count.value() == 0) {
        break;
      }
      serial_in_.push(now_us, std::span<const std::uint8_t>(buffer.data(), count.value()));
    }
  }
}

transport::Status FaultyEndpoint::service(milliseconds write_timeout) {
  const std::uint64_t now_us = now_us_();
  if (auto s = flush_outgoing(now_us, write_timeout); !s) {
    return s;
  }
  pull_incoming(now_us);
  if (medium() == Medium::kCanFrames) {
    for (const CanDelivery& d : can_in_.pop(now_us)) {
      ready_frames_.push_back(d.unit);
    }
  } else {
    for (const SerialDelivery& d : serial_in_.pop(now_us)) {
      ready_bytes_.insert(ready_bytes_.end(), d.unit.begin(), d.unit.end());
    }
  }
  return transport::Done{};
}

bool FaultyEndpoint::has_ready() const { return !ready_bytes_.empty() || !ready_frames_.empty(); }

std::optional<std::uint64_t> FaultyEndpoint::next_due_us() const {
  if (medium() == Medium::kCanFrames) {
    return earlier(can_out_.next_delivery_us(), can_in_.next_delivery_us());
  }
  return earlier(serial_out_.next_delivery_us(), serial_in_.next_delivery_us());
}

transport::Result<bool> FaultyEndpoint::wait_readable(std::chrono::microseconds timeout) {
  const std::uint64_t deadline_us =
      now_us_() + static_cast<std::uint64_t>(std::max<std::chrono::microseconds::rep>(timeout.count(), 0));
  for (;;) {
    if (auto s = service(kFlushWriteTimeout); !s) {
      return s.error();
    }
    if (has_ready() || pending_read_error_) {
      return true;
    }
    const std::uint64_t now_us = now_us_();
    if (now_us >= deadline_us) {
      return false;
    }
    const std::uint64_t wake_us = std::min(deadline_us, next_due_us().value_or(deadline_us));
    const auto wait = std::chrono::microseconds(wake_us - std::min(wake_us, now_us));
    if (auto r = inner_->wait_readable(wait); !r) {
      return r.error();
    }
    if (now_us_() == now_us) {
      // A lockstep clock does not move while we wait: nothing more can become due.
      if (auto s = service(kFlushWriteTimeout); !s) {
        return s.error();
      }
      return has_ready() || pending_read_error_.has_value();
    }
  }
}

transport::Result<std::size_t> FaultyEndpoint::read_bytes(std::span<std::uint8_t> out) {
  if (medium() != Medium::kByteStream) {
    return inner_->read_bytes(out);  // the real endpoint's wrong-medium error
  }
  if (auto s = service(kFlushWriteTimeout); !s) {
    return s.error();
  }
  const std::size_t count = std::min(out.size(), ready_bytes_.size());
  std::copy_n(ready_bytes_.begin(), count, out.begin());
  ready_bytes_.erase(ready_bytes_.begin(), ready_bytes_.begin() + static_cast<std::ptrdiff_t>(count));
  if (count == 0 && pending_read_error_ && !serial_in_.next_delivery_us()) {
    return *pending_read_error_;
  }
  return count;
}

transport::Status FaultyEndpoint::write_bytes(std::span<const std::uint8_t> bytes,
                                              milliseconds timeout) {
  if (medium() != Medium::kByteStream) {
    return inner_->write_bytes(bytes, timeout);
  }
  serial_out_.push(now_us_(), bytes);
  return service(timeout);
}

transport::Result<std::optional<protocol::CanFrame>> FaultyEndpoint::read_frame() {
  if (medium() != Medium::kCanFrames) {
    return inner_->read_frame();
  }
  if (auto s = service(kFlushWriteTimeout); !s) {
    return s.error();
  }
  if (ready_frames_.empty()) {
    if (pending_read_error_ && !can_in_.next_delivery_us()) {
      return *pending_read_error_;
    }
    return std::optional<protocol::CanFrame>{};
  }
  const protocol::CanFrame frame = ready_frames_.front();
  ready_frames_.pop_front();
  return std::optional<protocol::CanFrame>{frame};
}

transport::Status FaultyEndpoint::write_frame(const protocol::CanFrame& frame,
                                              milliseconds timeout) {
  if (medium() != Medium::kCanFrames) {
    return inner_->write_frame(frame, timeout);
  }
  can_out_.push(now_us_(), frame);
  return service(timeout);
}

}  // namespace hil::bench::faults
