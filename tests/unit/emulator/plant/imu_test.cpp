// IMU: gyro bias and drift, the fused heading as the firmware reports it, mounting and faults.
#include <gtest/gtest.h>

#include <algorithm>

#include "plant_test_support.hpp"

namespace hil::emulator {
namespace {

using plant_test::floor_config;
using plant_test::hold;

PlantConfig exact_imu_config() {
  PlantConfig config = floor_config("mecanum.yaml");
  config.imu.gyro_bias_dps = 0.0;
  config.imu.bias_walk_dps_per_sqrt_s = 0.0;
  config.imu.gyro_noise_dps = 0.0;
  config.imu.accel_noise_m_s2 = 0.0;
  return config;
}

constexpr std::int16_t kSpinCcw[4] = {-200, 200, -200, 200};  // FL FR BL BR: wz > 0

TEST(Imu, HeadingDriftsWithTheGyroBiasClockwisePositive) {
  Plant plant(exact_imu_config(), 1);
  plant.faults().imu_extra_bias_dps = 1.0;  // CCW bias
  plant.advance(10'000'000);
  const firmware::ImuSample sample = plant.read_imu();
  // 10 s at 1 deg/s CCW is 10 deg CCW, reported clockwise-positive in [0, 360): 350. 0.01 deg is
  // float resolution near 350.
  EXPECT_NEAR(sample.heading_cw_deg, 350.0, 0.01);
  EXPECT_NEAR(sample.gyro_dps[2], 1.0, 1e-5);
  // The robot itself never moved.
  EXPECT_EQ(plant.ground_truth().pose_world.heading_rad, 0.0);
}

TEST(Imu, DefaultBiasDriftsWithinMpuClassBounds) {
  Plant plant(floor_config("mecanum.yaml"), 21);
  plant.advance(60'000'000);
  double heading_cw_deg = plant.read_imu().heading_cw_deg;
  heading_cw_deg = heading_cw_deg > 180.0 ? heading_cw_deg - 360.0 : heading_cw_deg;
  // Initial bias sigma 0.1 deg/s plus the walk: a minute drifts by a few degrees, never zero.
  EXPECT_NE(heading_cw_deg, 0.0);
  EXPECT_LT(std::abs(heading_cw_deg), 30.0);
}

TEST(Imu, CounterClockwiseTurnReadsPositiveRateAndFallingHeading) {
  Plant plant(exact_imu_config(), 1);
  hold(plant, kSpinCcw, 500'000);
  const firmware::ImuSample sample = plant.read_imu();
  const GroundTruth truth = plant.ground_truth();
  ASSERT_GT(truth.velocity_body.yaw_rate_rad_s, 0.5);
  EXPECT_NEAR(sample.gyro_dps[2], truth.velocity_body.yaw_rate_rad_s * 180.0 / 3.14159265358979, 1e-3);
  // Heading CW = -(CCW heading), so a CCW turn brings it down from 360.
  const double expected_cw = 360.0 - truth.pose_world.heading_rad * 180.0 / 3.14159265358979;
  // 0.1 deg: the fusion integrates the rate at the physics step, Box2D integrates the pose.
  EXPECT_NEAR(sample.heading_cw_deg, expected_cw, 0.1);
}

TEST(Imu, SignErrorFaultAndUpsideDownMountingNegateYaw) {
  Plant faulty(exact_imu_config(), 1);
  faulty.faults().imu_yaw_sign_error = true;
  hold(faulty, kSpinCcw, 300'000);
  EXPECT_LT(faulty.read_imu().gyro_dps[2], -20.0);

  PlantConfig flipped = exact_imu_config();
  flipped.imu.mounting = {{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}}};
  Plant upside_down(flipped, 1);
  hold(upside_down, kSpinCcw, 300'000);
  const firmware::ImuSample sample = upside_down.read_imu();
  EXPECT_LT(sample.gyro_dps[2], -20.0);
  EXPECT_NEAR(sample.accel_m_s2[2], -9.80665, 0.5);  // 0.5: the spin's own acceleration
}

TEST(Imu, AccelerometerSeesGravityAtRest) {
  Plant plant(exact_imu_config(), 1);
  plant.advance(100'000);
  const firmware::ImuSample sample = plant.read_imu();
  EXPECT_NEAR(sample.accel_m_s2[2], 9.80665, 1e-4);
  EXPECT_NEAR(sample.accel_m_s2[0], 0.0, 1e-4);
}


// The firmware polls the IMU every 20 ms; a wall stops the body within one 1 ms physics step. The
// low-pass must spread that stop over enough polls that the readings, summed as a host would
// integrate them, still give the body's velocity change, whatever the phase of the polls.
TEST(Imu, PolledAccelerationIntegratesToTheVelocityChangeOfAWallCollision) {
  PlantConfig config = exact_imu_config();
  config.map.walls.push_back({{0.5, -1.0}, {0.5, 1.0}});
  constexpr std::uint32_t kPollUs = 20'000;
  for (std::uint32_t phase_us = 0; phase_us < kPollUs; phase_us += 5'000) {
    Plant plant(config, 3);
    hold(plant, {340, 340, 340, 340}, phase_us);
    double integrated_m_s = 0.0;
    double peak_speed_m_s = 0.0;
    for (std::uint32_t t = 0; t < 3'000'000; t += kPollUs) {
      hold(plant, {340, 340, 340, 340}, kPollUs);
      integrated_m_s += static_cast<double>(plant.read_imu().accel_m_s2[0]) * (kPollUs * 1e-6);
      peak_speed_m_s = std::max(peak_speed_m_s, plant.ground_truth().velocity_body.forward_m_s);
    }
    const GroundTruth truth = plant.ground_truth();
    ASSERT_TRUE(truth.chassis_in_contact) << "the robot never reached the wall";
    ASSERT_GT(peak_speed_m_s, 0.1);
    // At the wall the body is still, so the sum must come back to zero: within 10 % of the speed
    // it lost there (the two-stage 5 Hz filter sampled at 50 Hz integrates to 0.92..1.04 of a
    // step's velocity change, by the phase of the polls).
    EXPECT_NEAR(integrated_m_s, truth.velocity_body.forward_m_s, 0.1 * peak_speed_m_s)
        << "polls at phase " << phase_us << " us";
  }
}

}  // namespace
}  // namespace hil::emulator
