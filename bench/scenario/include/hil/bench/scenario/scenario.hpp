#pragma once
// A scenario as the runner consumes it: everything a scenario file says, already loaded and
// checked (robot and plant files read, units converted to SI and radians). Built by
// load_scenario_file() (scenario_file.hpp).
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hil/bench/faults/timeline.hpp"
#include "hil/bench/trace/sample_columns.hpp"
#include "hil/bench/trace/trace.hpp"
#include "hil/emulator/firmware/firmware_config.hpp"
#include "hil/emulator/plant.hpp"
#include "hil/stack/robot_config.hpp"
#include "hil/stack/step.hpp"
#include "hil/transport/link_spec.hpp"

namespace hil::bench::scenario {

inline constexpr std::size_t kPorts = 4;

// How a physical wheel turned over a step, from the plant's ground truth.
enum class WheelDirection : std::uint8_t { forward, backward, still };
// The sign of a port's command on the wire over a step.
enum class CommandSign : std::uint8_t { positive, negative, zero };

[[nodiscard]] const char* to_string(WheelDirection direction);
[[nodiscard]] const char* to_string(CommandSign sign);

struct Bounds {
  std::optional<double> min;
  std::optional<double> max;
};

struct StepExpectation {
  std::optional<stack::TerminationReason> reason;
  // One entry per physical wheel of the plant (its wheel order); nothing: not checked.
  std::vector<std::optional<WheelDirection>> wheels;
  std::array<std::optional<CommandSign>, kPorts> command_signs{};
  Bounds duration_s;
  std::optional<std::string> message_contains;
};

struct MissionStep {
  stack::Step step;
  std::string kind;  // the DSL function, e.g. drive_forward
  StepExpectation expect;
  int line = 0;  // in the scenario file, for messages
};

// Final ground-truth pose relative to the start pose: x forward, y left (at the start),
// heading CCW.
struct PoseExpectation {
  double x_m = 0.0;
  double y_m = 0.0;
  double heading_rad = 0.0;
  double position_tolerance_m = 0.0;
  double heading_tolerance_rad = 0.0;
};

struct OdometryErrorBound {
  std::optional<double> position_m;  // largest distance between odometry and truth at any sample
  std::optional<double> heading_rad;
};

struct LinkStatisticBound {
  trace::LinkStatisticField counter;  // its name and where a run's statistics hold it
  Bounds bounds;
};

// A FirmwareStatus flag by the name scenario files and traces give it.
struct FirmwareFlag {
  std::string_view name;  // e.g. link_watchdog_tripped
  std::uint8_t bit = 0;   // in FirmwareStatus.flags
};

// One `compare.bands` entry: every samples.csv column of `field` (one per wheel or port for the
// per-wheel and per-port fields) must stay within +- tolerance, in the column's unit.
struct CompareBand {
  trace::SampleField field = trace::SampleField::kTruthX;
  double tolerance = 0.0;
};

// `compare`: the run against a fixture recording (a trace directory), loaded when the run ends.
struct RecordingComparison {
  std::string recording;       // as the scenario writes it, for messages
  std::string recording_path;  // resolved against the scenario file's folder
  std::vector<CompareBand> bands;
  std::uint64_t time_shift_us = 0;
};

struct Expectations {
  std::optional<bool> mission_succeeds;
  std::optional<PoseExpectation> final_pose;
  std::optional<OdometryErrorBound> odometry_error;
  Bounds duration_s;  // of the whole mission, simulated
  std::vector<LinkStatisticBound> link;
  std::vector<FirmwareFlag> firmware_flags_set;    // seen at least once
  std::vector<FirmwareFlag> firmware_flags_clear;  // never seen
  std::optional<std::string> rejection_contains;
  std::optional<RecordingComparison> compare;
};

struct Scenario {
  std::string name;
  std::string file;
  std::string description;
  std::string robot_file;  // as written in the scenario, for traces
  std::string plant_file;
  // The scenario's own map, resolved (a spawned hilemu loads it); empty: the plant file's map.
  std::string map_file;
  stack::RobotConfig robot;
  emulator::PlantConfig plant;
  emulator::firmware::FirmwareConfig firmware;
  std::uint64_t seed = 1;
  double noise_scale = 1.0;  // multiplies every sensor noise of the plant
  transport::LinkSpec link = transport::InprocLink{};  // `--link` replaces it
  double max_duration_s = 60.0;
  std::uint64_t sample_period_us = 20'000;
  faults::FaultTimeline faults;
  std::vector<MissionStep> mission;
  Expectations expect;
};

}  // namespace hil::bench::scenario
