#include "hil/transport/pcapng_writer.hpp"

#include <algorithm>
#include <string_view>

#include "hil/protocol/capture.hpp"
#include "hil/protocol/serial.hpp"

namespace hil::transport {
namespace {

// Block types and option codes of the pcapng specification (IETF draft-ietf-opsawg-pcapng).
constexpr std::uint32_t kSectionHeaderBlock = 0x0A0D0D0A;
constexpr std::uint32_t kInterfaceDescriptionBlock = 1;
constexpr std::uint32_t kEnhancedPacketBlock = 6;
constexpr std::uint32_t kByteOrderMagic = 0x1A2B3C4D;
constexpr std::uint16_t kOptEndOfOpt = 0;
constexpr std::uint16_t kOptComment = 1;
constexpr std::uint16_t kShbUserAppl = 4;
constexpr std::uint16_t kIfName = 2;
constexpr std::uint16_t kIfDescription = 3;
constexpr std::uint16_t kIfTsresol = 9;
constexpr std::uint16_t kEpbFlags = 2;
constexpr std::uint8_t kMicrosecondResolution = 6;  // if_tsresol: 10^-6 s per tick
constexpr std::uint32_t kEpbInbound = 1;
constexpr std::uint32_t kEpbOutbound = 2;
// A serial stream without delimiters (noise) is cut into packets of at most this size.
constexpr std::size_t kMaxSerialPacketBytes = 4096;

// One block, built little-endian in memory: type, total length, body, total length again.
class Block {
 public:
  explicit Block(std::uint32_t type) {
    u32(type);
    u32(0);  // total length, set by write_to
  }
  void u16(std::uint16_t value) { little_endian(value); }
  void u32(std::uint32_t value) { little_endian(value); }
  void bytes(std::span<const std::uint8_t> data) {
    data_.insert(data_.end(), data.begin(), data.end());
    data_.resize((data_.size() + 3U) / 4U * 4U, 0);
  }
  void option(std::uint16_t code, std::span<const std::uint8_t> value) {
    u16(code);
    u16(static_cast<std::uint16_t>(value.size()));
    bytes(value);
  }
  void option(std::uint16_t code, std::string_view text) {
    option(code, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  }
  void end_options() {
    u16(kOptEndOfOpt);
    u16(0);
  }
  void write_to(std::ostream& out) {
    const auto total = static_cast<std::uint32_t>(data_.size() + 4U);
    u32(total);
    std::copy_n(data_.end() - 4, 4, data_.begin() + 4);
    out.write(reinterpret_cast<const char*>(data_.data()), static_cast<std::streamsize>(data_.size()));
    out.flush();  // a crashed run still leaves its traffic on disk, as the candump writer does
  }

 private:
  template <class T>
  void little_endian(T value) {
    for (unsigned i = 0; i < sizeof(T); ++i) {
      data_.push_back(static_cast<std::uint8_t>(value >> (8U * i)));
    }
  }

  std::vector<std::uint8_t> data_;
};

}  // namespace

PcapngWriter::PcapngWriter(std::ostream& out, CaptureSide side) : out_(out), side_(side) {
  Block shb(kSectionHeaderBlock);
  shb.u32(kByteOrderMagic);
  shb.u16(1);  // major version
  shb.u16(0);  // minor version
  shb.u32(0xFFFFFFFFU);  // section length: not given (64-bit -1)
  shb.u32(0xFFFFFFFFU);
  shb.option(kOptComment, side == CaptureSide::kHost
                              ? "hilbench wire capture at the host; timestamps are the run's time since its start"
                              : "hilbench wire capture at the firmware; timestamps are the run's time since its start");
  shb.option(kShbUserAppl, side == CaptureSide::kHost ? "hilbench" : "hilemu");
  shb.end_options();
  shb.write_to(out_);
}

PcapngWriter::~PcapngWriter() { finish(); }

std::uint32_t PcapngWriter::interface_for(std::uint16_t link_type) {
  const bool serial = link_type == protocol::kSerialCaptureLinkType;
  std::optional<std::uint32_t>& known = serial ? serial_interface_ : can_interface_;
  if (known) {
    return *known;
  }
  Block idb(kInterfaceDescriptionBlock);
  idb.u16(link_type);
  idb.u16(0);  // reserved
  idb.u32(0);  // snap length: no limit
  idb.option(kIfName, serial ? "serial" : "can");
  idb.option(kIfDescription,
             serial ? "hilbench serial link: a direction byte (0 host to firmware, 1 firmware to host), then COBS frames"
                    : "hilbench CAN link: identifier message id << 4 | node id; payload, then the rolling counter");
  const std::uint8_t resolution[] = {kMicrosecondResolution};
  idb.option(kIfTsresol, resolution);
  idb.end_options();
  idb.write_to(out_);
  known = interfaces_++;
  return *known;
}

void PcapngWriter::write_packet(std::uint32_t interface_id, std::chrono::microseconds time,
                                protocol::Direction direction, std::span<const std::uint8_t> data) {
  const auto ticks = static_cast<std::uint64_t>(time.count());
  Block epb(kEnhancedPacketBlock);
  epb.u32(interface_id);
  epb.u32(static_cast<std::uint32_t>(ticks >> 32U));
  epb.u32(static_cast<std::uint32_t>(ticks));
  epb.u32(static_cast<std::uint32_t>(data.size()));  // captured length
  epb.u32(static_cast<std::uint32_t>(data.size()));  // original length
  epb.bytes(data);
  const bool outbound = (side_ == CaptureSide::kHost) == (direction == protocol::Direction::HostToFirmware);
  const std::uint32_t flags = outbound ? kEpbOutbound : kEpbInbound;
  const std::uint8_t flag_bytes[] = {static_cast<std::uint8_t>(flags), 0, 0, 0};
  epb.option(kEpbFlags, flag_bytes);
  epb.end_options();
  epb.write_to(out_);
}

void PcapngWriter::write_pending(PendingSerial& pending, protocol::Direction direction) {
  write_packet(interface_for(protocol::kSerialCaptureLinkType), pending.time, direction, pending.bytes);
  pending.bytes.clear();
}

void PcapngWriter::write_serial(std::chrono::microseconds time, protocol::Direction direction,
                                std::span<const std::uint8_t> bytes) {
  PendingSerial& pending = pending_[static_cast<std::size_t>(direction)];
  pending.time = time;
  for (const std::uint8_t byte : bytes) {
    if (pending.bytes.empty()) {
      pending.bytes.push_back(protocol::serial_capture_direction(direction));
    }
    // Index 0 is the pseudo-header, so only a frame byte before the delimiter ends a frame.
    const bool ends_frame = byte == protocol::kFrameDelimiter && pending.bytes.size() > 1 &&
                            pending.bytes.back() != protocol::kFrameDelimiter;
    pending.bytes.push_back(byte);
    if (ends_frame || pending.bytes.size() >= kMaxSerialPacketBytes) {
      write_pending(pending, direction);
    }
  }
}

void PcapngWriter::write_can(std::chrono::microseconds time, protocol::Direction direction,
                             const protocol::CanFrame& frame) {
  // struct can_frame: 32-bit identifier in network byte order (LINKTYPE_CAN_SOCKETCAN), length,
  // three reserved bytes, eight data bytes.
  std::uint8_t packet[16] = {0, 0, static_cast<std::uint8_t>(frame.id >> 8U), static_cast<std::uint8_t>(frame.id),
                             frame.len};
  for (std::size_t i = 0; i < frame.len && i < protocol::kCanMaxDataBytes; ++i) {
    packet[8 + i] = frame.data[i];
  }
  write_packet(interface_for(protocol::kCanCaptureLinkType), time, direction, packet);
}

void PcapngWriter::finish() {
  for (const protocol::Direction direction : {protocol::Direction::HostToFirmware, protocol::Direction::FirmwareToHost}) {
    PendingSerial& pending = pending_[static_cast<std::size_t>(direction)];
    if (!pending.bytes.empty()) {
      write_pending(pending, direction);
    }
  }
}

}  // namespace hil::transport
