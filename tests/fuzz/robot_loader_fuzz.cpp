// Arbitrary YAML text into the robot-file loader. The only exception allowed out is the files'
// hil::config::FileError, naming the source first so the user can find the line; anything else (a
// yaml-cpp exception, std::out_of_range from a conversion, a crash) is a finding. A file that
// loads must hold what the loader promises: its drivetrain's motors on distinct ports and
// finite, positive geometry.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "hil/stack/robot_file.hpp"

namespace {

using namespace hil::stack;

const std::string kSource = "fuzz-robot.yaml";

bool positive_finite(double value) { return std::isfinite(value) && value > 0.0; }

void check_loaded(const RobotConfig& config) {
  HIL_FUZZ_CHECK(drivetrain_of(config.motors) == config.geometry.drivetrain,
                 "the motors are not the drivetrain's wheels");
  unsigned ports_used = 0;
  for_each_wheel(config.motors, [&](auto, const MotorCalibration& motor) {
    HIL_FUZZ_CHECK(motor.port <= 3, "motor port outside 0..3");
    HIL_FUZZ_CHECK((ports_used & (1U << motor.port)) == 0, "two motors share a port");
    ports_used |= 1U << motor.port;
    HIL_FUZZ_CHECK(positive_finite(motor.ticks_to_rad), "ticks_to_rad not finite and positive");
  });
  HIL_FUZZ_CHECK(positive_finite(config.geometry.wheel_radius_m), "wheel radius not finite and positive");
  HIL_FUZZ_CHECK(positive_finite(config.geometry.wheelbase_m), "wheelbase not finite and positive");
  HIL_FUZZ_CHECK(config.geometry.drivetrain == Drivetrain::differential ||
                     positive_finite(config.geometry.track_width_m),
                 "mecanum track width not finite and positive");
  HIL_FUZZ_CHECK(positive_finite(config.limits.max_speed_m_s) &&
                     positive_finite(config.limits.acceleration_m_s2) &&
                     positive_finite(config.limits.max_turn_rate_rad_s) &&
                     positive_finite(config.limits.max_wheel_speed_rad_s),
                 "a motion limit is not finite and positive");
  HIL_FUZZ_CHECK(positive_finite(config.control_period_s), "control period not finite and positive");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    check_loaded(parse_robot_file(text, kSource).config);
  } catch (const hil::config::FileError& error) {
    const std::string_view message = error.what();
    const std::string what = "FileError does not start with the source name: " + std::string(message);
    HIL_FUZZ_CHECK(message.starts_with(kSource + ":") && message.size() > kSource.size() + 1, what.c_str());
  }
  return 0;
}
