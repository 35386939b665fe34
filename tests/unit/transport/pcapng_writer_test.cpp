// The pcapng writer's block layout and how it cuts a serial stream into packets. That tshark
// reads the result (times, directions, link types) is shown by tests/conformance.
#include <gtest/gtest.h>

#include <sstream>

#include "hil/protocol/capture.hpp"
#include "hil/transport/pcapng_writer.hpp"

namespace hil::transport {
namespace {

using protocol::Direction;
using std::chrono::microseconds;

std::uint32_t le32(const std::string& bytes, std::size_t at) {
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    value |= static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[at + i])) << (8U * i);
  }
  return value;
}

struct Block {
  std::uint32_t type = 0;
  std::string body;  // between the leading and trailing total length
};

// Walks the blocks, checking that both length fields agree and every block is 32-bit aligned.
std::vector<Block> blocks_of(const std::string& capture) {
  std::vector<Block> blocks;
  std::size_t at = 0;
  while (at < capture.size()) {
    const std::uint32_t length = le32(capture, at + 4);
    EXPECT_EQ(length % 4, 0U) << "block at " << at;
    EXPECT_LE(at + length, capture.size()) << "block at " << at;
    if (length % 4 != 0 || at + length > capture.size() || length < 12) {
      break;
    }
    EXPECT_EQ(le32(capture, at + length - 4), length) << "trailing length of the block at " << at;
    blocks.push_back({le32(capture, at), capture.substr(at + 8, length - 12)});
    at += length;
  }
  return blocks;
}

// Packet data of an Enhanced Packet Block.
std::string packet_data(const Block& epb) { return epb.body.substr(20, le32(epb.body, 12)); }

std::vector<std::uint8_t> bytes(std::initializer_list<int> values) {
  std::vector<std::uint8_t> out;
  for (const int v : values) {
    out.push_back(static_cast<std::uint8_t>(v));
  }
  return out;
}

TEST(PcapngWriter, StartsWithALittleEndianSectionHeader) {
  std::ostringstream out;
  { PcapngWriter writer(out, CaptureSide::kHost); }
  const std::vector<Block> blocks = blocks_of(out.str());
  ASSERT_EQ(blocks.size(), 1U);
  EXPECT_EQ(blocks[0].type, 0x0A0D0D0AU);
  EXPECT_EQ(le32(blocks[0].body, 0), 0x1A2B3C4DU);
  EXPECT_EQ(le32(blocks[0].body, 4), 1U) << "version 1.0";
}

TEST(PcapngWriter, DescribesEachLinkOnceWithMicrosecondTimestamps) {
  std::ostringstream out;
  {
    PcapngWriter writer(out, CaptureSide::kHost);
    writer.write_can(microseconds{5}, Direction::HostToFirmware, protocol::CanFrame{0x101, 2, {1, 7}});
    writer.write_can(microseconds{6}, Direction::FirmwareToHost, protocol::CanFrame{0x231, 1, {9}});
  }
  const std::vector<Block> blocks = blocks_of(out.str());
  ASSERT_EQ(blocks.size(), 4U);
  ASSERT_EQ(blocks[1].type, 1U) << "one interface description";
  EXPECT_EQ(le32(blocks[1].body, 0) & 0xFFFFU, protocol::kCanCaptureLinkType);
  EXPECT_NE(blocks[1].body.find(std::string("\x09\x00\x01\x00\x06", 5)), std::string::npos)
      << "if_tsresol option, 10^-6 s";
  EXPECT_EQ(blocks[2].type, 6U);
  EXPECT_EQ(le32(blocks[2].body, 8), 5U) << "timestamp low word, microseconds";
  EXPECT_EQ(packet_data(blocks[2]), std::string("\x00\x00\x01\x01\x02\x00\x00\x00\x01\x07\0\0\0\0\0\0", 16))
      << "struct can_frame, identifier big-endian";
}

TEST(PcapngWriter, CutsEachDirectionIntoOnePacketPerFrame) {
  std::ostringstream out;
  {
    PcapngWriter writer(out, CaptureSide::kHost);
    // Host to firmware: a flush delimiter, a frame split over two chunks, then a second frame.
    writer.write_serial(microseconds{1}, Direction::HostToFirmware, bytes({0x00, 0x03, 0x11}));
    writer.write_serial(microseconds{2}, Direction::FirmwareToHost, bytes({0x02, 0x22, 0x00}));
    writer.write_serial(microseconds{3}, Direction::HostToFirmware, bytes({0x22, 0x00, 0x02, 0x33, 0x00, 0x05}));
  }
  std::vector<std::string> packets;
  for (const Block& block : blocks_of(out.str())) {
    if (block.type == 6U) {
      packets.push_back(packet_data(block));
    }
  }
  // Each packet starts with the direction pseudo-header: 0 host to firmware, 1 firmware to host.
  ASSERT_EQ(packets.size(), 4U);
  EXPECT_EQ(packets[0], std::string("\x01\x02\x22\x00", 4));
  EXPECT_EQ(packets[1], std::string("\x00\x00\x03\x11\x22\x00", 6));
  EXPECT_EQ(packets[2], std::string("\x00\x02\x33\x00", 4));
  EXPECT_EQ(packets[3], std::string("\x00\x05", 2)) << "the cut-off frame at the end is kept";
}

TEST(PcapngWriter, FlagsDirectionRelativeToTheCapturingEnd) {
  for (const CaptureSide side : {CaptureSide::kHost, CaptureSide::kFirmware}) {
    std::ostringstream out;
    {
      PcapngWriter writer(out, side);
      writer.write_serial(microseconds{1}, Direction::HostToFirmware, bytes({0x01, 0x00}));
    }
    const std::vector<Block> blocks = blocks_of(out.str());
    ASSERT_EQ(blocks.size(), 3U);
    const std::string& epb = blocks[2].body;
    const std::size_t options = 20 + 4;  // header, then the 3-byte packet padded to 4
    EXPECT_EQ(le32(epb, options), 0x00040002U) << "epb_flags, 4 bytes";
    EXPECT_EQ(le32(epb, options + 4), side == CaptureSide::kHost ? 2U : 1U) << "outbound at the host, inbound at the firmware";
  }
}

}  // namespace
}  // namespace hil::transport
