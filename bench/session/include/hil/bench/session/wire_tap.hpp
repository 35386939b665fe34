#pragma once
// An endpoint decorator that keeps everything crossing it in a WireLog, in the same layout as
// the in-process EmulatorEndpoint's (serial bytes as they are; CAN frames flattened as id low,
// id high, len, data[len]), so traces of real links are written by the same code.
#include <memory>

#include "hil/bench/session/emulator_endpoint.hpp"
#include "hil/transport/endpoint.hpp"

namespace hil::bench::session {

class WireTap final : public transport::Endpoint {
 public:
  explicit WireTap(std::unique_ptr<transport::Endpoint> inner) : inner_(std::move(inner)) {}

  [[nodiscard]] transport::Medium medium() const noexcept override { return inner_->medium(); }
  [[nodiscard]] const std::string& description() const noexcept override {
    return inner_->description();
  }
  transport::Result<bool> wait_readable(std::chrono::microseconds timeout) override {
    return inner_->wait_readable(timeout);
  }
  transport::Result<std::size_t> read_bytes(std::span<std::uint8_t> out) override;
  transport::Status write_bytes(std::span<const std::uint8_t> bytes,
                                std::chrono::milliseconds timeout) override;
  transport::Result<std::optional<protocol::CanFrame>> read_frame() override;
  transport::Status write_frame(const protocol::CanFrame& frame,
                                std::chrono::milliseconds timeout) override;

  [[nodiscard]] const WireLog& wire_log() const { return log_; }

 private:
  std::unique_ptr<transport::Endpoint> inner_;
  WireLog log_;
};

}  // namespace hil::bench::session
