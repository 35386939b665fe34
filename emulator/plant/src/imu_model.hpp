#pragma once
// MPU-9250 class IMU with on-chip 6-axis fusion: gyro with per-axis bias that random-walks,
// white noise per sample, accelerometer, and the fused heading the real firmware reports:
// integrated from the biased gyro (no magnetometer), so it drifts. The accelerometer goes through
// the chip's digital low-pass. Readings are in the board frame: board = mounting * body.
#include <array>
#include <cstdint>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/plant/config.hpp"
#include "hil/emulator/plant/faults.hpp"
#include "hil/emulator/rng.hpp"

namespace hil::emulator::plant {

using Vec3 = std::array<double, 3>;

class ImuModel {
 public:
  ImuModel(const ImuConfig& config, std::uint64_t seed);

  // Once per physics step with the chassis motion over that step (body frame, z up).
  void update(double dt_s, double yaw_rate_rad_s, const Vec3& accel_body_m_s2,
              const PlantFaults& faults);
  firmware::ImuSample sample(const PlantFaults& faults);

  template <typename Hasher>
  void hash_into(Hasher& hasher) const {
    rng_.hash_into(hasher);
    for (std::size_t axis = 0; axis < 3; ++axis) {
      hasher.add(bias_rad_s_[axis]);
      hasher.add(rate_board_rad_s_[axis]);
      hasher.add(accel_stage_m_s2_[axis]);
      hasher.add(accel_board_m_s2_[axis]);
    }
    hasher.add(heading_ccw_rad_);
  }

 private:
  Vec3 to_board(const Vec3& body) const;

  ImuConfig config_;
  Rng rng_;
  Vec3 bias_rad_s_{};
  Vec3 rate_board_rad_s_{};   // true rate plus bias, what the fusion integrates
  double blend_dt_s_ = 0.0;  // the step accel_blend_ was computed for
  double accel_blend_ = 0.0;
  // The low-pass's two stages; the second is the reading.
  Vec3 accel_stage_m_s2_{};
  Vec3 accel_board_m_s2_{};
  double heading_ccw_rad_ = 0.0;
};

}  // namespace hil::emulator::plant
