#include "hil/transport/endpoint.hpp"

namespace hil::transport {
namespace {

Error wrong_medium(const Endpoint& endpoint, const char* call) {
  const bool bytes = endpoint.medium() == Medium::kByteStream;
  return Error{ErrorCode::kWrongMedium, std::string(call) + " on " + endpoint.description() +
                                            ", which carries " +
                                            (bytes ? "a byte stream: use read_bytes/write_bytes"
                                                   : "CAN frames: use read_frame/write_frame")};
}

}  // namespace

Result<std::size_t> Endpoint::read_bytes(std::span<std::uint8_t>) {
  return wrong_medium(*this, "read_bytes");
}

Status Endpoint::write_bytes(std::span<const std::uint8_t>, std::chrono::milliseconds) {
  return wrong_medium(*this, "write_bytes");
}

Result<std::size_t> Endpoint::write_some(std::span<const std::uint8_t> bytes) {
  if (Status written = write_bytes(bytes, std::chrono::milliseconds{0}); !written) {
    return written.error();
  }
  return bytes.size();
}

Result<std::optional<protocol::CanFrame>> Endpoint::read_frame() {
  return wrong_medium(*this, "read_frame");
}

Status Endpoint::write_frame(const protocol::CanFrame&, std::chrono::milliseconds) {
  return wrong_medium(*this, "write_frame");
}

}  // namespace hil::transport
