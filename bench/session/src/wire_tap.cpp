#include "hil/bench/session/wire_tap.hpp"

namespace hil::bench::session {

transport::Result<std::size_t> WireTap::read_bytes(std::span<std::uint8_t> out) {
  auto got = inner_->read_bytes(out);
  if (got) {
    log_.firmware_to_host.insert(log_.firmware_to_host.end(), out.begin(),
                                 out.begin() + static_cast<std::ptrdiff_t>(*got));
  }
  return got;
}

transport::Status WireTap::write_bytes(std::span<const std::uint8_t> bytes,
                                       std::chrono::milliseconds timeout) {
  auto written = inner_->write_bytes(bytes, timeout);
  if (written) log_.host_to_firmware.insert(log_.host_to_firmware.end(), bytes.begin(), bytes.end());
  return written;
}

transport::Result<std::optional<protocol::CanFrame>> WireTap::read_frame() {
  auto frame = inner_->read_frame();
  if (frame && frame->has_value()) append_wire_frame(log_.firmware_to_host, **frame);
  return frame;
}

transport::Status WireTap::write_frame(const protocol::CanFrame& frame,
                                       std::chrono::milliseconds timeout) {
  auto written = inner_->write_frame(frame, timeout);
  if (written) append_wire_frame(log_.host_to_firmware, frame);
  return written;
}

}  // namespace hil::bench::session
