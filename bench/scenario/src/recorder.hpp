#pragma once
// Watches a run session tick by tick: tracks which mission step runs, integrates what the wheels
// (ground truth) and the ports (wire commands) did per step, samples the trace at the scenario's
// period, collects the wire traffic, the firmware flags and the odometry error. On a link without
// ground truth the truth columns are NaN and the observation says there was none.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "hil/bench/session/run_session.hpp"
#include "hil/bench/scenario/scenario.hpp"
#include "hil/bench/trace/trace.hpp"
#include "observation.hpp"

namespace hil::bench::scenario::detail {

class Recorder {
 public:
  // Called when a mission step starts, with its name and the time since the mission started.
  using StepStarted = std::function<void(const std::string& name, std::uint64_t t_us)>;

  Recorder(const Scenario& scenario, session::RunSession& session, StepStarted on_step);

  // Right after session.start(): the start pose and the first step (or the rejection). The first
  // step starts once the stack's accelerometer calibration is over (runner.hpp).
  void mission_started();
  // After every session.tick().
  void after_tick();
  // The run ends now; `timed_out` when the scenario's max_duration ended it.
  void finish(bool timed_out);

  [[nodiscard]] std::uint64_t mission_time_us() const;
  [[nodiscard]] const RunObservation& observation() const { return run_; }
  [[nodiscard]] std::vector<trace::Sample>& samples() { return samples_; }
  [[nodiscard]] std::vector<trace::WireEvent>& wire_events() { return wire_; }
  [[nodiscard]] const std::vector<std::uint8_t>& ports() const { return ports_; }

 private:
  void take_results(std::uint64_t t_us);
  void start_first_step(std::uint64_t t_us);
  void integrate(double dt_s);
  void take_wire(std::uint64_t t_us);
  void take_sample(std::uint64_t t_us);
  [[nodiscard]] trace::PoseWorld relative_truth() const;

  const Scenario& scenario_;
  session::RunSession& session_;
  StepStarted on_step_;
  std::vector<std::uint8_t> ports_;  // robot motor ports, in the order of its wheels (wheels.hpp)
  std::uint64_t start_us_ = 0;       // emulator time at mission start
  trace::PoseWorld start_truth_;
  trace::PoseWorld last_truth_;      // at the previous tick, for the steps' truth paths
  trace::PoseWorld plan_relative_;   // the integrated motion-layer setpoint, start frame
  std::uint64_t last_tick_us_ = 0;
  std::uint64_t next_sample_us_ = 0;
  std::size_t results_seen_ = 0;
  std::size_t current_step_ = 0;
  std::size_t wire_out_seen_ = 0;
  std::size_t wire_in_seen_ = 0;
  RunObservation run_;
  std::vector<trace::Sample> samples_;
  std::vector<trace::WireEvent> wire_;
};

// The scenario with every expectation that needs ground truth taken out, and for each one taken
// out the failure a run without truth reports for it (`link`: the link it ran on).
[[nodiscard]] Scenario without_truth_expectations(const Scenario& scenario, const std::string& link,
                                                  std::vector<std::string>& failures);

// The wire value of a stack command: duty counts, BEMF counts, or ticks to the position goal.
[[nodiscard]] double wire_value(std::uint8_t port, const stack::MotorCommand& command,
                                std::int32_t position_ticks, trace::PortMode& mode);

}  // namespace hil::bench::scenario::detail
