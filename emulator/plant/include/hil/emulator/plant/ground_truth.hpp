#pragma once
// What really happened in the plant, for tests and reports; the firmware never sees this.
#include <array>
#include <cstdint>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/plant/faults.hpp"

namespace hil::emulator::plant {

// World frame: x east, y north; heading CCW from +x.
struct PoseWorld {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
};

// Body frame, named by direction so the stack's right-positive vy cannot be confused with it.
struct VelocityBody {
  double forward_m_s = 0.0;
  double left_m_s = 0.0;
  double yaw_rate_rad_s = 0.0;        // CCW positive
};

struct WheelTruth {
  double angular_speed_rad_s = 0.0;   // positive rolls the robot forward
  double motor_current_a = 0.0;       // positive drives the wheel forward
  firmware::BridgeState bridge = firmware::BridgeState::kCoast;
  std::int16_t duty_counts = 0;       // as it reaches this wheel's motor, after wiring polarity
  bool slipping = false;              // contact slip beyond the friction model's slip speed
};

struct GroundTruth {
  std::uint64_t time_us = 0;
  PoseWorld pose_world;
  VelocityBody velocity_body;
  std::uint8_t wheel_count = 0;
  std::array<WheelTruth, kMaxWheels> wheels{};
  double battery_terminal_v = 0.0;
  double battery_current_a = 0.0;
  bool chassis_in_contact = false;    // touching a wall or obstacle
  bool bumper_pressed = false;
};

}  // namespace hil::emulator::plant
