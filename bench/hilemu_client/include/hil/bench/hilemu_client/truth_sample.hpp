#pragma once
// The plant's state at one instant, in the form every run session hands out: decoded from a
// spawned hilemu's control channel (hilemu_control.hpp), or read straight from the in-process
// plant (session/inproc_run_session.hpp). It lives with the control channel because that is the
// lowest part that produces one.
#include <array>
#include <cstdint>

#include "hil/emulator/plant/ground_truth.hpp"

namespace hil::bench::hilemu_client {

struct TruthSample {
  std::uint64_t time_us = 0;  // the emulator's simulated clock
  emulator::plant::PoseWorld pose_world;
  std::uint8_t wheel_count = 0;
  std::array<double, emulator::plant::kMaxWheels> wheel_speed_rad_s{};  // + rolls forward
};

}  // namespace hil::bench::hilemu_client
