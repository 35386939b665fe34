#include "diagnosis.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "hil/stack/frames.hpp"
#include "hil/stack/kinematics.hpp"
#include "parse.hpp"
#include "plant_wheels.hpp"

namespace hil::bench::scenario::detail {
namespace {

// Over seeds 1..8 every completed turn of the bundled scenarios (both drivetrains, faults
// included) shows wheels and IMU agreeing within 0.98x..1.01x (tyres creep a little under the
// turn's acceleration, the IMU drifts); 8 % keeps a wide margin and still catches a wheelbase
// or track width 10 % off.
constexpr double kTurnAgreementTolerance = 0.08;
// Below 30 deg the settle creep and IMU noise are a noticeable share of the turn.
constexpr double kTurnCheckMinRad = 30.0 * std::numbers::pi / 180.0;
// The bundled straight drives drift at most 1.2 cm from odometry on 30 cm (4 %) over seeds
// 1..8; beyond 8 % the wheels roll farther or shorter per turn than the robot file says (a
// wheel radius 10 % off is caught).
constexpr double kDistanceRatioTolerance = 0.08;
// Shorter drives say too little about a ratio (the 2 mm goal tolerance alone is 4 % of 5 cm).
constexpr double kDistanceMinM = 0.05;

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

// "20 % too small" for a file value that is 0.8x the value the robot behaves as if it had.
std::string how_wrong(double file_over_effective) {
  const double percent = std::abs(file_over_effective - 1.0) * 100.0;
  return fixed(percent, 0) + " % " + (file_over_effective < 1.0 ? "too small" : "too large");
}

bool is_travel(const MissionStep& step) {
  return step.kind.rfind("drive_", 0) == 0 || step.kind.rfind("strafe_", 0) == 0;
}

std::string mm(double metres) { return fixed(metres * 1000.0, 1) + " mm"; }

// What the wheels' rotation ratio says about the robot file's turning geometry.
std::string turn_advice(const stack::Geometry& geometry, double wheels_over_imu) {
  const double file_over_effective = 1.0 / wheels_over_imu;
  const std::string radius_hint =
      " (if straight drives are off by the same factor, suspect wheel_radius instead)";
  if (geometry.drivetrain == stack::Drivetrain::differential) {
    return "the robot file's wheelbase (" + mm(geometry.wheelbase_m) + ") looks " +
           how_wrong(file_over_effective) + ": the wheels act as if they were " +
           mm(geometry.wheelbase_m * wheels_over_imu) +
           " apart; measure the left-right wheel spacing" + radius_hint;
  }
  const double sum_m = geometry.wheelbase_m + geometry.track_width_m;
  return "the robot file's wheelbase + track_width (" + mm(sum_m) + ") looks " +
         how_wrong(file_over_effective) + ": the wheels act as if they summed to " +
         mm(sum_m * wheels_over_imu) + "; measure the axle and the wheel spacing" + radius_hint;
}

}  // namespace

std::optional<std::string> check_turn_geometry(const Scenario& scenario,
                                               const StepObservation& observed) {
  if (!observed.result || observed.result->reason != stack::TerminationReason::angle_reached) {
    return std::nullopt;
  }
  const double imu_rad = observed.result->angle_rad;
  if (std::abs(imu_rad) < kTurnCheckMinRad) return std::nullopt;
  const std::optional<stack::Wheels<double>> rotation_rad =
      robot_wheel_values(observed.wheel_rotation_rad, wheel_names(scenario.plant.chassis.kind),
                         scenario.robot.geometry.drivetrain);
  if (!rotation_rad) return std::nullopt;
  // forward() is linear, so wheel rotations in give the chassis rotation they imply.
  const double wheels_rad =
      stack::Kinematics(scenario.robot.geometry).forward(*rotation_rad).wz_rad_s;
  const double ratio = wheels_rad / imu_rad;
  // Not finite: a link without ground truth (a real robot) has no wheel rotations to judge.
  if (!std::isfinite(ratio) || std::abs(ratio - 1.0) <= kTurnAgreementTolerance) return std::nullopt;
  return "by its wheels the robot turned " + fixed(stack::rad_to_deg(wheels_rad), 1) +
         " deg (ground-truth wheel rotations through the robot file's geometry), the IMU measured " +
         fixed(stack::rad_to_deg(imu_rad), 1) + " deg (" + fixed(ratio, 2) + "x): " +
         turn_advice(scenario.robot.geometry, ratio);
}

std::optional<std::string> diagnose_travel_distance(
    const Scenario& scenario, const RunObservation& run,
    const std::vector<std::vector<std::string>>& step_failures,
    const std::vector<std::string>& run_failures) {
  if (run_failures.empty()) return std::nullopt;
  for (const std::vector<std::string>& failures : step_failures) {
    if (!failures.empty()) return std::nullopt;
  }
  // Summed over the travel steps: a wrong wheel radius scales each of them alike, and a drive
  // there and back, which ends where it started, still shows it.
  double odometry_m = 0.0;
  double truth_m = 0.0;
  for (std::size_t i = 0; i < scenario.mission.size() && i < run.steps.size(); ++i) {
    if (!is_travel(scenario.mission[i])) continue;
    const StepObservation& travel = run.steps[i];
    if (!travel.result) return std::nullopt;
    odometry_m += travel.result->distance_m;
    truth_m += travel.truth_path_m;
  }
  if (odometry_m < kDistanceMinM) return std::nullopt;
  const double ratio = truth_m / odometry_m;
  if (!std::isfinite(ratio) || std::abs(ratio - 1.0) <= kDistanceRatioTolerance) return std::nullopt;
  const double radius_m = scenario.robot.geometry.wheel_radius_m;
  return "diagnosis: the robot drove " + fixed(truth_m * 100.0, 1) + " cm by ground truth for " +
         fixed(odometry_m * 100.0, 1) + " cm by odometry (" + fixed(ratio, 2) +
         "x): the robot file's wheel_radius (" + mm(radius_m) + ") looks " +
         how_wrong(1.0 / ratio) + ": the wheels roll as if it were " + mm(radius_m * ratio) +
         "; measure the wheels (or recalibrate ticks_to_rad if they are right)";
}

}  // namespace hil::bench::scenario::detail
