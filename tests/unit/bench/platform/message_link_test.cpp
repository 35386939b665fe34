// MessageLink over an in-memory serial link: messages queued between flushes share frames and
// spill into further frames when one is full; corrupted input costs only the frame it hit and
// is counted.
#include "hil/bench/session/message_link.hpp"

#include <gtest/gtest.h>

#include <array>

#include "scripted_firmware.hpp"

namespace hil::bench::session {
namespace {

namespace proto = hil::protocol;
using test::records_of;

TEST(MessageLink, AFullFrameSpillsIntoTheNextAndNothingIsLost) {
  transport::InprocPair pair = transport::make_inproc_pair(transport::Medium::kByteStream);
  MessageLink link(*pair.a);
  test::ScriptedFirmware firmware(*pair.b);
  // 9 wire bytes per MotorPosition record: 122 bytes of records per frame hold 13 of them.
  for (std::int32_t i = 0; i < 30; ++i) {
    ASSERT_EQ(link.queue(proto::MotorPosition{static_cast<std::uint8_t>(i % 4), i * 100, 0}).error,
              proto::Error::Ok);
  }
  ASSERT_TRUE(link.flush(std::chrono::milliseconds(5)).ok());
  const auto records = firmware.receive();
  const auto positions = records_of<proto::MotorPosition>(records);
  ASSERT_EQ(positions.size(), 30U);
  for (std::int32_t i = 0; i < 30; ++i)
    EXPECT_EQ(positions[static_cast<std::size_t>(i)].goal_ticks, i * 100);
  EXPECT_EQ(records.back().frame, 2U);  // three frames: 13 + 13 + 4
  EXPECT_EQ(link.send_statistics().frames_sent, 3U);
  EXPECT_EQ(link.send_statistics().messages_queued, 30U);
}

TEST(MessageLink, ACorruptedFrameIsCountedAndTheNextOneIsReceived) {
  transport::InprocPair pair = transport::make_inproc_pair(transport::Medium::kByteStream);
  MessageLink link(*pair.a);
  test::ScriptedFirmware firmware(*pair.b);
  const std::array<std::uint8_t, 6> garbage{0x04, 0x11, 0x22, 0x33, 0x44, 0x00};
  ASSERT_TRUE(pair.b->write_bytes(garbage, std::chrono::milliseconds(0)).ok());
  firmware.send(proto::Battery{7.2F});
  std::vector<FirmwareMessage> received;
  const auto got =
      link.receive([&](const Inbound& inbound) { received.push_back(inbound.message); });
  ASSERT_TRUE(got.ok());
  EXPECT_EQ(*got, 1U);
  ASSERT_EQ(received.size(), 1U);
  EXPECT_TRUE(std::holds_alternative<proto::Battery>(received.front()));
  EXPECT_EQ(link.counters().rejected(), 1U);
  EXPECT_EQ(link.counters().frames_ok, 1U);
}

TEST(MessageLink, TheEncoderRefusesOutOfRangeValuesBeforeTheWire) {
  transport::InprocPair pair = transport::make_inproc_pair(transport::Medium::kCanFrames);
  MessageLink link(*pair.a);
  EXPECT_EQ(link.queue(proto::MotorPwm{0, 450}).error, proto::Error::OutOfRange);
  ASSERT_TRUE(link.flush(std::chrono::milliseconds(5)).ok());
  EXPECT_EQ(link.send_statistics().frames_sent, 0U);
}

}  // namespace
}  // namespace hil::bench::session
