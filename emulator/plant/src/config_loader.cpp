#include <algorithm>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <system_error>

#include "hil/config/fields.hpp"
#include "hil/emulator/plant/config.hpp"

namespace hil::emulator::plant {
namespace {

constexpr double kMaxChassisSize_m = 2.0;
constexpr double kMaxWheelRadius_m = 0.25;
constexpr double kMaxMass_kg = 50.0;
constexpr const char* kDifferentialWheels[] = {"left", "right"};
constexpr const char* kMecanumWheels[] = {"front_left", "front_right", "back_left", "back_right"};

using config::Fields;
using config::Range;

// The keys whose name carried the unit before values did, and the unit their numbers were in.
constexpr config::OldForm kOldForms[] = {
    {"physics_step_us", "physics_step", "us"},
    {"mass_kg", "mass", "kg"},
    {"length_m", "length", "m"},
    {"width_m", "width", "m"},
    {"wheel_radius_m", "wheel_radius", "m"},
    {"wheelbase_m", "wheelbase", "m"},
    {"track_width_m", "track_width", "m"},
    {"slip_speed_m_s", "slip_speed", "m/s"},
    {"caster_x_m", "caster_x", "m"},
    {"resistance_ohm", "resistance", "ohm"},
    {"inductance_h", "inductance", "H"},
    {"ke_v_s_rad", "ke", "V*s/rad"},
    {"kt_nm_a", "kt", "N*m/A"},
    {"rotor_inertia_kg_m2", "rotor_inertia", "kg*m^2"},
    {"wheel_inertia_kg_m2", "wheel_inertia", "kg*m^2"},
    {"viscous_nm_s_rad", "viscous", "N*m*s/rad"},
    {"coulomb_nm", "coulomb", "N*m"},
    {"stiction_nm", "stiction", "N*m"},
    {"diode_drop_v", "diode_drop", "V"},
    {"open_circuit_v", "open_circuit", "V"},
    {"internal_resistance_ohm", "internal_resistance", "ohm"},
    {"quiescent_current_a", "quiescent_current", "A"},
    {"noise_counts", "noise", "counts"},
    {"offset_counts_min", "offset_min", "counts"},
    {"offset_counts_max", "offset_max", "counts"},
    {"gyro_noise_dps", "gyro_noise", "deg/s"},
    {"gyro_bias_dps", "gyro_bias", "deg/s"},
    {"bias_walk_dps_per_sqrt_s", "bias_walk", "deg/s/sqrt(s)"},
    {"accel_noise_m_s2", "accel_noise", "m/s^2"},
    {"accel_bandwidth_hz", "accel_bandwidth", "Hz"},
    {"x_m", "x", "m"},
    {"y_m", "y", "m"},
    {"floor_counts", "floor", "counts"},
    {"tape_counts", "tape", "counts"},
};
constexpr config::FileKind kPlantFile{"plant file", "docs/plant-file.md", kOldForms};

void read_motor(Fields f, MotorConfig& m) {
  m.resistance_ohm = f.quantity("resistance", "ohm", Range::positive, m.resistance_ohm);
  m.inductance_h = f.quantity("inductance", "H", Range::positive, m.inductance_h);
  m.ke_v_s_rad = f.quantity("ke", "V*s/rad", Range::positive, m.ke_v_s_rad);
  m.kt_nm_a = f.quantity("kt", "N*m/A", Range::positive, m.kt_nm_a);
  m.gear_ratio = f.number("gear_ratio", Range::positive, m.gear_ratio);
  m.rotor_inertia_kg_m2 = f.quantity("rotor_inertia", "kg*m^2", Range::positive, m.rotor_inertia_kg_m2);
  m.wheel_inertia_kg_m2 =
      f.quantity("wheel_inertia", "kg*m^2", Range::non_negative, m.wheel_inertia_kg_m2);
  m.viscous_nm_s_rad = f.quantity("viscous", "N*m*s/rad", Range::non_negative, m.viscous_nm_s_rad);
  m.coulomb_nm = f.quantity("coulomb", "N*m", Range::non_negative, m.coulomb_nm);
  m.stiction_nm = f.quantity("stiction", "N*m", Range::non_negative, m.stiction_nm);
  m.diode_drop_v = f.quantity("diode_drop", "V", Range::non_negative, m.diode_drop_v);
  f.finish();
}

void read_battery(Fields f, BatteryConfig& b) {
  b.open_circuit_v = f.quantity("open_circuit", "V", Range::positive, b.open_circuit_v);
  b.internal_resistance_ohm =
      f.quantity("internal_resistance", "ohm", Range::non_negative, b.internal_resistance_ohm);
  b.quiescent_current_a = f.quantity("quiescent_current", "A", Range::non_negative, b.quiescent_current_a);
  b.adc_divider = f.number("adc_divider", Range::positive, b.adc_divider);
  f.finish();
}

void read_bemf(Fields f, BemfSenseConfig& b) {
  b.divider = f.number("divider", Range::positive, b.divider);
  b.noise_counts = f.quantity("noise", "counts", Range::non_negative, b.noise_counts);
  b.offset_counts_min = f.quantity("offset_min", "counts", Range::non_negative, b.offset_counts_min);
  b.offset_counts_max = f.quantity("offset_max", "counts", Range::non_negative, b.offset_counts_max);
  b.gain_spread = f.number("gain_spread", Range::non_negative, b.gain_spread);
  b.glitch_probability = f.number("glitch_probability", Range::fraction, b.glitch_probability);
  f.finish();
}

void read_mounting(Fields& f, ImuConfig& imu) {
  const auto rows = f.number_rows("mounting");
  if (!rows) return;
  const bool three_by_three =
      rows->size() == 3 && std::all_of(rows->begin(), rows->end(), [](const auto& row) { return row.size() == 3; });
  if (!three_by_three) {
    f.fail("mounting", "must be a 3x3 matrix of -1, 0, 1; write three rows like [[1, 0, 0], [0, 1, 0], "
                       "[0, 0, 1]] (board = mounting * body)");
  }
  for (std::size_t row = 0; row < 3; ++row) {
    for (std::size_t col = 0; col < 3; ++col) imu.mounting[row][col] = (*rows)[row][col];
  }
}

void read_imu(Fields f, ImuConfig& imu) {
  imu.gyro_noise_dps = f.quantity("gyro_noise", "deg/s", Range::non_negative, imu.gyro_noise_dps);
  imu.gyro_bias_dps = f.quantity("gyro_bias", "deg/s", Range::non_negative, imu.gyro_bias_dps);
  imu.bias_walk_dps_per_sqrt_s =
      f.quantity("bias_walk", "deg/s/sqrt(s)", Range::non_negative, imu.bias_walk_dps_per_sqrt_s);
  imu.accel_noise_m_s2 = f.quantity("accel_noise", "m/s^2", Range::non_negative, imu.accel_noise_m_s2);
  imu.accel_bandwidth_hz = f.quantity("accel_bandwidth", "Hz", Range::positive, imu.accel_bandwidth_hz);
  read_mounting(f, imu);
  f.finish();
}

void read_chassis(Fields f, ChassisConfig& c) {
  c.kind = f.choice("kind", {"differential", "mecanum"}) == "differential" ? DriveKind::kDifferential
                                                                           : DriveKind::kMecanum;
  c.mass_kg = f.quantity("mass", "kg", Range::positive, c.mass_kg);
  c.length_m = f.quantity("length", "m", Range::positive, c.length_m);
  c.width_m = f.quantity("width", "m", Range::positive, c.width_m);
  c.wheel_radius_m = f.quantity("wheel_radius", "m", Range::positive, c.wheel_radius_m);
  c.wheelbase_m = f.quantity("wheelbase", "m", Range::positive, c.wheelbase_m);
  c.track_width_m = f.quantity("track_width", "m", Range::positive, c.track_width_m);
  c.friction_coefficient = f.number("friction_coefficient", Range::positive, c.friction_coefficient);
  c.slip_speed_m_s = f.quantity("slip_speed", "m/s", Range::positive, c.slip_speed_m_s);
  c.drive_load_fraction = f.number("drive_load_fraction", Range::fraction, c.drive_load_fraction);
  c.caster_x_m = f.quantity("caster_x", "m", Range::any, c.caster_x_m);
  c.caster_rolling_coefficient =
      f.number("caster_rolling_coefficient", Range::non_negative, c.caster_rolling_coefficient);
  c.on_stand = f.boolean("on_stand", c.on_stand);
  f.finish();
}

std::uint8_t index_of(const std::string& word, std::span<const char* const> words) {
  return static_cast<std::uint8_t>(std::find(words.begin(), words.end(), word) - words.begin());
}

void read_wiring(Fields& root, PlantConfig& config) {
  std::vector<Fields> entries = root.items("wiring");
  if (entries.empty()) {
    config.wiring = default_wiring(config.chassis.kind);
    return;
  }
  const bool differential = config.chassis.kind == DriveKind::kDifferential;
  const std::span<const char* const> names = differential ? std::span<const char* const>(kDifferentialWheels)
                                                          : std::span<const char* const>(kMecanumWheels);
  std::array<bool, kMaxWheels> wheel_taken{};
  for (Fields& entry : entries) {
    const auto port = static_cast<std::size_t>(entry.integer("port", 0, firmware::kMotorPorts - 1));
    if (config.wiring[port].connected) {
      entry.fail("port", "port " + std::to_string(port) + " is wired twice; give each port one wiring entry");
    }
    const std::string wheel = entry.choice("wheel", names);
    const std::uint8_t wheel_index = index_of(wheel, names);
    if (wheel_taken[wheel_index]) {
      entry.fail("wheel", "wheel " + wheel + " is driven by two ports; wire each wheel to exactly one port");
    }
    wheel_taken[wheel_index] = true;
    const bool reversed = entry.choice("polarity", {"normal", "reversed"}, std::string("normal")) == "reversed";
    config.wiring[port] = {true, wheel_index, reversed ? -1 : 1};
    entry.finish();
  }
}

void read_sensors(Fields& root, PlantConfig& config) {
  for (Fields& entry : root.items("analog_sensors")) {
    AnalogSensorConfig sensor;
    sensor.channel = static_cast<std::uint8_t>(entry.integer("channel", 0, 255));
    (void)entry.choice("kind", {"reflectance"});
    sensor.x_m = entry.quantity("x", "m", Range::any, sensor.x_m);
    sensor.y_m = entry.quantity("y", "m", Range::any, sensor.y_m);
    sensor.floor_counts = entry.quantity("floor", "counts", Range::non_negative, sensor.floor_counts);
    sensor.tape_counts = entry.quantity("tape", "counts", Range::non_negative, sensor.tape_counts);
    sensor.noise_counts = entry.quantity("noise", "counts", Range::non_negative, sensor.noise_counts);
    entry.finish();
    config.analog_sensors.push_back(sensor);
  }
  for (Fields& entry : root.items("digital_sensors")) {
    DigitalSensorConfig sensor;
    sensor.channel = static_cast<std::uint8_t>(entry.integer("channel", 0, 255));
    (void)entry.choice("kind", {"front_bumper"});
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
            "give the chassis of a small robot (e.g. width: 0.20 m, mass: 2.0 kg)");
  }
  if (c.length_m < 0.05 || c.width_m < 0.05) {
    invalid(config, "chassis length and width must be at least 0.05 m",
            "Box2D's 1 cm contact skin needs a body of a few centimetres at least");
  }
  if (c.kind == DriveKind::kDifferential && !(c.drive_load_fraction > 0.0 && c.drive_load_fraction <= 1.0)) {
    invalid(config, "chassis.drive_load_fraction must be in (0, 1]", "give the driven wheels' share of the weight");
  }
  if (config.physics_step_us < 100 || config.physics_step_us > 1000) {
    invalid(config, "physics_step must be 100 to 1000 us", "Box2D runs at 1 kHz or finer");
  }
  if (config.bemf.offset_counts_min > config.bemf.offset_counts_max) {
    invalid(config, "bemf_sense.offset_min exceeds offset_max", "swap them");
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
            "physics_step " + std::to_string(config.physics_step_us) + " us is too coarse for this plant (fastest " +
                "coupled time constant " + std::to_string(tau_s * 1e3) + " ms)",
            "lower physics_step to at most " + std::to_string(static_cast<long>(0.5 * tau_s * 1e6)) +
                " us, or raise chassis.slip_speed, mass or the motor inertia");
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
  Fields root = Fields::load(path, kPlantFile);
  PlantConfig config;
  config.source = path;
  config.physics_step_us = static_cast<std::uint32_t>(
      root.whole_quantity("physics_step", "us", 100, 1000, config.physics_step_us));
  read_chassis(root.child("chassis"), config.chassis);
  read_motor(root.child("motor"), config.motor);
  read_battery(root.child("battery"), config.battery);
  read_bemf(root.child("bemf_sense"), config.bemf);
  read_imu(root.child("imu"), config.imu);
  read_wiring(root, config);
  read_sensors(root, config);
  const std::string map_path = root.text("map", std::string());
  root.finish();
  if (!map_path.empty()) {
    const std::string map_file =
        (std::filesystem::path(path).parent_path() / map_path).lexically_normal().string();
    // A map that is not there is a mistake in this file: name the line that says `map`.
    std::error_code error;
    if (!std::filesystem::is_regular_file(map_file, error)) {
      const bool directory = std::filesystem::is_directory(map_file, error);
      root.fail("map", "'" + map_path + "' resolves to " + map_file + ", which " +
                           (directory ? "is a directory, not a map file" : "is not a file that exists") +
                           "; give the map file's path, relative to this plant file");
    }
    config.map = load_map_config(map_file);
  }
  try {
    validate_plant_config(config);
  } catch (const std::invalid_argument& error) {
    throw config::FileError(error.what());
  }
  return config;
}

}  // namespace hil::emulator::plant
