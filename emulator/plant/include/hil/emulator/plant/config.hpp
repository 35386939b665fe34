#pragma once
// Everything that describes one emulated robot: motors, battery, sensing, IMU, chassis geometry,
// wiring and sensors. Loaded from a plant file (fixtures/plants/*.yaml); every key, unit and
// default, and where each default number comes from, is in docs/plant-file.md.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/plant/map.hpp"

namespace hil::emulator::plant {

inline constexpr std::uint8_t kMaxWheels = 4;

// One DC gear motor with its gearbox and wheel. Electrical values are motor side; friction and
// inertia are referred to the wheel shaft (what a wheel-side torque meter would see).
struct MotorConfig {
  double resistance_ohm = 8.0;
  double inductance_h = 2.0e-3;
  double ke_v_s_rad = 0.01135;         // back-EMF constant, motor shaft
  double kt_nm_a = 0.01135;            // torque constant, motor shaft
  double gear_ratio = 50.0;            // motor turns per wheel turn
  double rotor_inertia_kg_m2 = 1.0e-6;
  double wheel_inertia_kg_m2 = 5.0e-5;
  double viscous_nm_s_rad = 0.0460;    // wheel side
  double coulomb_nm = 0.0266;          // wheel side, kinetic
  double stiction_nm = 0.032;          // wheel side, breakaway
  double diode_drop_v = 0.7;           // H-bridge body diode, seen while current decays in coast
};

struct BatteryConfig {
  double open_circuit_v = 7.6;
  double internal_resistance_ohm = 0.12;
  double quiescent_current_a = 0.25;   // controller board and sensors
  double adc_divider = 4.0;            // battery voltage / ADC pin voltage
};

struct BemfSenseConfig {
  double divider = 2.18;               // motor terminal voltage / ADC pin voltage
  double noise_counts = 2.0;           // Gaussian sigma per terminal sample
  double offset_counts_min = 20.0;     // per-port standstill offset, drawn from the seed
  double offset_counts_max = 40.0;
  double gain_spread = 0.02;           // per-port gain sigma (fraction), drawn from the seed
  double glitch_probability = 0.0;     // chance that a sample is a random full-range value
};

struct ImuConfig {
  double gyro_noise_dps = 0.05;        // sigma per sample
  double gyro_bias_dps = 0.1;          // initial bias magnitude sigma, drawn from the seed
  double bias_walk_dps_per_sqrt_s = 0.005;
  double accel_noise_m_s2 = 0.02;
  // -3 dB bandwidth of the accelerometer's digital low-pass (MPU-9250 A_DLPF_CFG 6: 5.05 Hz).
  // Without it the firmware's 50 Hz polling would see a 1 ms collision spike one time in 20.
  double accel_bandwidth_hz = 5.05;
  // board = mounting * body; rows/columns x forward, y left, z up. A sign/permutation matrix.
  std::array<std::array<double, 3>, 3> mounting = {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
};

enum class DriveKind : std::uint8_t { kDifferential, kMecanum };

struct ChassisConfig {
  DriveKind kind = DriveKind::kMecanum;
  double mass_kg = 2.0;
  double length_m = 0.22;              // body outline along forward
  double width_m = 0.20;
  double wheel_radius_m = 0.0375;
  double wheelbase_m = 0.16;           // mecanum: front-back axle spacing; differential: unused
  double track_width_m = 0.18;         // left-right wheel spacing (the differential wheelbase)
  double friction_coefficient = 0.9;   // tyre on floor
  double slip_speed_m_s = 0.02;        // slip at which full friction is reached
  double drive_load_fraction = 0.8;    // differential: share of the weight on the driven wheels
  double caster_x_m = -0.08;           // differential: caster position, body frame
  double caster_rolling_coefficient = 0.02;
  bool on_stand = false;               // wheels lifted: no ground contact (no-load bench runs)
};

// Which physical wheel a firmware port drives, and with which sign. Wheel index order is the
// seed's: differential left, right; mecanum front-left, front-right, back-left, back-right.
struct PortWiring {
  bool connected = false;
  std::uint8_t wheel = 0;
  int polarity = 1;                    // -1: motor leads swapped, positive duty turns it backwards
};

enum class AnalogKind : std::uint8_t { kReflectance };
struct AnalogSensorConfig {
  std::uint8_t channel = 0;
  AnalogKind kind = AnalogKind::kReflectance;
  double x_m = 0.0;                    // body frame: forward
  double y_m = 0.0;                    // body frame: left
  double floor_counts = 200.0;
  double tape_counts = 3500.0;
  double noise_counts = 10.0;
};

enum class DigitalKind : std::uint8_t { kFrontBumper };
struct DigitalSensorConfig {
  std::uint8_t channel = 0;
  DigitalKind kind = DigitalKind::kFrontBumper;
};

struct PlantConfig {
  std::string source;                  // the file it was loaded from, for messages
  std::uint32_t physics_step_us = 1000;
  MotorConfig motor;
  BatteryConfig battery;
  BemfSenseConfig bemf;
  ImuConfig imu;
  ChassisConfig chassis;
  // Unconnected until set: use default_wiring() for port i -> wheel i (what a plant file
  // without a wiring list gets).
  std::array<PortWiring, firmware::kMotorPorts> wiring{};
  std::vector<AnalogSensorConfig> analog_sensors;
  std::vector<DigitalSensorConfig> digital_sensors;
  MapConfig map;
};

// Number of physical driven wheels for a chassis kind.
std::uint8_t wheel_count(DriveKind kind);

// Port i drives wheel i with normal polarity, for every wheel of the kind; other ports open.
std::array<PortWiring, firmware::kMotorPorts> default_wiring(DriveKind kind);

// Throws hil::config::FileError naming file:line and the fix for a bad, mistyped or unknown key
// (values carry units, docs/units.md), and for parameter sets the integrator cannot step stably.
PlantConfig load_plant_config(const std::string& path);

// The same checks load_plant_config applies, for configurations built in code.
void validate_plant_config(const PlantConfig& config);

}  // namespace hil::emulator::plant
