#pragma once
// A transport endpoint onto the emulator's host side, so in-process runs still go through the
// encoder and decoder like any other link. No threads and no clock: what the host writes reaches
// the firmware at its next event, and the host reads what the firmware has sent so far. Time
// only moves when the owner advances the emulator (lockstep).
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "hil/transport/endpoint.hpp"

namespace hil::emulator {
class Emulator;
}

namespace hil::bench::session {

// Everything that crossed the link, per direction, in order (serial bytes, or CAN frames
// flattened as id low, id high, len, data[len]); for determinism checks and traces.
struct WireLog {
  std::vector<std::uint8_t> host_to_firmware;
  std::vector<std::uint8_t> firmware_to_host;
};

// One CAN frame appended to a wire log in the flattened layout.
void append_wire_frame(std::vector<std::uint8_t>& log, const protocol::CanFrame& frame);

class EmulatorEndpoint final : public transport::Endpoint {
 public:
  EmulatorEndpoint(emulator::Emulator& emulator, transport::Medium medium, bool log_wire = false);

  [[nodiscard]] transport::Medium medium() const noexcept override { return medium_; }
  [[nodiscard]] const std::string& description() const noexcept override { return description_; }
  transport::Result<bool> wait_readable(std::chrono::microseconds timeout) override;
  transport::Result<std::size_t> read_bytes(std::span<std::uint8_t> out) override;
  transport::Status write_bytes(std::span<const std::uint8_t> bytes,
                                std::chrono::milliseconds timeout) override;
  transport::Result<std::optional<protocol::CanFrame>> read_frame() override;
  transport::Status write_frame(const protocol::CanFrame& frame,
                                std::chrono::milliseconds timeout) override;

  [[nodiscard]] const WireLog& wire_log() const { return log_; }

 private:
  void collect();

  emulator::Emulator& emulator_;
  transport::Medium medium_;
  bool log_wire_;
  std::string description_;
  std::vector<std::uint8_t> collected_;  // serial bytes from the firmware not yet read
  std::size_t read_offset_ = 0;
  std::deque<protocol::CanFrame> frames_;
  WireLog log_;
};

}  // namespace hil::bench::session
