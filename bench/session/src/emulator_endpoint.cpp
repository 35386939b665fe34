#include "hil/bench/session/emulator_endpoint.hpp"

#include <algorithm>

#include "hil/emulator/emulator.hpp"

namespace hil::bench::session {

void append_wire_frame(std::vector<std::uint8_t>& log, const protocol::CanFrame& frame) {
  log.push_back(static_cast<std::uint8_t>(frame.id & 0xFFU));
  log.push_back(static_cast<std::uint8_t>(frame.id >> 8U));
  log.push_back(frame.len);
  log.insert(log.end(), frame.data, frame.data + std::min<std::uint8_t>(frame.len, 8));
}

EmulatorEndpoint::EmulatorEndpoint(emulator::Emulator& emulator, transport::Medium medium,
                                   bool log_wire)
    : emulator_(emulator),
      medium_(medium),
      log_wire_(log_wire),
      description_(medium == transport::Medium::kByteStream ? "inproc:serial" : "inproc:can") {}

void EmulatorEndpoint::collect() {
  if (medium_ == transport::Medium::kByteStream) {
    if (read_offset_ == collected_.size()) {
      collected_.clear();
      read_offset_ = 0;
    }
    const std::size_t before = collected_.size();
    emulator_.host_read_serial(collected_);
    if (log_wire_) {
      log_.firmware_to_host.insert(log_.firmware_to_host.end(),
                                   collected_.begin() + static_cast<std::ptrdiff_t>(before),
                                   collected_.end());
    }
    return;
  }
  protocol::CanFrame frame;
  while (emulator_.host_receive_can(frame)) {
    if (log_wire_) {
      append_wire_frame(log_.firmware_to_host, frame);
    }
    frames_.push_back(frame);
  }
}

transport::Result<bool> EmulatorEndpoint::wait_readable(std::chrono::microseconds) {
  // Nothing can arrive while a lockstep caller waits: only a look.
  collect();
  return medium_ == transport::Medium::kByteStream ? read_offset_ < collected_.size()
                                                   : !frames_.empty();
}

transport::Result<std::size_t> EmulatorEndpoint::read_bytes(std::span<std::uint8_t> out) {
  if (medium_ != transport::Medium::kByteStream) {
    return Endpoint::read_bytes(out);
  }
  collect();
  const std::size_t n = std::min(out.size(), collected_.size() - read_offset_);
  std::copy_n(collected_.begin() + static_cast<std::ptrdiff_t>(read_offset_), n, out.begin());
  read_offset_ += n;
  return n;
}

transport::Status EmulatorEndpoint::write_bytes(std::span<const std::uint8_t> bytes,
                                                std::chrono::milliseconds timeout) {
  if (medium_ != transport::Medium::kByteStream) {
    return Endpoint::write_bytes(bytes, timeout);
  }
  if (log_wire_) {
    log_.host_to_firmware.insert(log_.host_to_firmware.end(), bytes.begin(), bytes.end());
  }
  emulator_.host_write_serial(bytes);
  return transport::Done{};
}

transport::Result<std::optional<protocol::CanFrame>> EmulatorEndpoint::read_frame() {
  if (medium_ != transport::Medium::kCanFrames) {
    return Endpoint::read_frame();
  }
  collect();
  if (frames_.empty()) {
    return std::optional<protocol::CanFrame>{};
  }
  const protocol::CanFrame frame = frames_.front();
  frames_.pop_front();
  return std::optional<protocol::CanFrame>{frame};
}

transport::Status EmulatorEndpoint::write_frame(const protocol::CanFrame& frame,
                                                std::chrono::milliseconds timeout) {
  if (medium_ != transport::Medium::kCanFrames) {
    return Endpoint::write_frame(frame, timeout);
  }
  if (log_wire_) {
    append_wire_frame(log_.host_to_firmware, frame);
  }
  emulator_.host_send_can(frame);
  return transport::Done{};
}

}  // namespace hil::bench::session
