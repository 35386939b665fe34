// Arbitrary YAML text into the plant-file loader. The only exception allowed out is the files'
// hil::config::FileError with a location first; any other (a yaml-cpp exception, a standard
// library error) escapes and is a finding. A file that loads must pass
// validate_plant_config again and give a plant that steps to finite states, which is what the
// loader's stability checks promise.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <unistd.h>

#include "fuzz_check.hpp"
#include "hil/config/file_error.hpp"
#include "hil/emulator/plant.hpp"

namespace {

namespace fs = std::filesystem;
using namespace hil::emulator;

// The loader reads files only. The plant file sits in plants/ next to a maps/ link to the
// fixture maps, so the fixtures' "map: ../maps/arena.yaml" resolves as in the source tree. The
// directory is per process (ctest -j runs several) and removed at exit.
class PlantDir {
 public:
  PlantDir() : root_(fs::temp_directory_path() / ("hil-plant-fuzz-" + std::to_string(getpid()))) {
    fs::remove_all(root_);  // left over by a crashed run of an earlier process with this pid
    fs::create_directories(root_ / "plants");
    fs::create_directory_symlink(fs::path(HIL_SOURCE_DIR) / "fixtures" / "maps", root_ / "maps");
  }
  ~PlantDir() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  PlantDir(const PlantDir&) = delete;
  PlantDir& operator=(const PlantDir&) = delete;
  fs::path plant_file() const { return root_ / "plants" / "plant.yaml"; }

 private:
  fs::path root_;
};

const fs::path& plant_path() {
  static const PlantDir dir;
  static const fs::path path = dir.plant_file();
  return path;
}

bool finite_truth(const GroundTruth& truth) {
  bool finite = std::isfinite(truth.pose_world.x_m) && std::isfinite(truth.pose_world.y_m) &&
                std::isfinite(truth.pose_world.heading_rad) && std::isfinite(truth.velocity_body.forward_m_s) &&
                std::isfinite(truth.velocity_body.left_m_s) && std::isfinite(truth.velocity_body.yaw_rate_rad_s) &&
                std::isfinite(truth.battery_terminal_v) && std::isfinite(truth.battery_current_a);
  for (std::size_t i = 0; i < truth.wheel_count; ++i) {
    finite = finite && std::isfinite(truth.wheels[i].angular_speed_rad_s) &&
             std::isfinite(truth.wheels[i].motor_current_a);
  }
  return finite;
}

// 50 ms at full forward duty on every port: long enough for motor currents and the chassis to
// respond, short enough to keep thousands of executions per second.
void check_steps(const PlantConfig& config) {
  Plant plant(config, 1);
  for (std::uint8_t port = 0; port < firmware::kMotorPorts; ++port) {
    plant.set_bridge(port, firmware::BridgeState::kDrive, 399);
  }
  for (int step = 0; step < 50; ++step) {
    plant.advance(1000);
  }
  HIL_FUZZ_CHECK(finite_truth(plant.ground_truth()), "a loaded plant stepped to a non-finite state");
}

void check_error(const hil::config::FileError& error) {
  const std::string_view message = error.what();
  // The plant file or the map file it names comes first, as "path:" or "path:line:column:".
  const std::size_t colon = message.find(':');
  const std::string what = "the loader's error does not start with a file location: " + std::string(message);
  HIL_FUZZ_CHECK(colon != std::string_view::npos && colon > 0 &&
                     message.substr(0, colon).find(' ') == std::string_view::npos,
                 what.c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(plant_path(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    HIL_FUZZ_CHECK(out.good(), "cannot write the plant file for the loader");
  }
  PlantConfig config;
  try {
    config = load_plant_config(plant_path().string());
  } catch (const hil::config::FileError& error) {
    check_error(error);
    return 0;
  }
  validate_plant_config(config);
  check_steps(config);
  return 0;
}
