#include "link_pump.hpp"

#include <array>
#include <chrono>
#include <span>

namespace hil::emulator::app {
namespace {

// Zero: a write takes what the device accepts now or is dropped; it never stalls the loop.
constexpr std::chrono::milliseconds kNoWait{0};

}  // namespace

firmware::LinkKind LinkPump::link_kind() const {
  return endpoint_.medium() == transport::Medium::kCanFrames ? firmware::LinkKind::kCan
                                                             : firmware::LinkKind::kSerial;
}

transport::Status LinkPump::receive(Emulator& emulator) {
  return endpoint_.medium() == transport::Medium::kCanFrames ? receive_frames(emulator)
                                                             : receive_bytes(emulator);
}

transport::Status LinkPump::transmit(Emulator& emulator) {
  return endpoint_.medium() == transport::Medium::kCanFrames ? transmit_frames(emulator)
                                                             : transmit_bytes(emulator);
}

transport::Status LinkPump::receive_bytes(Emulator& emulator) {
  std::array<std::uint8_t, 512> buffer{};
  for (;;) {
    auto got = endpoint_.read_bytes(buffer);
    if (!got) return got.error();
    if (*got == 0) return transport::Done{};
    const std::span<const std::uint8_t> received(buffer.data(), *got);
    if (capture_ != nullptr) capture_->serial(hil::protocol::Direction::HostToFirmware, received);
    emulator.host_write_serial(received);
  }
}

transport::Status LinkPump::receive_frames(Emulator& emulator) {
  for (;;) {
    auto frame = endpoint_.read_frame();
    if (!frame) return frame.error();
    if (!frame->has_value()) return transport::Done{};
    if (capture_ != nullptr) capture_->can(hil::protocol::Direction::HostToFirmware, **frame);
    emulator.host_send_can(**frame);
  }
}

transport::Status LinkPump::transmit_bytes(Emulator& emulator) {
  outgoing_.clear();
  emulator.host_read_serial(outgoing_);
  // The firmware writes whole frames, so this pass's output is dropped whole while an older
  // tail still waits: the stream the host reads never holds a cut frame.
  if (unsent_.empty()) {
    unsent_.swap(outgoing_);
  } else if (!outgoing_.empty()) {
    ++dropped_;
  }
  if (unsent_.empty()) return transport::Done{};
  const transport::Result<std::size_t> taken = endpoint_.write_some(unsent_);
  if (!taken) return taken.error();
  if (capture_ != nullptr) {
    capture_->serial(hil::protocol::Direction::FirmwareToHost, std::span<const std::uint8_t>(unsent_).first(*taken));
  }
  unsent_.erase(unsent_.begin(), unsent_.begin() + static_cast<std::ptrdiff_t>(*taken));
  return transport::Done{};
}

transport::Status LinkPump::transmit_frames(Emulator& emulator) {
  hil::protocol::CanFrame frame;
  while (emulator.host_receive_can(frame)) {
    const transport::Status written = endpoint_.write_frame(frame, kNoWait);
    if (written && capture_ != nullptr) capture_->can(hil::protocol::Direction::FirmwareToHost, frame);
    if (auto counted = count_drop(written); !counted) {
      return counted;
    }
  }
  return transport::Done{};
}

transport::Status LinkPump::count_drop(const transport::Status& written) {
  if (written) return transport::Done{};
  if (written.error().code != transport::ErrorCode::kTimeout) return written.error();
  ++dropped_;
  return transport::Done{};
}

}  // namespace hil::emulator::app
