#include "hil/emulator/firmware/can_link.hpp"

namespace hil::emulator::firmware {

namespace proto = hil::protocol;

namespace {
// Frames taken from the CAN FIFO per poll, bounded so a busy bus cannot starve the control loop.
constexpr int kMaxFramesPerPoll = 64;

// Refusals worth an Ack (protocol/SPEC.md, section 8): not a duplicate, whose original was acted
// on, and not an extended frame, which no node id addresses and may be another device's traffic
// on a shared bus; nor a frame without the rolling-counter byte an Ack must name.
bool answerable(const proto::CanFrame& frame, proto::Error error) {
  return frame.len > 0 && frame.id <= proto::kCanMaxStandardId && error != proto::Error::Duplicate;
}
}  // namespace

void CanLink::reset() {
  sender_ = proto::CanSender(node_);
  receiver_ = proto::CanReceiver(node_);
}

void CanLink::poll(Hardware& hardware, RecordReceiver& receiver) {
  proto::CanFrame frame;
  for (int n = 0; n < kMaxFramesPerPoll && hardware.can_receive(frame); ++n) {
    proto::CanRecord record;
    const proto::CanRxResult result = receiver_.accept(frame, record);
    if (result.status == proto::CanRxStatus::Accepted) {
      receiver.on_record(record.id, record.counter, record.payload);
    } else if (result.status == proto::CanRxStatus::Rejected && answerable(frame, result.error)) {
      // Unlike a corrupted serial frame, a rejected CAN frame still names its message in the
      // identifier, so the sender can be told why; the rolling counter is the last data byte.
      receiver.on_rejected(static_cast<std::uint8_t>(frame.id >> proto::kCanNodeBits),
                           frame.data[frame.len - 1], result.error);
    }
  }
}

}  // namespace hil::emulator::firmware
