// The reversed-motor finding: one wheel turning against its own port's command names that
// motor, whatever the stack did to fight it; swapped ports and declared inversions do not.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "hil/bench/scenario/wheel_pattern.hpp"
#include "wheel_names.hpp"

namespace hil::bench::scenario {
namespace {

using ::testing::HasSubstr;
using C = CommandSign;
using W = WheelDirection;

const std::vector<std::string> kDifferential = {"left", "right"};
using test::kMecanum;

struct Wired {
  std::uint8_t port;
  bool inverted = false;
};

stack::MotorCalibration motor(Wired wired) {
  stack::MotorCalibration motor;
  motor.port = wired.port;
  motor.inverted = wired.inverted;
  return motor;
}

stack::Wheels<stack::MotorCalibration> differential(Wired left, Wired right) {
  stack::DifferentialWheels<stack::MotorCalibration> motors;
  motors[stack::DifferentialWheel::left] = motor(left);
  motors[stack::DifferentialWheel::right] = motor(right);
  return motors;
}

stack::Wheels<stack::MotorCalibration> mecanum(Wired front_left, Wired front_right, Wired back_left,
                                               Wired back_right) {
  stack::MecanumWheels<stack::MotorCalibration> motors;
  motors[stack::MecanumWheel::front_left] = motor(front_left);
  motors[stack::MecanumWheel::front_right] = motor(front_right);
  motors[stack::MecanumWheel::back_left] = motor(back_left);
  motors[stack::MecanumWheel::back_right] = motor(back_right);
  return motors;
}

TEST(Polarity, NamesTheReversedMotorWhileTheStackFightsIt) {
  // Driving forward with the right motor reversed: the robot spins, the heading loop drives the
  // left wheel backwards too, so both wheels are "wrong" but only the right one disobeys.
  const std::vector<W> wheels = {W::backward, W::backward};
  const std::vector<C> commands = {C::negative, C::positive, C::zero, C::zero};
  const auto finding = explain_polarity(wheels, commands, differential({0}, {1}), kDifferential);
  ASSERT_TRUE(finding.has_value());
  EXPECT_THAT(*finding, HasSubstr("right turned backward while port 1 was commanded positive"));
  EXPECT_THAT(*finding, HasSubstr("'inverted' flag"));
}

TEST(Polarity, FollowsTheRobotFilesPorts) {
  // back_left is on port 3 here; its wheel turned against port 3's command.
  const std::vector<W> wheels = {W::forward, W::forward, W::backward, W::forward};
  const std::vector<C> commands = {C::positive, C::positive, C::positive, C::positive};
  const auto finding = explain_polarity(
      wheels, commands, mecanum({2}, {0}, {3}, {1}), kMecanum);
  ASSERT_TRUE(finding.has_value());
  EXPECT_THAT(*finding, HasSubstr("back-left turned backward while port 3 was commanded positive"));
}

TEST(Polarity, PairsTheRobotsMotorWithThePlantsWheelOfTheSameName) {
  // The plant lists its wheels in an order of its own: back_left is its first wheel.
  const std::vector<std::string> plant_names = {"back_left", "front_left", "front_right",
                                                "back_right"};
  const std::vector<W> wheels = {W::backward, W::forward, W::forward, W::forward};
  const std::vector<C> commands = {C::positive, C::positive, C::positive, C::positive};
  const auto finding =
      explain_polarity(wheels, commands, mecanum({0}, {1}, {2}, {3}), plant_names);
  ASSERT_TRUE(finding.has_value());
  EXPECT_THAT(*finding, HasSubstr("back-left turned backward while port 2 was commanded positive"));
}

TEST(Polarity, DeclaredInversionIsObeyed) {
  // Right motors declared inverted: negative on the wire turns them forward.
  const std::vector<W> wheels = {W::forward, W::forward, W::forward, W::forward};
  const std::vector<C> commands = {C::positive, C::negative, C::positive, C::negative};
  EXPECT_FALSE(explain_polarity(wheels, commands,
                                mecanum({0}, {1, true}, {2}, {3, true}), kMecanum));
}

TEST(Polarity, SwappedPortsAreNotOneReversedMotor) {
  // Front-right and back-right swapped during a strafe right: both disobey their own port.
  const std::vector<W> wheels = {W::forward, W::forward, W::backward, W::backward};
  const std::vector<C> commands = {C::positive, C::negative, C::negative, C::positive};
  EXPECT_FALSE(explain_polarity(wheels, commands,
                                mecanum({0}, {1}, {2}, {3}), kMecanum));
}

TEST(Polarity, StillWheelsAndIdlePortsSayNothing) {
  // A blocked wheel stays still under its command: that is a stall, not a reversal.
  const std::vector<W> wheels = {W::still, W::forward};
  const std::vector<C> commands = {C::positive, C::positive, C::zero, C::zero};
  EXPECT_FALSE(explain_polarity(wheels, commands, differential({0}, {1}), kDifferential));
}

}  // namespace
}  // namespace hil::bench::scenario
