#pragma once
// A byte-stream endpoint over a non-blocking descriptor: serial devices, pty slaves and pty
// masters differ only in how they are opened.
#include <string>

#include "hil/transport/endpoint.hpp"
#include "unique_fd.hpp"

namespace hil::transport::detail {

class FdByteEndpoint final : public Endpoint {
 public:
  // `keep_open` is held for the endpoint's lifetime only (a pty master's own slave handle).
  FdByteEndpoint(UniqueFd fd, std::string description, UniqueFd keep_open = UniqueFd{});

  [[nodiscard]] Medium medium() const noexcept override { return Medium::kByteStream; }
  [[nodiscard]] const std::string& description() const noexcept override { return description_; }
  Result<bool> wait_readable(std::chrono::microseconds timeout) override;
  Result<std::size_t> read_bytes(std::span<std::uint8_t> out) override;
  Status write_bytes(std::span<const std::uint8_t> bytes,
                     std::chrono::milliseconds timeout) override;
  Result<std::size_t> write_some(std::span<const std::uint8_t> bytes) override;

 private:
  UniqueFd fd_;
  std::string description_;
  UniqueFd keep_open_;
};

}  // namespace hil::transport::detail
