#include "hil/emulator/firmware/serial_link.hpp"

#include <span>

namespace hil::emulator::firmware {

namespace proto = hil::protocol;

namespace {
// Bytes taken from the UART per read; a poll reads until the peripheral is empty, bounded so a
// flooding host cannot starve the control loop.
constexpr std::size_t kReadChunkBytes = 64;
constexpr int kMaxReadsPerPoll = 16;
}  // namespace

void SerialLink::reset() {
  deframer_ = proto::Deframer{};
  encoder_ = proto::FrameEncoder{};
}

void SerialLink::poll(Hardware& hardware, RecordReceiver& receiver) {
  std::uint8_t chunk[kReadChunkBytes];
  for (int read = 0; read < kMaxReadsPerPoll; ++read) {
    const std::size_t size = hardware.serial_read(chunk, sizeof chunk);
    if (size == 0) {
      return;
    }
    std::span<const std::uint8_t> rest(chunk, size);
    while (!rest.empty()) {
      const auto pushed = deframer_.push(rest);
      rest = rest.subspan(pushed.consumed);
      if (pushed.result.status != proto::RxStatus::Frame) {
        continue;
      }
      const proto::FrameView& frame = deframer_.frame();
      for (const proto::Record record : frame.records) {
        receiver.on_record(record.id, frame.sequence, record.payload);
      }
    }
  }
}

bool SerialLink::flush(Hardware& hardware) {
  if (encoder_.empty()) {
    return true;
  }
  std::uint8_t wire[proto::kMaxWireFrameBytes];
  const proto::SizeResult framed = encoder_.finish(wire);
  return framed.error == proto::Error::Ok && hardware.serial_write(wire, framed.size);
}

}  // namespace hil::emulator::firmware
