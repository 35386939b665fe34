#include "hil/stack/wheels.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace hil::stack {
namespace {

TEST(Wheels, AtReadsTheWheelOfItsOwnDrivetrain) {
  Wheels<int> wheels =
      make_wheels<int>(Drivetrain::mecanum, [](auto wheel) { return static_cast<int>(wheel) * 10; });
  EXPECT_EQ(at(wheels, MecanumWheel::back_left), 20);
  at(wheels, MecanumWheel::back_left) = 7;
  const Wheels<int>& read_only = wheels;
  EXPECT_EQ(at(read_only, MecanumWheel::back_left), 7);
}

// Mixing two robots' maps is a bug in the bench; the message must say which wheel of which
// drivetrain was asked of which, not std::bad_variant_access's bare "wrong index".
TEST(Wheels, AtOnTheOtherDrivetrainNamesBoth) {
  const Wheels<int> differential = make_wheels<int>(Drivetrain::differential, [](auto) { return 0; });
  try {
    (void)at(differential, MecanumWheel::front_right);
    FAIL() << "at() returned for a wheel the robot does not have";
  } catch (const std::logic_error& error) {
    EXPECT_THAT(error.what(), ::testing::HasSubstr("mecanum wheel front_right"));
    EXPECT_THAT(error.what(), ::testing::HasSubstr("differential robot's wheels"));
  }
}

}  // namespace
}  // namespace hil::stack
