// The plant channel's records (plant_exchange.hpp) survive the wire both ways, field by field,
// and bytes that are not a record are refused instead of read as one.
#include "hil/emulator/firmware/plant_exchange.hpp"

#include <gtest/gtest.h>

namespace {

namespace fw = hil::emulator::firmware;
namespace ex = hil::emulator::firmware::exchange;

TEST(PlantExchange, ARequestRoundTripsWithItsBridges) {
  ex::Request request;
  request.op = ex::Op::kAdvance;
  request.channel = 3;
  request.magic = ex::kMagic;
  request.wake_us = 0xFFFFFF10U;  // near the wrap of the microsecond counter
  request.event_instructions = 123456;
  request.bridges = {{{fw::BridgeState::kDrive, -399},
                      {fw::BridgeState::kShortBrake, 0},
                      {fw::BridgeState::kCoast, 250},
                      {fw::BridgeState::kDrive, 399}}};
  ex::Request decoded;
  ASSERT_TRUE(ex::decode(ex::encode(request), decoded));
  EXPECT_EQ(decoded.op, ex::Op::kAdvance);
  EXPECT_EQ(decoded.channel, 3);
  EXPECT_EQ(decoded.magic, ex::kMagic);
  EXPECT_EQ(decoded.wake_us, 0xFFFFFF10U);
  EXPECT_EQ(decoded.event_instructions, 123456U);
  for (std::size_t port = 0; port < fw::kMotorPorts; ++port) {
    EXPECT_EQ(decoded.bridges[port].state, request.bridges[port].state) << port;
    EXPECT_EQ(decoded.bridges[port].duty_counts, request.bridges[port].duty_counts) << port;
  }
}

TEST(PlantExchange, AReplyRoundTripsBitExactly) {
  ex::Reply reply;
  reply.status = ex::Status::kReached;
  reply.mcu_faults = ex::kHeldInReset | ex::kResetNow;
  reply.time_us = 4'000'000'123U;
  reply.watchdog_timeout_ms = 250;
  reply.speed_mode_at_boot = true;
  reply.terminals = {4095, 17};
  reply.counts = 2048;
  reply.imu = {{1.5F, -0.25F, 1e-7F}, {9.80665F, -3.0F, 0.0F}, 359.99F};
  reply.analog = {0, 1, 2, 3, 4093, 4094, 4095, 7};
  reply.digital_bits = 0x8001;
  ex::Reply decoded;
  ASSERT_TRUE(ex::decode(ex::encode(reply), decoded));
  EXPECT_EQ(decoded.status, ex::Status::kReached);
  EXPECT_EQ(decoded.mcu_faults, reply.mcu_faults);
  EXPECT_EQ(decoded.time_us, reply.time_us);
  EXPECT_EQ(decoded.watchdog_timeout_ms, 250U);
  EXPECT_TRUE(decoded.speed_mode_at_boot);
  EXPECT_EQ(decoded.terminals.high_counts, 4095);
  EXPECT_EQ(decoded.terminals.low_counts, 17);
  EXPECT_EQ(decoded.counts, 2048);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    EXPECT_EQ(decoded.imu.gyro_dps[axis], reply.imu.gyro_dps[axis]);
    EXPECT_EQ(decoded.imu.accel_m_s2[axis], reply.imu.accel_m_s2[axis]);
  }
  EXPECT_EQ(decoded.imu.heading_cw_deg, 359.99F);
  EXPECT_EQ(decoded.analog, reply.analog);
  EXPECT_EQ(decoded.digital_bits, 0x8001);
}

TEST(PlantExchange, BytesThatAreNotARecordAreRefused) {
  ex::Request request;
  request.op = ex::Op::kReadImu;
  ex::RequestBytes bytes = ex::encode(request);
  bytes[0] = 0;  // no such operation
  EXPECT_FALSE(ex::decode(bytes, request));
  bytes = ex::encode(ex::Request{});
  bytes[16] = 7;  // port 0's bridge state out of range
  EXPECT_FALSE(ex::decode(bytes, request));
  ex::ReplyBytes reply_bytes = ex::encode(ex::Reply{});
  reply_bytes[0] = 9;
  ex::Reply reply;
  EXPECT_FALSE(ex::decode(reply_bytes, reply));
}

}  // namespace
