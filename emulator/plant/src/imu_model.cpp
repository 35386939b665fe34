#include "imu_model.hpp"

#include <cmath>
#include <numbers>

namespace hil::emulator::plant {
namespace {
constexpr std::uint64_t kImuStream = 0x494D55;  // "IMU"
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kGravity_m_s2 = 9.80665;
}  // namespace

ImuModel::ImuModel(const ImuConfig& config, std::uint64_t seed)
    : config_(config), rng_(seed, kImuStream) {
  for (auto& bias : bias_rad_s_) {
    bias = config.gyro_bias_dps / kDegPerRad * rng_.gaussian();
  }
  // Powered up at rest: the filter holds gravity already, so no start-up transient is reported.
  accel_board_m_s2_ = to_board({0.0, 0.0, kGravity_m_s2});
  accel_stage_m_s2_ = accel_board_m_s2_;
}

Vec3 ImuModel::to_board(const Vec3& body) const {
  Vec3 board{};
  for (std::size_t row = 0; row < 3; ++row) {
    for (std::size_t col = 0; col < 3; ++col) {
      board[row] += config_.mounting[row][col] * body[col];
    }
  }
  return board;
}

void ImuModel::update(double dt_s, double yaw_rate_rad_s, const Vec3& accel_body_m_s2,
                      const PlantFaults& faults) {
  const double walk_rad_s = config_.bias_walk_dps_per_sqrt_s / kDegPerRad * std::sqrt(dt_s);
  for (auto& bias : bias_rad_s_) {
    bias += walk_rad_s * rng_.gaussian();
  }
  rate_board_rad_s_ = to_board({0.0, 0.0, yaw_rate_rad_s});
  for (std::size_t axis = 0; axis < 3; ++axis) {
    rate_board_rad_s_[axis] += bias_rad_s_[axis];
  }
  rate_board_rad_s_[2] += faults.imu_extra_bias_dps / kDegPerRad;
  if (faults.imu_yaw_sign_error) {
    rate_board_rad_s_[2] = -rate_board_rad_s_[2];
  }
  // The physics step is fixed: the exp is taken once, not at every step.
  if (dt_s != blend_dt_s_) {
    // Two equal first-order stages: the cascade's -3 dB point is sqrt(sqrt(2) - 1) = 0.6436 of
    // one stage's corner frequency.
    const double stage_time_constant_s =
        0.6436 / (2.0 * std::numbers::pi * config_.accel_bandwidth_hz);
    accel_blend_ = 1.0 - std::exp(-dt_s / stage_time_constant_s);
    blend_dt_s_ = dt_s;
  }
  const double blend = accel_blend_;
  const Vec3 specific_force = to_board({accel_body_m_s2[0], accel_body_m_s2[1],
                                        accel_body_m_s2[2] + kGravity_m_s2});
  for (std::size_t axis = 0; axis < 3; ++axis) {
    accel_stage_m_s2_[axis] += blend * (specific_force[axis] - accel_stage_m_s2_[axis]);
    accel_board_m_s2_[axis] += blend * (accel_stage_m_s2_[axis] - accel_board_m_s2_[axis]);
  }
  heading_ccw_rad_ = std::remainder(heading_ccw_rad_ + rate_board_rad_s_[2] * dt_s,
                                    2.0 * std::numbers::pi);
}

firmware::ImuSample ImuModel::sample(const PlantFaults& faults) {
  firmware::ImuSample sample;
  const double gyro_sigma_dps = config_.gyro_noise_dps * faults.noise_scale;
  const double accel_sigma = config_.accel_noise_m_s2 * faults.noise_scale;
  for (std::size_t axis = 0; axis < 3; ++axis) {
    sample.gyro_dps[axis] =
        static_cast<float>(rate_board_rad_s_[axis] * kDegPerRad + gyro_sigma_dps * rng_.gaussian());
    sample.accel_m_s2[axis] =
        static_cast<float>(accel_board_m_s2_[axis] + accel_sigma * rng_.gaussian());
  }
  double heading_cw_deg = std::fmod(-heading_ccw_rad_ * kDegPerRad, 360.0);
  if (heading_cw_deg < 0.0) {
    heading_cw_deg += 360.0;
  }
  // float rounding can turn 359.99999 into 360.0, outside the reported [0, 360) range.
  const auto heading = static_cast<float>(heading_cw_deg);
  sample.heading_cw_deg = heading >= 360.0F ? 0.0F : heading;
  return sample;
}

}  // namespace hil::emulator::plant
