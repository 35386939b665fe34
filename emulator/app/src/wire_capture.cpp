#include "wire_capture.hpp"

#include <cerrno>
#include <cstring>

namespace hil::emulator::app {

WireCapture::WireCapture(std::string path)
    : path_(std::move(path)), out_(path_, std::ios::binary | std::ios::trunc),
      writer_(out_, transport::CaptureSide::kFirmware) {}

transport::Result<std::unique_ptr<WireCapture>> WireCapture::open(const std::string& path) {
  errno = 0;
  std::unique_ptr<WireCapture> capture(new WireCapture(path));
  if (!capture->out_) {
    return transport::Error{transport::ErrorCode::kIo,
                            "--pcap " + path + ": cannot write the capture file (" +
                                std::string(errno != 0 ? std::strerror(errno) : "open failed") +
                                "); give a path in a writable directory"};
  }
  return capture;
}

std::chrono::microseconds WireCapture::since_start() const {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() - start_);
}

void WireCapture::serial(protocol::Direction direction, std::span<const std::uint8_t> bytes) {
  writer_.write_serial(since_start(), direction, bytes);
}

void WireCapture::can(protocol::Direction direction, const protocol::CanFrame& frame) {
  writer_.write_can(since_start(), direction, frame);
}

bool WireCapture::finish() {
  writer_.finish();
  out_.flush();
  return static_cast<bool>(out_);
}

}  // namespace hil::emulator::app
