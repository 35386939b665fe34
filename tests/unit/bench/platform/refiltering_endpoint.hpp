#pragma once
// A broken firmware for the conformance tests: decorates a serial endpoint, decodes every frame
// the firmware sends and re-frames it without the records a predicate drops (Acks that refuse,
// every other telemetry frame...). Host-to-firmware frames pass unchanged unless a rewrite is
// given: then each is re-framed, with its own sequence number, after the rewrite edited its
// records' payloads (bytes that are no valid frame are dropped on that path).
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "hil/protocol/serial.hpp"
#include "hil/transport/endpoint.hpp"

namespace hil::bench::session::test {

class RefilteringEndpoint final : public transport::Endpoint {
 public:
  // drop(id, payload, index of the frame among the firmware's frames)
  using Drop = std::function<bool(std::uint8_t, std::span<const std::uint8_t>, std::size_t)>;

  using Rewrite = std::function<void(std::uint8_t, std::vector<std::uint8_t>&)>;

  RefilteringEndpoint(transport::Endpoint& inner, Drop drop, Rewrite rewrite = {})
      : inner_(inner),
        drop_(std::move(drop)),
        rewrite_(std::move(rewrite)),
        description_("broken:" + inner.description()) {}

  [[nodiscard]] transport::Medium medium() const noexcept override { return inner_.medium(); }
  [[nodiscard]] const std::string& description() const noexcept override { return description_; }
  transport::Result<bool> wait_readable(std::chrono::microseconds timeout) override {
    return inner_.wait_readable(timeout);
  }
  transport::Status write_bytes(std::span<const std::uint8_t> bytes,
                                std::chrono::milliseconds timeout) override {
    if (!rewrite_) {
      return inner_.write_bytes(bytes, timeout);
    }
    for (const std::uint8_t byte : bytes) {
      if (host_deframer_.push(byte).status != protocol::RxStatus::Frame) {
        continue;
      }
      protocol::FrameEncoder encoder(host_deframer_.frame().sequence);
      for (const protocol::Record record : host_deframer_.frame().records) {
        std::vector<std::uint8_t> payload(record.payload.begin(), record.payload.end());
        rewrite_(record.id, payload);
        encoder.add_record(record.id, payload);
      }
      std::uint8_t wire[protocol::kMaxWireFrameBytes];
      const protocol::SizeResult framed = encoder.finish(wire);
      if (transport::Status s =
              inner_.write_bytes(std::span<const std::uint8_t>(wire, framed.size), timeout);
          !s) {
        return s;
      }
    }
    return transport::Done{};
  }
  transport::Result<std::size_t> read_bytes(std::span<std::uint8_t> out) override {
    pull();
    const std::size_t n = std::min(out.size(), filtered_.size());
    std::copy_n(filtered_.begin(), n, out.begin());
    filtered_.erase(filtered_.begin(), filtered_.begin() + static_cast<std::ptrdiff_t>(n));
    return n;
  }

 private:
  void pull() {
    std::uint8_t chunk[256];
    for (;;) {
      transport::Result<std::size_t> got = inner_.read_bytes(chunk);
      if (!got || *got == 0) {
        return;
      }
      for (std::size_t i = 0; i < *got; ++i) {
        if (deframer_.push(chunk[i]).status == protocol::RxStatus::Frame) {
          reframe();
        }
      }
    }
  }

  void reframe() {
    for (const protocol::Record record : deframer_.frame().records) {
      if (!drop_(record.id, record.payload, frame_index_)) {
        encoder_.add_record(record.id, record.payload);
      }
    }
    ++frame_index_;
    if (encoder_.empty()) {
      return;
    }
    std::uint8_t wire[protocol::kMaxWireFrameBytes];
    const protocol::SizeResult framed = encoder_.finish(wire);
    filtered_.insert(filtered_.end(), wire, wire + framed.size);
  }

  transport::Endpoint& inner_;
  Drop drop_;
  Rewrite rewrite_;
  std::string description_;
  protocol::Deframer host_deframer_;
  protocol::Deframer deframer_;
  protocol::FrameEncoder encoder_;
  std::vector<std::uint8_t> filtered_;
  std::size_t frame_index_ = 0;
};

}  // namespace hil::bench::session::test
