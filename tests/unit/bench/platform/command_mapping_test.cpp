// Stack motor commands -> wire messages: scaling, clamping to the wire ranges, and NaN.
#include "hil/bench/session/command_mapping.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace hil::bench::session {
namespace {

namespace proto = hil::protocol;
using stack::MotorCommand;

template <class Message>
Message as(const WireCommand& wire) {
  EXPECT_TRUE(std::holds_alternative<Message>(wire.message));
  return std::get<Message>(wire.message);
}

TEST(CommandMapping, PwmPercentIsTimesFourClampedTo399) {
  EXPECT_EQ(as<proto::MotorPwm>(to_wire(2, MotorCommand::pwm(50.0))), (proto::MotorPwm{2, 200}));
  EXPECT_EQ(as<proto::MotorPwm>(to_wire(2, MotorCommand::pwm(-12.4))), (proto::MotorPwm{2, -50}));
  const WireCommand full = to_wire(0, MotorCommand::pwm(100.0));
  EXPECT_EQ(as<proto::MotorPwm>(full), (proto::MotorPwm{0, 399}));
  EXPECT_TRUE(full.clamped);
  EXPECT_EQ(as<proto::MotorPwm>(to_wire(0, MotorCommand::pwm(-250.0))), (proto::MotorPwm{0, -399}));
  EXPECT_FALSE(to_wire(0, MotorCommand::pwm(99.0)).clamped);
}

TEST(CommandMapping, VelocityIsInBemfCountsClampedToTheWireRange) {
  EXPECT_EQ(as<proto::MotorVelocity>(to_wire(1, MotorCommand::velocity(612.6))),
            (proto::MotorVelocity{1, 613}));
  const WireCommand fast = to_wire(1, MotorCommand::velocity(-2600.0));
  EXPECT_EQ(as<proto::MotorVelocity>(fast), (proto::MotorVelocity{1, -2000}));
  EXPECT_TRUE(fast.clamped);
}

TEST(CommandMapping, MoveToPositionKeepsTheFirmwareDefaultForNonPositiveLimits) {
  EXPECT_EQ(as<proto::MotorPosition>(to_wire(3, MotorCommand::move_to(-4000, 0.0))),
            (proto::MotorPosition{3, -4000, 0}));
  EXPECT_EQ(as<proto::MotorPosition>(to_wire(3, MotorCommand::move_to(10, 450.4))),
            (proto::MotorPosition{3, 10, 450}));
  const WireCommand extreme =
      to_wire(3, MotorCommand::move_to(std::numeric_limits<std::int32_t>::min(), 9000.0));
  EXPECT_EQ(as<proto::MotorPosition>(extreme), (proto::MotorPosition{3, -2147483647, 2000}));
  EXPECT_TRUE(extreme.clamped);
}

TEST(CommandMapping, CoastBrakeAndNonFiniteValues) {
  EXPECT_EQ(as<proto::MotorStop>(to_wire(0, MotorCommand::coast())), (proto::MotorStop{0, false}));
  EXPECT_EQ(as<proto::MotorStop>(to_wire(0, MotorCommand::brake())), (proto::MotorStop{0, true}));
  const WireCommand nan =
      to_wire(1, MotorCommand::velocity(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(as<proto::MotorStop>(nan), (proto::MotorStop{1, false}));
  EXPECT_TRUE(nan.invalid);
  EXPECT_TRUE(to_wire(1, MotorCommand::pwm(std::numeric_limits<double>::infinity())).invalid);
}

TEST(CommandMapping, BemfOffsetIsClampedToPlusMinus500) {
  bool clamped = false;
  EXPECT_EQ(bemf_offset_to_wire(33, clamped), 33);
  EXPECT_FALSE(clamped);
  EXPECT_EQ(bemf_offset_to_wire(-900, clamped), -500);
  EXPECT_TRUE(clamped);
}

}  // namespace
}  // namespace hil::bench::session
