#pragma once
// The serial link adapter: bytes through the protocol's deframer in, records packed into COBS
// frames out (one frame per service call, or more when a frame fills up).
#include <cstdint>

#include "hil/emulator/firmware/link_adapter.hpp"
#include "hil/protocol/serial.hpp"

namespace hil::emulator::firmware {

class SerialLink final : public LinkAdapter {
 public:
  void reset() override;
  void poll(Hardware& hardware, RecordReceiver& receiver) override;
  bool flush(Hardware& hardware) override;
  hil::protocol::LinkCounters& counters() override { return deframer_.counters(); }

  template <class Message>
  bool send(Hardware& hardware, const Message& message) {
    hil::protocol::Error error = encoder_.add(message);
    if (error == hil::protocol::Error::RecordTooLarge) {
      if (!flush(hardware)) {
        return false;
      }
      error = encoder_.add(message);
    }
    return error == hil::protocol::Error::Ok;
  }

 private:
  hil::protocol::Deframer deframer_;
  hil::protocol::FrameEncoder encoder_;
};

}  // namespace hil::emulator::firmware
