#pragma once
// Moves what the host sent from the served endpoint into the emulator's link queue, and what the
// firmware sent out to the endpoint, for either medium. Never waits: the real-time loop owns
// the timing. Output the endpoint will not take now (no client reading a pty, a serial line
// slower than the telemetry, a full CAN queue) is dropped and counted, as a real board's UART or
// CAN controller drops it, so hilemu never grows without bound; the host's deframer or rolling
// counter sees the loss. Serial output is dropped in whole frames: the tail of a write the
// endpoint took only in part goes out first on the next pass, since a cut frame would reach the
// host as a CRC error, a fault the link does not have.
#include <cstdint>
#include <vector>

#include "hil/emulator/emulator.hpp"
#include "hil/emulator/firmware/firmware_config.hpp"
#include "hil/transport/endpoint.hpp"
#include "hil/transport/result.hpp"
#include "wire_capture.hpp"

namespace hil::emulator::app {

class LinkPump {
 public:
  // With a capture, every byte and frame that crosses the endpoint goes into it as well; output
  // dropped for want of room never reached the wire, so it is not captured.
  explicit LinkPump(transport::Endpoint& endpoint, WireCapture* capture = nullptr)
      : endpoint_(endpoint), capture_(capture) {}

  // The firmware's link adapter for this endpoint's medium.
  [[nodiscard]] firmware::LinkKind link_kind() const;

  // Failures are the link's own (peer gone, OS error): the served link is unusable then.
  transport::Status receive(Emulator& emulator);
  transport::Status transmit(Emulator& emulator);

  // Serial output (the frames of one pass) or CAN frames the endpoint had no room for.
  [[nodiscard]] std::uint64_t dropped() const { return dropped_; }

 private:
  transport::Status receive_bytes(Emulator& emulator);
  transport::Status receive_frames(Emulator& emulator);
  transport::Status transmit_bytes(Emulator& emulator);
  transport::Status transmit_frames(Emulator& emulator);
  // A write that timed out at zero wait is a drop; anything else fails the link.
  transport::Status count_drop(const transport::Status& written);

  transport::Endpoint& endpoint_;
  WireCapture* capture_;
  std::vector<std::uint8_t> outgoing_;
  std::vector<std::uint8_t> unsent_;  // the tail of a partial write, sent before anything new
  std::uint64_t dropped_ = 0;
};

}  // namespace hil::emulator::app
