#pragma once
// The CAN link adapter: one record per classic CAN frame with a rolling counter, filtered to
// this board's node id.
#include <cstdint>

#include "hil/emulator/firmware/link_adapter.hpp"
#include "hil/protocol/can.hpp"

namespace hil::emulator::firmware {

class CanLink final : public LinkAdapter {
 public:
  explicit CanLink(std::uint8_t node = hil::protocol::kDefaultNodeId)
      : node_(node), sender_(node), receiver_(node) {}

  void reset() override;
  void poll(Hardware& hardware, RecordReceiver& receiver) override;
  bool flush(Hardware&) override { return true; }  // frames go out as sent
  hil::protocol::LinkCounters& counters() override { return receiver_.counters(); }

  template <class Message>
  bool send(Hardware& hardware, const Message& message) {
    hil::protocol::CanFrame frame;
    return sender_.encode(message, frame) == hil::protocol::Error::Ok && hardware.can_send(frame);
  }

 private:
  std::uint8_t node_;
  hil::protocol::CanSender sender_;
  hil::protocol::CanReceiver receiver_;
};

}  // namespace hil::emulator::firmware
