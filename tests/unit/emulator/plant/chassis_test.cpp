// The Box2D chassis: straight driving, mecanum strafing, the wiring mistakes docs/motion-stack.md's
// debugging heuristics describe, walls, low-friction floor and the floor/bumper sensors.
#include <gtest/gtest.h>

#include <cmath>

#include "plant_test_support.hpp"

namespace hil::emulator {
namespace {

using plant_test::floor_config;
using plant_test::hold;

GroundTruth drive(PlantConfig config, const std::int16_t (&duty)[4], std::uint32_t duration_us,
                  const PlantFaults& faults = {}) {
  Plant plant(config, 9);
  plant.faults() = faults;
  hold(plant, duty, duration_us);
  return plant.ground_truth();
}

TEST(MecanumChassis, EqualWheelSpeedsDriveStraight) {
  const GroundTruth truth = drive(floor_config("mecanum.yaml"), {300, 300, 300, 300}, 3'000'000);
  EXPECT_GT(truth.pose_world.x_m, 0.35);  // ~0.14 m/s for 3 s
  // The four drive units are identical, so only rounding can turn the robot: a hundredth of a
  // degree over half a metre, and under a millimetre sideways.
  EXPECT_LT(std::abs(truth.pose_world.heading_rad), 2e-4);
  EXPECT_LT(std::abs(truth.pose_world.y_m), 1e-3);
}

TEST(MecanumChassis, StrafePatternMovesSidewaysWithBoundedRotation) {
  // Seed inverse kinematics for a pure right strafe: FL +, FR -, BL -, BR +.
  const GroundTruth truth = drive(floor_config("mecanum.yaml"), {300, -300, -300, 300}, 3'000'000);
  // Heading 0 faces +x, so the robot's right is -y.
  EXPECT_LT(truth.pose_world.y_m, -0.25);
  EXPECT_LT(std::abs(truth.pose_world.x_m), 0.01);
  EXPECT_LT(std::abs(truth.pose_world.heading_rad), 2e-3);  // bounded rotation: ~0.1 deg
}

TEST(MecanumChassis, ReversedMotorRotatesWhileTranslating) {
  PlantFaults faults;
  faults.motor_reversed[0] = true;  // front-left
  const GroundTruth truth = drive(floor_config("mecanum.yaml"), {300, 300, 300, 300}, 1'000'000, faults);
  // Seed forward kinematics with w_fl = -w: vx = w r / 2, vy_right = -w r / 2 (left),
  // wz = w r / (2 L) > 0: the robot drifts left and turns CCW while it moves.
  EXPECT_GT(truth.velocity_body.yaw_rate_rad_s, 0.3);
  EXPECT_GT(truth.velocity_body.forward_m_s, 0.02);
  EXPECT_GT(truth.velocity_body.left_m_s, 0.02);
}

TEST(DifferentialChassis, EqualWheelSpeedsDriveStraight) {
  const GroundTruth truth = drive(floor_config("differential.yaml"), {300, 300, 0, 0}, 3'000'000);
  EXPECT_GT(truth.pose_world.x_m, 0.35);
  EXPECT_LT(std::abs(truth.pose_world.heading_rad), 2e-4);  // as for mecanum: rounding only
}

TEST(DifferentialChassis, ReversedMotorSpinsInPlace) {
  PlantFaults faults;
  faults.motor_reversed[1] = true;  // right
  const GroundTruth truth = drive(floor_config("differential.yaml"), {300, 300, 0, 0}, 1'000'000, faults);
  // Left forward, right backward: clockwise rotation about the axle centre.
  EXPECT_LT(truth.velocity_body.yaw_rate_rad_s, -1.0);
  EXPECT_LT(std::hypot(truth.pose_world.x_m, truth.pose_world.y_m), 0.01);
}

TEST(DifferentialChassis, SwappedPortsMirrorTheTurn) {
  const std::int16_t left_turn[4] = {120, 300, 0, 0};
  const GroundTruth healthy = drive(floor_config("differential.yaml"), left_turn, 1'000'000);
  EXPECT_GT(healthy.velocity_body.yaw_rate_rad_s, 0.3);
  PlantFaults faults;
  faults.port_permutation = {1, 0, 2, 3};
  const GroundTruth swapped = drive(floor_config("differential.yaml"), left_turn, 1'000'000, faults);
  // The mirror image: same speed, same turn rate, opposite sense (1 %: wall-free, identical units).
  EXPECT_NEAR(swapped.velocity_body.yaw_rate_rad_s, -healthy.velocity_body.yaw_rate_rad_s,
              0.01 * healthy.velocity_body.yaw_rate_rad_s);
  EXPECT_NEAR(swapped.velocity_body.forward_m_s, healthy.velocity_body.forward_m_s,
              0.01 * healthy.velocity_body.forward_m_s);
}

TEST(Walls, DrivingIntoAWallStallsTheRobot) {
  PlantConfig config = floor_config("mecanum.yaml");
  config.map.walls.push_back({{0.5, -1.0}, {0.5, 1.0}});
  Plant plant(config, 3);
  hold(plant, {340, 340, 340, 340}, 5'000'000);
  const GroundTruth truth = plant.ground_truth();
  // Stopped with its front at the wall (half length 0.11 m); 1 cm covers Box2D's contact slop.
  EXPECT_NEAR(truth.pose_world.x_m, 0.5 - config.chassis.length_m / 2.0, 0.01);
  EXPECT_LT(std::abs(truth.velocity_body.forward_m_s), 0.005);
  EXPECT_TRUE(truth.chassis_in_contact);
  EXPECT_TRUE(truth.bumper_pressed);
  EXPECT_TRUE(plant.read_digital(0));
  for (std::uint8_t wheel = 0; wheel < 4; ++wheel) {
    // The wheels spin against the floor's friction: slipping, and slowed below the ~4.4 rad/s
    // they reach when free by the kinetic friction torque (about a quarter of the drive torque
    // through a 45-degree roller), so by more than 10 %.
    EXPECT_TRUE(truth.wheels[wheel].slipping);
    EXPECT_LT(truth.wheels[wheel].angular_speed_rad_s, 0.9 * 4.4);
  }
}

TEST(Floor, LowFrictionPatchMakesWheelsSlipUnlessDisabled) {
  PlantConfig config = floor_config("mecanum.yaml");
  config.map.friction_patches.push_back({{-1.0, -1.0}, {1.0, 1.0}, 0.05});
  Plant slippery(config, 3);
  hold(slippery, {399, 399, 399, 399}, 300'000);
  EXPECT_TRUE(slippery.ground_truth().wheels[0].slipping);
  Plant dry(config, 3);
  dry.faults().low_friction_patches_enabled = false;
  hold(dry, {399, 399, 399, 399}, 300'000);
  EXPECT_FALSE(dry.ground_truth().wheels[0].slipping);
  // On the patch the robot gains far less speed in the same time.
  EXPECT_LT(slippery.ground_truth().velocity_body.forward_m_s, 0.5 * dry.ground_truth().velocity_body.forward_m_s);
}

TEST(Floor, ReflectanceSensorSeesTheTape) {
  PlantConfig config = floor_config("mecanum.yaml");
  config.map.tape_lines.push_back({{0.3, -1.0}, {0.3, 1.0}, 0.05});
  Plant plant(config, 3);
  EXPECT_LT(plant.read_analog(0), 600);  // floor: 200 counts, noise sigma 10
  for (std::uint8_t port = 0; port < 4; ++port) {
    plant.set_bridge(port, firmware::BridgeState::kDrive, 300);
  }
  double x_at_tape_m = -1.0;
  for (int ms = 0; ms < 5000 && x_at_tape_m < 0.0; ++ms) {
    plant.advance(1000);
    if (plant.read_analog(0) > 2000) {
      x_at_tape_m = plant.ground_truth().pose_world.x_m;
    }
  }
  // The sensor sits 0.10 m ahead of the centre and sees the tape from its near edge (0.275 m):
  // the centre is then at 0.175 m; 5 mm is a few physics steps of travel.
  EXPECT_NEAR(x_at_tape_m, 0.175, 0.005);
  EXPECT_EQ(plant.read_analog(7), 0);  // unconfigured channel
}

}  // namespace
}  // namespace hil::emulator
