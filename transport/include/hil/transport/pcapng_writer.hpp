#pragma once
// pcapng captures of the wire, for Wireshark and tshark with the generated dissector
// (protocol/wireshark/hilbench.lua); format, link types and pseudo-header in
// docs/trace-format.md. One section; one interface per link kind, described when its first
// packet comes; one Enhanced Packet Block per serial frame or CAN frame. Timestamps are the
// run's time in microseconds (if_tsresol 6), as the caller's clock gives it: simulated in
// process, wall time since the start over real links. Only the format lives here: the caller
// owns the stream, which must outlive the writer.
#include <chrono>
#include <cstdint>
#include <optional>
#include <ostream>
#include <span>
#include <vector>

#include "hil/protocol/can_frame.hpp"
#include "hil/protocol/messages.hpp"

namespace hil::transport {

// The end of the link that captures: decides each packet's inbound/outbound flag.
enum class CaptureSide : std::uint8_t { kHost, kFirmware };

class PcapngWriter {
 public:
  // Writes the section header block.
  PcapngWriter(std::ostream& out, CaptureSide side);
  // Writes what finish() writes.
  ~PcapngWriter();
  PcapngWriter(const PcapngWriter&) = delete;
  PcapngWriter& operator=(const PcapngWriter&) = delete;

  // Bytes in chunks as the link delivered them. Each direction's stream is cut into packets
  // after every delimiter that ends a frame, so a packet holds one frame (idle delimiters before
  // it included); it carries the time of the chunk that completed it.
  void write_serial(std::chrono::microseconds time, protocol::Direction direction,
                    std::span<const std::uint8_t> bytes);
  // One packet per frame, in the kernel's struct can_frame layout (16 bytes).
  void write_can(std::chrono::microseconds time, protocol::Direction direction, const protocol::CanFrame& frame);
  // Writes each direction's bytes after its last frame as a packet of their own, so a capture
  // that ends inside a frame loses nothing (the dissector marks it incomplete).
  void finish();

 private:
  struct PendingSerial {
    std::vector<std::uint8_t> bytes;  // pseudo-header, then the frame so far
    std::chrono::microseconds time{0};
  };

  std::uint32_t interface_for(std::uint16_t link_type);
  void write_packet(std::uint32_t interface_id, std::chrono::microseconds time, protocol::Direction direction,
                    std::span<const std::uint8_t> data);
  void write_pending(PendingSerial& pending, protocol::Direction direction);

  std::ostream& out_;
  CaptureSide side_;
  std::optional<std::uint32_t> serial_interface_;
  std::optional<std::uint32_t> can_interface_;
  std::uint32_t interfaces_ = 0;
  PendingSerial pending_[2];  // indexed by protocol::Direction
};

}  // namespace hil::transport
