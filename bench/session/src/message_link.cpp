#include "hil/bench/session/message_link.hpp"

#include <array>
#include <type_traits>

namespace hil::bench::session {

namespace proto = hil::protocol;

namespace {
// Bytes taken from the endpoint per read call; a receive() reads until nothing is left.
constexpr std::size_t kReadChunkBytes = 512;
}  // namespace

MessageLink::MessageLink(transport::Endpoint& endpoint, std::uint8_t node)
    : endpoint_(endpoint), node_(node), can_receiver_(node) {}

Queued MessageLink::queue_record(std::uint8_t id, std::span<const std::uint8_t> payload) {
  const Queued queued = endpoint_.medium() == transport::Medium::kByteStream
                            ? queue_serial(id, payload)
                            : queue_can(id, payload);
  if (queued.error == proto::Error::Ok) {
    ++sent_.messages_queued;
    if (audit_ != nullptr) audit_->sent(id, queued.sequence, payload);
  }
  return queued;
}

Queued MessageLink::queue_serial(std::uint8_t id, std::span<const std::uint8_t> payload) {
  proto::Error e = encoder_.add_record(id, payload);
  if (e == proto::Error::RecordTooLarge && !encoder_.empty()) {
    finish_serial_frame();
    e = encoder_.add_record(id, payload);
  }
  return Queued{e, encoder_.next_sequence()};
}

void MessageLink::finish_serial_frame() {
  std::array<std::uint8_t, proto::kMaxWireFrameBytes> wire{};
  const proto::SizeResult framed = encoder_.finish(wire);
  if (framed.error == proto::Error::Ok) {
    pending_bytes_.insert(pending_bytes_.end(), wire.begin(),
                          wire.begin() + static_cast<std::ptrdiff_t>(framed.size));
    ++sent_.frames_sent;
  }
}

Queued MessageLink::queue_can(std::uint8_t id, std::span<const std::uint8_t> payload) {
  const std::uint8_t counter = can_counters_[id & proto::kMaxMessageId];
  proto::CanFrame frame;
  const proto::Error e = proto::encode_can_record(id, node_, counter, payload, frame);
  if (e != proto::Error::Ok) {
    return Queued{e, 0};
  }
  ++can_counters_[id & proto::kMaxMessageId];
  pending_frames_.push_back(frame);
  return Queued{e, counter};
}

transport::Status MessageLink::flush(std::chrono::milliseconds timeout) {
  if (endpoint_.medium() == transport::Medium::kByteStream) {
    if (!encoder_.empty()) {
      finish_serial_frame();
    }
    if (pending_bytes_.empty()) {
      return transport::Done{};
    }
    transport::Status written = endpoint_.write_bytes(pending_bytes_, timeout);
    if (!written) {
      ++sent_.write_failures;
    }
    pending_bytes_.clear();
    return written;
  }
  for (std::size_t i = 0; i < pending_frames_.size(); ++i) {
    transport::Status written = endpoint_.write_frame(pending_frames_[i], timeout);
    if (!written) {
      sent_.write_failures += static_cast<std::uint32_t>(pending_frames_.size() - i);
      pending_frames_.clear();
      return written;
    }
    ++sent_.frames_sent;
  }
  pending_frames_.clear();
  return transport::Done{};
}

transport::Status MessageLink::write_raw_bytes(std::span<const std::uint8_t> bytes,
                                               std::chrono::milliseconds timeout) {
  return endpoint_.write_bytes(bytes, timeout);
}

transport::Status MessageLink::write_raw_frame(const proto::CanFrame& frame,
                                               std::chrono::milliseconds timeout) {
  return endpoint_.write_frame(frame, timeout);
}

transport::Result<std::size_t> MessageLink::receive(
    const std::function<void(const Inbound&)>& sink) {
  return endpoint_.medium() == transport::Medium::kByteStream ? receive_bytes(sink)
                                                              : receive_frames(sink);
}

void MessageLink::deliver(std::uint8_t id, std::span<const std::uint8_t> payload,
                          std::uint8_t sequence, const std::function<void(const Inbound&)>& sink,
                          std::size_t& delivered) {
  const proto::Error e =
      proto::dispatch(id, payload, proto::Direction::FirmwareToHost, [&](const auto& message) {
        using Message = std::decay_t<decltype(message)>;
        if constexpr (Message::kDirection == proto::Direction::FirmwareToHost) {
          sink(Inbound{FirmwareMessage{message}, sequence});
          ++delivered;
        }
      });
  if (e != proto::Error::Ok) {
    if (endpoint_.medium() == transport::Medium::kByteStream) {
      deframer_.counters().count(e);
    } else {
      can_receiver_.counters().count(e);
    }
  }
}

transport::Result<std::size_t> MessageLink::receive_bytes(
    const std::function<void(const Inbound&)>& sink) {
  std::size_t delivered = 0;
  std::array<std::uint8_t, kReadChunkBytes> chunk{};
  for (;;) {
    transport::Result<std::size_t> got = endpoint_.read_bytes(chunk);
    if (!got) {
      return got.error();
    }
    if (*got == 0) {
      return delivered;
    }
    std::span<const std::uint8_t> rest(chunk.data(), *got);
    while (!rest.empty()) {
      const auto pushed = deframer_.push(rest);
      rest = rest.subspan(pushed.consumed);
      if (pushed.result.status != proto::RxStatus::Frame) {
        continue;
      }
      const proto::FrameView& frame = deframer_.frame();
      for (const proto::Record record : frame.records) {
        deliver(record.id, record.payload, frame.sequence, sink, delivered);
      }
    }
  }
}

transport::Result<std::size_t> MessageLink::receive_frames(
    const std::function<void(const Inbound&)>& sink) {
  std::size_t delivered = 0;
  for (;;) {
    transport::Result<std::optional<proto::CanFrame>> got = endpoint_.read_frame();
    if (!got) {
      return got.error();
    }
    if (!got->has_value()) {
      return delivered;
    }
    proto::CanRecord record;
    if (can_receiver_.accept(**got, record).status == proto::CanRxStatus::Accepted) {
      deliver(record.id, record.payload, record.counter, sink, delivered);
    }
  }
}

const proto::LinkCounters& MessageLink::counters() const {
  return endpoint_.medium() == transport::Medium::kByteStream ? deframer_.counters()
                                                              : can_receiver_.counters();
}

}  // namespace hil::bench::session
