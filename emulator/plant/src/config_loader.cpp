#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "hil/emulator/plant/config.hpp"
#include "yaml_section.hpp"

namespace hil::emulator::plant {
namespace {

constexpr double kMaxChassisSize_m = 2.0;
constexpr double kMaxWheelRadius_m = 0.25;
constexpr double kMaxMass_kg = 50.0;
constexpr const char* kDifferentialWheels[] = {"left", "right"};
constexpr const char* kMecanumWheels[] = {"front_left", "front_right", "back_left", "back_right"};

void read_motor(YamlSection section, MotorConfig& motor) {
  section.read_positive("resistance_ohm", motor.resistance_ohm);
  section.read_positive("inductance_h", motor.inductance_h);
  section.read_positive("ke_v_s_rad", motor.ke_v_s_rad);
  section.read_positive("kt_nm_a", motor.kt_nm_a);
  section.read_positive("gear_ratio", motor.gear_ratio);
  section.read_positive("rotor_inertia_kg_m2", motor.rotor_inertia_kg_m2);
  section.read_non_negative("wheel_inertia_kg_m2", motor.wheel_inertia_kg_m2);
  section.read_non_negative("viscous_nm_s_rad", motor.viscous_nm_s_rad);
  section.read_non_negative("coulomb_nm", motor.coulomb_nm);
  section.read_non_negative("stiction_nm", motor.stiction_nm);
  section.read_non_negative("diode_drop_v", motor.diode_drop_v);
  section.finish();
}

void read_battery(YamlSection section, BatteryConfig& battery) {
  section.read_positive("open_circuit_v", battery.open_circuit_v);
  section.read_non_negative("internal_resistance_ohm", battery.internal_resistance_ohm);
  section.read_non_negative("quiescent_current_a", battery.quiescent_current_a);
  section.read_positive("adc_divider", battery.adc_divider);
  section.finish();
}

void read_bemf(YamlSection section, BemfSenseConfig& bemf) {
  section.read_positive("divider", bemf.divider);
  section.read_non_negative("noise_counts", bemf.noise_counts);
  section.read_non_negative("offset_counts_min", bemf.offset_counts_min);
  section.read_non_negative("offset_counts_max", bemf.offset_counts_max);
  section.read_non_negative("gain_spread", bemf.gain_spread);
  section.read_fraction("glitch_probability", bemf.glitch_probability);
  section.finish();
}

void read_imu(YamlSection section, ImuConfig& imu) {
  section.read_non_negative("gyro_noise_dps", imu.gyro_noise_dps);
  section.read_non_negative("gyro_bias_dps", imu.gyro_bias_dps);
  section.read_non_negative("bias_walk_dps_per_sqrt_s", imu.bias_walk_dps_per_sqrt_s);
  section.read_non_negative("accel_noise_m_s2", imu.accel_noise_m_s2);
  section.read_positive("accel_bandwidth_hz", imu.accel_bandwidth_hz);
  const YAML::Node mounting = section.node("mounting");
  if (mounting.IsDefined()) {
    const auto bad = [&] {
      section.fail(mounting, "imu.mounting must be a 3x3 matrix of -1, 0, 1",
                   "write three rows like [[1, 0, 0], [0, 1, 0], [0, 0, 1]] (board = mounting * body)");
    };
    if (!mounting.IsSequence() || mounting.size() != 3) {
      bad();
    }
    for (std::size_t row = 0; row < 3; ++row) {
      if (!mounting[row].IsSequence() || mounting[row].size() != 3) {
        bad();
      }
      for (std::size_t col = 0; col < 3; ++col) {
        try {
          imu.mounting[row][col] = mounting[row][col].as<double>();
        } catch (const YAML::Exception&) {
          bad();
        }
      }
    }
  }
  section.finish();
}

void read_chassis(YamlSection section, ChassisConfig& chassis) {
  section.require({"kind"});
  chassis.kind = section.read_word("kind", {"differential", "mecanum"}) == 0 ? DriveKind::kDifferential
                                                                            : DriveKind::kMecanum;
  section.read_positive("mass_kg", chassis.mass_kg);
  section.read_positive("length_m", chassis.length_m);
  section.read_positive("width_m", chassis.width_m);
  section.read_positive("wheel_radius_m", chassis.wheel_radius_m);
  section.read_positive("wheelbase_m", chassis.wheelbase_m);
  section.read_positive("track_width_m", chassis.track_width_m);
  section.read_positive("friction_coefficient", chassis.friction_coefficient);
  section.read_positive("slip_speed_m_s", chassis.slip_speed_m_s);
  section.read_fraction("drive_load_fraction", chassis.drive_load_fraction);
  section.read_number("caster_x_m", chassis.caster_x_m);
  section.read_non_negative("caster_rolling_coefficient", chassis.caster_rolling_coefficient);
  section.read_bool("on_stand", chassis.on_stand);
  section.finish();
}

void read_wiring(YamlSection& root, PlantConfig& config) {
  std::vector<YamlSection> entries = root.list("wiring");
  if (entries.empty()) {
    config.wiring = default_wiring(config.chassis.kind);
    return;
  }
  const bool differential = config.chassis.kind == DriveKind::kDifferential;
  std::array<bool, kMaxWheels> wheel_taken{};
  for (YamlSection& entry : entries) {
    entry.require({"port", "wheel"});
    std::uint32_t port = 0;
    entry.read_uint("port", port, 0, firmware::kMotorPorts - 1U);
    if (config.wiring[port].connected) {
      entry.fail(entry.node("port"), "port " + std::to_string(port) + " is wired twice",
                 "give each port one wiring entry");
    }
    const int wheel = differential ? entry.read_word("wheel", {"left", "right"})
                                   : entry.read_word("wheel", {"front_left", "front_right", "back_left",
                                                               "back_right"});
    const auto wheel_index = static_cast<std::uint8_t>(wheel);
    if (wheel_taken[wheel_index]) {
      entry.fail(entry.node("wheel"),
                 std::string("wheel ") + (differential ? kDifferentialWheels : kMecanumWheels)[wheel_index] +
                     " is driven by two ports",
                 "wire each wheel to exactly one port");
    }
    wheel_taken[wheel_index] = true;
    const int polarity = entry.read_word("polarity", {"normal", "reversed"});
    config.wiring[port] = {true, wheel_index, polarity == 1 ? -1 : 1};
    entry.finish();
  }
}

void read_sensors(YamlSection& root, PlantConfig& config) {
  for (YamlSection& entry : root.list("analog_sensors")) {
    entry.require({"channel", "kind"});
    AnalogSensorConfig sensor;
    std::uint32_t channel = 0;
    entry.read_uint("channel", channel, 0, 255);
    sensor.channel = static_cast<std::uint8_t>(channel);
    entry.read_word("kind", {"reflectance"});
    entry.read_number("x_m", sensor.x_m);
    entry.read_number("y_m", sensor.y_m);
    entry.read_non_negative("floor_counts", sensor.floor_counts);
    entry.read_non_negative("tape_counts", sensor.tape_counts);
    entry.read_non_negative("noise_counts", sensor.noise_counts);
    entry.finish();
    config.analog_sensors.push_back(sensor);
  }
  for (YamlSection& entry : root.list("digital_sensors")) {
    entry.require({"channel", "kind"});
    DigitalSensorConfig sensor;
    std::uint32_t channel = 0;
    entry.read_uint("channel", channel, 0, 255);
    sensor.channel = static_cast<std::uint8_t>(channel);
    entry.read_word("kind", {"front_bumper"});
    entry.finish();
    config.digital_sensors.push_back(sensor);
  }
}

[[noreturn]] void invalid(const PlantConfig& config, const std::string& what, const std::string& fix) {
  throw std::invalid_argument((config.source.empty() ? std::string("plant configuration") : config.source) +
                              ": " + what + ". " + fix);
}

void validate_values(const PlantConfig& config) {
  const MotorConfig& m = config.motor;
  const ChassisConfig& c = config.chassis;
  if (!(m.resistance_ohm > 0.0 && m.inductance_h > 0.0 && m.ke_v_s_rad > 0.0 && m.kt_nm_a > 0.0 &&
        m.gear_ratio > 0.0 && m.rotor_inertia_kg_m2 > 0.0)) {
    invalid(config, "motor resistance, inductance, ke, kt, gear ratio and rotor inertia must be positive",
            "fix the motor section");
  }
  if (!(c.mass_kg > 0.0 && c.length_m > 0.0 && c.width_m > 0.0 && c.wheel_radius_m > 0.0 &&
        c.track_width_m > 0.0 && c.wheelbase_m > 0.0 && c.slip_speed_m_s > 0.0 &&
        c.friction_coefficient > 0.0)) {
    invalid(config, "chassis mass, size, wheel radius, wheel spacing, friction and slip speed must be positive",
            "fix the chassis section");
  }
  // Box2D is tuned for bodies of 0.1 to 10 m; a chassis far beyond a small robot's size stops
  // being simulated faithfully and, at astronomic sizes, overflows Box2D's floats.
  if (c.length_m > kMaxChassisSize_m || c.width_m > kMaxChassisSize_m || c.wheelbase_m > kMaxChassisSize_m ||
      c.track_width_m > kMaxChassisSize_m || c.wheel_radius_m > kMaxWheelRadius_m || c.mass_kg > kMaxMass_kg) {
    invalid(config,
            "chassis sizes above 2 m, a wheel radius above 0.25 m or a mass above 50 kg are outside the small "
            "mobile robots this plant simulates",
            "give the chassis in metres and kilograms (e.g. width_m: 0.20, mass_kg: 2.0)");
  }
  if (c.length_m < 0.05 || c.width_m < 0.05) {
    invalid(config, "chassis length_m and width_m must be at least 0.05 m",
            "Box2D's 1 cm contact skin needs a body of a few centimetres at least");
  }
  if (c.kind == DriveKind::kDifferential && !(c.drive_load_fraction > 0.0 && c.drive_load_fraction <= 1.0)) {
    invalid(config, "chassis.drive_load_fraction must be in (0, 1]", "give the driven wheels' share of the weight");
  }
  if (config.physics_step_us < 100 || config.physics_step_us > 1000) {
    invalid(config, "physics_step_us must be in [100, 1000]", "Box2D runs at 1 kHz or finer");
  }
  if (config.bemf.offset_counts_min > config.bemf.offset_counts_max) {
    invalid(config, "bemf_sense.offset_counts_min exceeds offset_counts_max", "swap them");
  }
  if (config.bemf.gain_spread > 0.2) {
    invalid(config, "bemf_sense.gain_spread above 0.2 is not a plausible divider tolerance",
            "give the per-port gain sigma as a fraction, e.g. 0.02");
  }
}

void validate_wiring(const PlantConfig& config) {
  std::array<bool, kMaxWheels> taken{};
  for (const PortWiring& wiring : config.wiring) {
    if (!wiring.connected) {
      continue;
    }
    if (wiring.wheel >= wheel_count(config.chassis.kind) || (wiring.polarity != 1 && wiring.polarity != -1)) {
      invalid(config, "a port is wired to a wheel this chassis lacks or with a polarity other than +-1",
              "fix the wiring section");
    }
    if (taken[wiring.wheel]) {
      invalid(config, "a wheel is driven by two ports", "wire each wheel to exactly one port");
    }
    taken[wiring.wheel] = true;
  }
}

void validate_mounting(const PlantConfig& config) {
  for (std::size_t row = 0; row < 3; ++row) {
    int nonzero_in_row = 0;
    int nonzero_in_col = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      for (const double value : {config.imu.mounting[row][k], config.imu.mounting[k][row]}) {
        if (value != 0.0 && value != 1.0 && value != -1.0) {
          invalid(config, "imu.mounting holds a value other than -1, 0, 1",
                  "give a sign/permutation matrix (board = mounting * body)");
        }
      }
      nonzero_in_row += config.imu.mounting[row][k] != 0.0 ? 1 : 0;
      nonzero_in_col += config.imu.mounting[k][row] != 0.0 ? 1 : 0;
    }
    if (nonzero_in_row != 1 || nonzero_in_col != 1) {
      invalid(config, "imu.mounting is not a sign/permutation matrix",
              "give exactly one +-1 in every row and column");
    }
  }
}

// The wheel/chassis and current/speed couplings are explicit across one physics step; each is
// kept at least a factor of two inside its stability limit (step < 0.5 of the time constant).
void validate_stability(const PlantConfig& config) {
  const ChassisConfig& c = config.chassis;
  const MotorConfig& m = config.motor;
  const double step_s = static_cast<double>(config.physics_step_us) * 1e-6;
  const double wheel_inertia = m.rotor_inertia_kg_m2 * m.gear_ratio * m.gear_ratio + m.wheel_inertia_kg_m2;
  const double electrical_damping = m.ke_v_s_rad * m.kt_nm_a * m.gear_ratio * m.gear_ratio / m.resistance_ohm;
  double tau_s = wheel_inertia / electrical_damping;
  if (!c.on_stand) {
    constexpr double kGravity_m_s2 = 9.80665;
    const double weight_n = c.mass_kg * kGravity_m_s2;
    const double driven_weight_n = c.kind == DriveKind::kDifferential ? weight_n * c.drive_load_fraction : weight_n;
    const double stiffness_total = c.friction_coefficient * driven_weight_n / c.slip_speed_m_s;
    const double reach_sq = c.kind == DriveKind::kDifferential
                                ? c.track_width_m * c.track_width_m / 4.0
                                : (c.wheelbase_m * c.wheelbase_m + c.track_width_m * c.track_width_m) / 4.0;
    const double yaw_inertia = c.mass_kg * (c.length_m * c.length_m + c.width_m * c.width_m) / 12.0;
    tau_s = std::min({tau_s, c.mass_kg / stiffness_total, yaw_inertia / (stiffness_total * reach_sq)});
  }
  if (step_s > 0.5 * tau_s) {
    invalid(config,
            "physics_step_us " + std::to_string(config.physics_step_us) + " is too coarse for this plant (fastest " +
                "coupled time constant " + std::to_string(tau_s * 1e3) + " ms)",
            "lower physics_step_us to at most " + std::to_string(static_cast<long>(0.5 * tau_s * 1e6)) +
                ", or raise chassis.slip_speed_m_s, mass_kg or the motor inertia");
  }
}

}  // namespace

std::uint8_t wheel_count(DriveKind kind) { return kind == DriveKind::kDifferential ? 2 : 4; }

std::array<PortWiring, firmware::kMotorPorts> default_wiring(DriveKind kind) {
  std::array<PortWiring, firmware::kMotorPorts> wiring{};
  for (std::uint8_t wheel = 0; wheel < wheel_count(kind); ++wheel) {
    wiring[wheel] = {true, wheel, 1};
  }
  return wiring;
}

void validate_plant_config(const PlantConfig& config) {
  validate_values(config);
  validate_wiring(config);
  validate_mounting(config);
  validate_stability(config);
}

PlantConfig load_plant_config(const std::string& path) {
  YamlSection root(load_yaml_file(path), path, "");
  PlantConfig config;
  config.source = path;
  root.read_uint("physics_step_us", config.physics_step_us, 100, 1000);
  read_chassis(root.child("chassis"), config.chassis);
  read_motor(root.child("motor"), config.motor);
  read_battery(root.child("battery"), config.battery);
  read_bemf(root.child("bemf_sense"), config.bemf);
  read_imu(root.child("imu"), config.imu);
  read_wiring(root, config);
  read_sensors(root, config);
  const std::string map_path = root.read_string("map", false);
  root.finish();
  if (!map_path.empty()) {
    const std::string map_file =
        (std::filesystem::path(path).parent_path() / map_path).lexically_normal().string();
    // A map that is not there is a mistake in this file: name the line that says `map`.
    std::error_code error;
    if (!std::filesystem::is_regular_file(map_file, error)) {
      const bool directory = std::filesystem::is_directory(map_file, error);
      root.fail(root.node("map"),
                "map '" + map_path + "' resolves to " + map_file + ", which " +
                    (directory ? "is a directory, not a map file" : "is not a file that exists"),
                "Give the map file's path, relative to this plant file");
    }
    config.map = load_map_config(map_file);
  }
  try {
    validate_plant_config(config);
  } catch (const std::invalid_argument& error) {
    throw std::runtime_error(error.what());
  }
  return config;
}

}  // namespace hil::emulator::plant
