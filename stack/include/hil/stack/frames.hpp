#pragma once

// Frame conventions of the whole stack, in one place.
//
// Body frame (docs/motion-stack.md's chassis convention): vx forward, vy positive to the robot's
// RIGHT, wz counter-clockwise positive. That triple is not right-handed, so every conversion
// between body and world goes through body_to_world()/world_to_body() below and nowhere else.
//
// World frame: x along the robot's forward direction at odometry reset, y to its LEFT, heading
// counter-clockwise positive (a conventional right-handed map frame). A robot facing +x world that
// strafes right (vy > 0) therefore moves toward -y world.

#include <numbers>

namespace hil::stack {

struct ChassisVelocity {
  double vx_m_s = 0.0;      // forward
  double vy_m_s = 0.0;      // positive to the robot's right
  double wz_rad_s = 0.0;    // counter-clockwise positive
};

struct WorldVelocity {
  double vx_m_s = 0.0;  // along world +x
  double vy_m_s = 0.0;  // along world +y (left of the start heading)
};

struct Pose2d {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;  // counter-clockwise positive, wrapped to (-pi, pi]
};

// Rotates a body-frame translation (vx forward, vy right) into the world frame at heading_rad.
[[nodiscard]] WorldVelocity body_to_world(double vx_m_s, double vy_right_m_s, double heading_rad);

// Inverse of body_to_world: the body-frame (vx forward, vy right) components of a world vector.
[[nodiscard]] ChassisVelocity world_to_body(const WorldVelocity& world, double heading_rad);

// Wraps an angle to (-pi, pi].
[[nodiscard]] double wrap_angle_rad(double angle_rad);

[[nodiscard]] constexpr double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }
[[nodiscard]] constexpr double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace hil::stack
