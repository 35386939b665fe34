// The reversed-motor finding: one wheel turning against its own port's command names that
// motor, whatever the stack did to fight it; swapped ports and declared inversions do not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hil/bench/scenario/wheel_pattern.hpp"

namespace hil::bench::scenario {
namespace {

using ::testing::HasSubstr;
using C = CommandSign;
using W = WheelDirection;

const std::vector<std::string> kDifferential = {"left", "right"};
const std::vector<std::string> kMecanum = {"front_left", "front_right", "back_left", "back_right"};

std::vector<stack::MotorCalibration> motors(std::vector<std::pair<std::uint8_t, bool>> ports) {
  std::vector<stack::MotorCalibration> out;
  for (const auto& [port, inverted] : ports) {
    stack::MotorCalibration motor;
    motor.port = port;
    motor.inverted = inverted;
    out.push_back(motor);
  }
  return out;
}

TEST(Polarity, NamesTheReversedMotorWhileTheStackFightsIt) {
  // Driving forward with the right motor reversed: the robot spins, the heading loop drives the
  // left wheel backwards too, so both wheels are "wrong" but only the right one disobeys.
  const std::vector<W> wheels = {W::backward, W::backward};
  const std::vector<C> commands = {C::negative, C::positive, C::zero, C::zero};
  const auto finding = explain_polarity(wheels, commands, motors({{0, false}, {1, false}}), kDifferential);
  ASSERT_TRUE(finding.has_value());
  EXPECT_THAT(*finding, HasSubstr("right turned backward while port 1 was commanded positive"));
  EXPECT_THAT(*finding, HasSubstr("'inverted' flag"));
}

TEST(Polarity, FollowsTheRobotFilesPorts) {
  // back_left is on port 3 here; its wheel turned against port 3's command.
  const std::vector<W> wheels = {W::forward, W::forward, W::backward, W::forward};
  const std::vector<C> commands = {C::positive, C::positive, C::positive, C::positive};
  const auto finding = explain_polarity(
      wheels, commands, motors({{2, false}, {0, false}, {3, false}, {1, false}}), kMecanum);
  ASSERT_TRUE(finding.has_value());
  EXPECT_THAT(*finding, HasSubstr("back-left turned backward while port 3 was commanded positive"));
}

TEST(Polarity, DeclaredInversionIsObeyed) {
  // Right motors declared inverted: negative on the wire turns them forward.
  const std::vector<W> wheels = {W::forward, W::forward, W::forward, W::forward};
  const std::vector<C> commands = {C::positive, C::negative, C::positive, C::negative};
  EXPECT_FALSE(explain_polarity(wheels, commands,
                                motors({{0, false}, {1, true}, {2, false}, {3, true}}), kMecanum));
}

TEST(Polarity, SwappedPortsAreNotOneReversedMotor) {
  // Front-right and back-right swapped during a strafe right: both disobey their own port.
  const std::vector<W> wheels = {W::forward, W::forward, W::backward, W::backward};
  const std::vector<C> commands = {C::positive, C::negative, C::negative, C::positive};
  EXPECT_FALSE(explain_polarity(wheels, commands,
                                motors({{0, false}, {1, false}, {2, false}, {3, false}}), kMecanum));
}

TEST(Polarity, StillWheelsAndIdlePortsSayNothing) {
  // A blocked wheel stays still under its command: that is a stall, not a reversal.
  const std::vector<W> wheels = {W::still, W::forward};
  const std::vector<C> commands = {C::positive, C::positive, C::zero, C::zero};
  EXPECT_FALSE(explain_polarity(wheels, commands, motors({{0, false}, {1, false}}), kDifferential));
}

}  // namespace
}  // namespace hil::bench::scenario
