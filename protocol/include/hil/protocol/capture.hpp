#pragma once
// How the wire appears in packet captures (pcapng, docs/trace-format.md): the link types and the
// direction pseudo-header of serial packets. The capture writer (hil/transport/pcapng_writer.hpp)
// and the generated Wireshark dissector (protocol/wireshark/hilbench.lua) both take them from here.
#include <cstdint>

#include "hil/protocol/messages.hpp"

namespace hil::protocol {

// CAN packets are the kernel's struct can_frame, exactly as a SocketCAN capture holds them.
inline constexpr std::uint16_t kCanCaptureLinkType = 227;  // LINKTYPE_CAN_SOCKETCAN

// Serial packets use LINKTYPE_USER0, the first of the link types reserved for private use
// (LINKTYPE_USER0..15 = 147..162), so no registered link type is taken over.
inline constexpr std::uint16_t kFirstUserLinkType = 147;
inline constexpr std::uint16_t kSerialCaptureLinkType = kFirstUserLinkType;

// A serial packet is one pseudo-header byte naming the protocol direction, then the wire bytes
// (COBS frames with their delimiters). The byte states the direction absolutely, whichever end
// captured, and survives conversion to pcap, which has no per-packet direction of its own.
inline constexpr std::uint8_t kSerialCaptureHostToFirmware = 0;
inline constexpr std::uint8_t kSerialCaptureFirmwareToHost = 1;

constexpr std::uint8_t serial_capture_direction(Direction direction) {
  return direction == Direction::HostToFirmware ? kSerialCaptureHostToFirmware : kSerialCaptureFirmwareToHost;
}

}  // namespace hil::protocol
