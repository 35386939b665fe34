#pragma once
// The firmware end of an in-memory link, scripted by a test: sends chosen messages, decodes what
// the host sent. Lets the platform tests set up exactly the traffic a case needs (a foreign
// protocol version, a silent board, a reboot) without the emulator's physics.
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "hil/bench/session/clock.hpp"
#include "hil/protocol/can.hpp"
#include "hil/protocol/serial.hpp"
#include "hil/transport/inproc.hpp"

namespace hil::bench::session::test {

struct HostRecord {
  std::uint8_t id = 0;
  std::vector<std::uint8_t> payload;
  std::size_t frame = 0;  // index of the serial frame (or CAN frame) it came in
};

class ManualClock final : public Clock {
 public:
  [[nodiscard]] std::uint64_t now_us() const override { return now_us_; }
  void advance_ms(std::uint64_t ms) { now_us_ += ms * 1000U; }

 private:
  std::uint64_t now_us_ = 0;
};

class ScriptedFirmware {
 public:
  explicit ScriptedFirmware(transport::Endpoint& board) : board_(board) {}

  template <class Message>
  void send(const Message& message) {
    if (board_.medium() == transport::Medium::kCanFrames) {
      protocol::CanFrame frame;
      ASSERT_EQ(sender_.encode(message, frame), protocol::Error::Ok);
      ASSERT_TRUE(board_.write_frame(frame, std::chrono::milliseconds(0)).ok());
      return;
    }
    ASSERT_EQ(encoder_.add(message), protocol::Error::Ok);
    std::uint8_t wire[protocol::kMaxWireFrameBytes];
    const protocol::SizeResult framed = encoder_.finish(wire);
    ASSERT_EQ(framed.error, protocol::Error::Ok);
    ASSERT_TRUE(board_
                    .write_bytes(std::span<const std::uint8_t>(wire, framed.size),
                                 std::chrono::milliseconds(0))
                    .ok());
  }

  // Everything the host sent since the last call.
  std::vector<HostRecord> receive() {
    std::vector<HostRecord> out;
    if (board_.medium() == transport::Medium::kCanFrames) {
      for (;;) {
        auto frame = board_.read_frame();
        if (!frame.ok() || !frame->has_value()) return out;
        protocol::CanRecord record;
        if (receiver_.accept(**frame, record).status == protocol::CanRxStatus::Accepted) {
          out.push_back({record.id, {record.payload.begin(), record.payload.end()}, frames_++});
        }
      }
    }
    std::uint8_t chunk[256];
    for (;;) {
      auto got = board_.read_bytes(chunk);
      if (!got.ok() || *got == 0) return out;
      for (std::size_t i = 0; i < *got; ++i) {
        if (deframer_.push(chunk[i]).status != protocol::RxStatus::Frame) continue;
        for (const protocol::Record record : deframer_.frame().records) {
          out.push_back({record.id, {record.payload.begin(), record.payload.end()}, frames_});
        }
        ++frames_;
      }
    }
  }

 private:
  transport::Endpoint& board_;
  protocol::FrameEncoder encoder_;
  protocol::Deframer deframer_;
  protocol::CanSender sender_{protocol::kDefaultNodeId};
  protocol::CanReceiver receiver_{protocol::kDefaultNodeId};
  std::size_t frames_ = 0;
};

template <class Message>
std::vector<Message> records_of(const std::vector<HostRecord>& records) {
  std::vector<Message> out;
  for (const HostRecord& record : records) {
    Message message{};
    if (record.id == static_cast<std::uint8_t>(Message::kId) &&
        protocol::decode_payload(record.payload, message) == protocol::Error::Ok) {
      out.push_back(message);
    }
  }
  return out;
}

}  // namespace hil::bench::session::test
