#include "recorder.hpp"

#include <cmath>
#include <limits>

#include "hil/bench/session/command_mapping.hpp"
#include "hil/stack/frames.hpp"

namespace hil::bench::scenario::detail {
namespace {

trace::PoseWorld to_trace(const emulator::plant::PoseWorld& pose) {
  return {pose.x_m, pose.y_m, pose.heading_rad};
}

constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();

// The truth pose, or NaN everywhere on a link without truth.
trace::PoseWorld truth_pose(const std::optional<hilemu_client::TruthSample>& truth) {
  return truth ? to_trace(truth->pose_world) : trace::PoseWorld{kUnknown, kUnknown, kUnknown};
}

// `pose` given in the frame of `origin` (x forward, y left), in the frame `origin` lives in.
trace::PoseWorld compose(const trace::PoseWorld& origin, const trace::PoseWorld& pose) {
  const double c = std::cos(origin.heading_rad);
  const double s = std::sin(origin.heading_rad);
  return {origin.x_m + c * pose.x_m - s * pose.y_m, origin.y_m + s * pose.x_m + c * pose.y_m,
          stack::wrap_angle_rad(origin.heading_rad + pose.heading_rad)};
}

// The inverse: `pose` seen from `origin`.
trace::PoseWorld relative_to(const trace::PoseWorld& origin, const trace::PoseWorld& pose) {
  const double c = std::cos(origin.heading_rad);
  const double s = std::sin(origin.heading_rad);
  const double dx = pose.x_m - origin.x_m;
  const double dy = pose.y_m - origin.y_m;
  return {c * dx + s * dy, -s * dx + c * dy,
          stack::wrap_angle_rad(pose.heading_rad - origin.heading_rad)};
}

// Flattened CAN frames of the wire log: id low, id high, len, data[len].
void append_can_events(const std::vector<std::uint8_t>& log, std::size_t from, std::uint64_t t_us,
                       trace::WireDirection direction, std::vector<trace::WireEvent>& out) {
  std::size_t at = from;
  while (at + 3 <= log.size()) {
    trace::CanFrameRecord frame;
    frame.id = static_cast<std::uint16_t>(log[at] | (log[at + 1] << 8));
    frame.len = log[at + 2];
    for (std::size_t i = 0; i < frame.len && i < frame.data.size(); ++i) frame.data[i] = log[at + 3 + i];
    at += 3U + frame.len;
    out.push_back({t_us, direction, frame});
  }
}

}  // namespace

double wire_value(std::uint8_t port, const stack::MotorCommand& command, std::int32_t position_ticks,
                  trace::PortMode& mode) {
  const session::WireCommand wire = session::to_wire(port, command);
  if (const auto* pwm = std::get_if<protocol::MotorPwm>(&wire.message)) {
    mode = trace::PortMode::kPwm;
    return pwm->duty_counts;
  }
  if (const auto* velocity = std::get_if<protocol::MotorVelocity>(&wire.message)) {
    mode = trace::PortMode::kVelocity;
    return velocity->target_bemf_counts;
  }
  if (const auto* position = std::get_if<protocol::MotorPosition>(&wire.message)) {
    mode = trace::PortMode::kPosition;
    return static_cast<double>(position->goal_ticks) - position_ticks;
  }
  const auto& stop = std::get<protocol::MotorStop>(wire.message);
  mode = stop.brake ? trace::PortMode::kBrake : trace::PortMode::kOff;
  return 0.0;
}

Recorder::Recorder(const Scenario& scenario, session::RunSession& session, StepStarted on_step)
    : scenario_(scenario), session_(session), on_step_(std::move(on_step)) {
  stack::for_each_wheel(scenario.robot.motors, [this](auto, const stack::MotorCalibration& motor) {
    ports_.push_back(motor.port);
  });
  run_.steps.resize(scenario.mission.size());
  const std::size_t wheels = emulator::plant::wheel_count(scenario.plant.chassis.kind);
  for (StepObservation& step : run_.steps) step.wheel_rotation_rad.assign(wheels, 0.0);
}

std::uint64_t Recorder::mission_time_us() const { return session_.now_us() - start_us_; }

trace::PoseWorld Recorder::relative_truth() const {
  return relative_to(start_truth_, truth_pose(session_.truth()));
}

void Recorder::mission_started() {
  run_.connected = true;
  run_.has_truth = session_.truth().has_value();
  start_us_ = session_.now_us();
  last_tick_us_ = start_us_;
  start_truth_ = truth_pose(session_.truth());
  last_truth_ = start_truth_;
  const auto& wire = session_.wire_log();
  wire_out_seen_ = wire.host_to_firmware.size();
  wire_in_seen_ = wire.firmware_to_host.size();
  start_first_step(0);
  take_results(0);
  take_sample(0);
}

void Recorder::start_first_step(std::uint64_t t_us) {
  const stack::StackState& stack = session_.runner().state();
  if (run_.steps.empty() || run_.steps[0].started || stack.run != stack::RunState::running ||
      stack.calibrating) {
    return;
  }
  run_.steps[0].started = true;
  run_.steps[0].start_us = t_us;
  on_step_(scenario_.mission[0].step.name(), t_us);
}

void Recorder::take_results(std::uint64_t t_us) {
  const std::vector<stack::StepResult>& finished = session_.runner().state().finished_steps;
  for (; results_seen_ < finished.size(); ++results_seen_) {
    const stack::StepResult& result = finished[results_seen_];
    run_.all_results.push_back(result);
    if (current_step_ < run_.steps.size() && run_.steps[current_step_].started &&
        result.name == scenario_.mission[current_step_].step.name()) {
      StepObservation& step = run_.steps[current_step_];
      step.result = result;
      step.end_us = t_us;
      ++current_step_;
      if (current_step_ < run_.steps.size() && result.ok()) {
        run_.steps[current_step_].started = true;
        run_.steps[current_step_].start_us = t_us;
        on_step_(scenario_.mission[current_step_].step.name(), t_us);
      }
    } else if (result.name == kMissionStepName) {
      run_.mission = result;
    }
  }
}

void Recorder::integrate(double dt_s) {
  const stack::StackState& stack = session_.runner().state();
  // The plan pose integrates the motion layer's setpoint (vx forward, vy right) in the start
  // frame, so the report can draw the path the stack was trying to drive.
  const stack::WorldVelocity plan =
      stack::body_to_world(stack.plan.vx_m_s, stack.plan.vy_m_s, plan_relative_.heading_rad);
  plan_relative_.x_m += plan.vx_m_s * dt_s;
  plan_relative_.y_m += plan.vy_m_s * dt_s;
  plan_relative_.heading_rad = stack::wrap_angle_rad(plan_relative_.heading_rad + stack.plan.wz_rad_s * dt_s);

  const auto& status = session_.platform().telemetry().status;
  if (status) run_.firmware_flags_seen |= status->flags;

  const trace::PoseWorld truth_now = truth_pose(session_.truth());
  const double moved_m = std::hypot(truth_now.x_m - last_truth_.x_m, truth_now.y_m - last_truth_.y_m);
  last_truth_ = truth_now;
  if (current_step_ >= run_.steps.size() || !run_.steps[current_step_].started) return;
  StepObservation& step = run_.steps[current_step_];
  step.truth_path_m += moved_m;
  // Real time: the newest truth record stands for the whole tick (records come at least as
  // often as ticks, see RealtimeSession).
  if (const std::optional<hilemu_client::TruthSample> truth = session_.truth()) {
    for (std::size_t i = 0; i < step.wheel_rotation_rad.size(); ++i) {
      step.wheel_rotation_rad[i] += truth->wheel_speed_rad_s[i] * dt_s;
    }
  }
  const auto& telemetry = session_.platform().telemetry();
  stack::for_each_wheel(stack.motors, [&](auto, const stack::MotorState& motor) {
    if (motor.port >= kPorts) return;
    trace::PortMode mode = trace::PortMode::kOff;
    step.command_integral[motor.port] +=
        wire_value(motor.port, motor.command, telemetry.motors[motor.port].position_ticks, mode) * dt_s;
  });
}

void Recorder::take_wire(std::uint64_t t_us) {
  const auto& wire = session_.wire_log();
  const bool can = session_.medium() == transport::Medium::kCanFrames;
  const auto take = [&](const std::vector<std::uint8_t>& log, std::size_t& seen,
                        trace::WireDirection direction) {
    if (log.size() == seen) return;
    if (can) {
      append_can_events(log, seen, t_us, direction, wire_);
    } else {
      wire_.push_back({t_us, direction,
                       trace::SerialChunk{std::vector<std::uint8_t>(
                           log.begin() + static_cast<std::ptrdiff_t>(seen), log.end())}});
    }
    seen = log.size();
  };
  take(wire.host_to_firmware, wire_out_seen_, trace::WireDirection::kHostToFirmware);
  take(wire.firmware_to_host, wire_in_seen_, trace::WireDirection::kFirmwareToHost);
}

void Recorder::take_sample(std::uint64_t t_us) {
  const stack::StackState& stack = session_.runner().state();
  const trace::PoseWorld odometry{stack.pose_world.x_m, stack.pose_world.y_m,
                                  stack.pose_world.heading_rad};
  const std::optional<hilemu_client::TruthSample> ground = session_.truth();
  if (ground) {
    const trace::PoseWorld truth = relative_to(start_truth_, truth_pose(ground));
    run_.max_odometry_position_error_m =
        std::max(run_.max_odometry_position_error_m,
                 std::hypot(odometry.x_m - truth.x_m, odometry.y_m - truth.y_m));
    run_.max_odometry_heading_error_rad =
        std::max(run_.max_odometry_heading_error_rad,
                 std::abs(stack::wrap_angle_rad(odometry.heading_rad - truth.heading_rad)));
  }
  if (t_us < next_sample_us_) return;
  next_sample_us_ = t_us + scenario_.sample_period_us;

  trace::Sample sample;
  sample.time_us = t_us;
  sample.truth_world = truth_pose(ground);
  sample.odometry_world = compose(start_truth_, odometry);
  sample.plan_world = compose(start_truth_, plan_relative_);
  sample.setpoint_body = {stack.plan.vx_m_s, stack.plan.vy_m_s, stack.plan.wz_rad_s};
  const std::size_t wheels = emulator::plant::wheel_count(scenario_.plant.chassis.kind);
  for (std::size_t i = 0; i < wheels; ++i) {
    sample.wheel_speed_rad_s.push_back(ground ? ground->wheel_speed_rad_s[i] : kUnknown);
  }
  const auto& telemetry = session_.platform().telemetry();
  // In the order of ports_: the robot's wheels, as the trace header lists the ports.
  stack::for_each_wheel(stack.motors, [&](auto, const stack::MotorState& motor) {
    trace::PortSample out;
    const protocol::MotorTelemetry& readback = telemetry.motors[motor.port];
    out.target = wire_value(motor.port, motor.command, readback.position_ticks, out.mode);
    if (out.mode == trace::PortMode::kPosition) out.target += readback.position_ticks;
    out.bemf_counts = readback.bemf_counts;
    out.position_ticks = readback.position_ticks;
    sample.ports.push_back(out);
  });
  samples_.push_back(std::move(sample));
}

void Recorder::after_tick() {
  const std::uint64_t now_us = session_.now_us();
  const double dt_s = static_cast<double>(now_us - last_tick_us_) * 1e-6;
  last_tick_us_ = now_us;
  const std::uint64_t t_us = now_us - start_us_;
  integrate(dt_s);
  start_first_step(t_us);
  take_results(t_us);
  take_wire(t_us);
  take_sample(t_us);
}

void Recorder::finish(bool timed_out) {
  run_.timed_out = timed_out;
  run_.duration_us = mission_time_us();
  run_.final_relative = relative_truth();
  const session::ProtocolPlatform& platform = session_.platform();
  const protocol::LinkCounters& counters = platform.link().counters();
  const auto errors = [&](protocol::Error e) { return counters.errors[static_cast<std::size_t>(e)]; };
  trace::LinkStatistics& link = run_.link;
  link.frames_sent = platform.link().send_statistics().frames_sent;
  link.frames_received = counters.frames_ok;
  link.bytes_sent = session_.wire_log().host_to_firmware.size();
  link.bytes_received = session_.wire_log().firmware_to_host.size();
  link.crc_errors = errors(protocol::Error::BadCrc);
  link.framing_errors = errors(protocol::Error::FrameTooShort) + errors(protocol::Error::FrameTooLong) +
                        errors(protocol::Error::BadCobs) + errors(protocol::Error::BadFrameVersion) +
                        errors(protocol::Error::BadRecordLayout);
  link.frames_lost = counters.frames_lost;
  link.duplicates = errors(protocol::Error::Duplicate);
  link.link_losses = platform.statistics().link_losses;
  link.reconnects = platform.statistics().firmware_resets;
}

}  // namespace hil::bench::scenario::detail

namespace hil::bench::scenario::detail {

Scenario without_truth_expectations(const Scenario& scenario, const std::string& link,
                                    std::vector<std::string>& failures) {
  const std::string why = " needs ground truth, which only a spawned hilemu supplies (this run "
                          "used " + link + "); run it with --link pty or --link inproc, or drop "
                          "that expectation for runs against a board";
  Scenario checkable = scenario;
  if (checkable.expect.final_pose) failures.push_back("the final_pose expectation" + why);
  if (checkable.expect.odometry_error) failures.push_back("the odometry_error expectation" + why);
  checkable.expect.final_pose.reset();
  checkable.expect.odometry_error.reset();
  for (std::size_t i = 0; i < checkable.mission.size(); ++i) {
    std::vector<std::optional<WheelDirection>>& wheels = checkable.mission[i].expect.wheels;
    bool any = false;
    for (const auto& wheel : wheels) any = any || wheel.has_value();
    if (any) {
      failures.push_back("the wheels expectation of step " + std::to_string(i + 1) + " (line " +
                         std::to_string(checkable.mission[i].line) + ")" + why);
    }
    wheels.assign(wheels.size(), std::nullopt);
  }
  return checkable;
}

}  // namespace hil::bench::scenario::detail
