#include "hil/bench/scenario/replay.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "hil/bench/faults/emulator_applier.hpp"
#include "hil/bench/faults/engine.hpp"
#include "hil/bench/session/inproc_session.hpp"
#include "hil/bench/trace/sample_columns.hpp"

namespace hil::bench::scenario {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr trace::PoseWorld kNoPose{kNan, kNan, kNan};

trace::Error unfit(const std::string& what) { return {trace::ErrorCode::kInconsistentTrace, what}; }

std::uint64_t last_time_us(const trace::Trace& recording) {
  std::uint64_t last = recording.samples.back().time_us;
  if (!recording.wire_events.empty()) last = std::max(last, recording.wire_events.back().time_us);
  for (const trace::StepResult& step : recording.steps) last = std::max(last, step.end_us);
  return last;
}

// Feeds the host-to-firmware events of one tick and collects what the firmware sent since.
class RecordedLink {
 public:
  RecordedLink(const trace::Trace& recording, emulator::Emulator& emulator, trace::Trace& out)
      : events_(recording.wire_events), emulator_(emulator), out_(out) {}

  void feed_until(std::uint64_t t_us) {
    for (; next_ < events_.size() && events_[next_].time_us <= t_us; ++next_) {
      const trace::WireEvent& event = events_[next_];
      if (event.direction != trace::WireDirection::kHostToFirmware) continue;
      if (const auto* chunk = std::get_if<trace::SerialChunk>(&event.payload)) {
        emulator_.host_write_serial(chunk->bytes);
      } else {
        const auto& record = std::get<trace::CanFrameRecord>(event.payload);
        protocol::CanFrame frame;
        frame.id = record.id;
        frame.len = record.len;
        std::copy(record.data.begin(), record.data.end(), frame.data);
        emulator_.host_send_can(frame);
      }
      out_.wire_events.push_back({t_us, event.direction, event.payload});
    }
    collect(t_us);
  }

 private:
  void collect(std::uint64_t t_us) {
    if (out_.header.wire_medium == trace::WireMedium::kSerial) {
      std::vector<std::uint8_t> bytes;
      emulator_.host_read_serial(bytes);
      if (!bytes.empty()) {
        out_.wire_events.push_back(
            {t_us, trace::WireDirection::kFirmwareToHost, trace::SerialChunk{bytes}});
      }
      return;
    }
    protocol::CanFrame frame;
    while (emulator_.host_receive_can(frame)) {
      trace::CanFrameRecord record;
      record.id = frame.id;
      record.len = frame.len;
      std::copy(frame.data, frame.data + record.data.size(), record.data.begin());
      out_.wire_events.push_back({t_us, trace::WireDirection::kFirmwareToHost, record});
    }
  }

  const std::vector<trace::WireEvent>& events_;
  emulator::Emulator& emulator_;
  trace::Trace& out_;
  std::size_t next_ = 0;
};

trace::Sample truth_sample(const emulator::Emulator& emulator, std::uint64_t t_us) {
  const emulator::GroundTruth ground = emulator.plant().ground_truth();
  trace::Sample sample;
  sample.time_us = t_us;
  sample.truth_world = {ground.pose_world.x_m, ground.pose_world.y_m,
                        ground.pose_world.heading_rad};
  sample.odometry_world = kNoPose;
  sample.plan_world = kNoPose;
  sample.setpoint_body = {kNan, kNan, kNan};
  for (std::size_t i = 0; i < ground.wheel_count; ++i) {
    sample.wheel_speed_rad_s.push_back(ground.wheels[i].angular_speed_rad_s);
  }
  return sample;
}

// Mission steps the recording says started, with their start times, in order.
std::vector<std::pair<std::string, std::uint64_t>> step_starts(const trace::Trace& recording) {
  std::vector<std::pair<std::string, std::uint64_t>> out;
  for (const trace::StepResult& step : recording.steps) {
    if (step.termination != "not run") out.emplace_back(step.name, step.start_us);
  }
  return out;
}

bool is_replayed_signal(const trace::SampleColumn& column) {
  switch (column.field) {
    case trace::SampleField::kTruthX:
    case trace::SampleField::kTruthY:
    case trace::SampleField::kTruthHeading:
    case trace::SampleField::kWheelSpeed:
      return true;
    default:
      return false;
  }
}

}  // namespace

trace::Result<trace::Trace> replay_commands(const Scenario& scenario, const trace::Trace& recording,
                                            const ReplayOptions& options) {
  if (recording.samples.empty()) {
    return unfit("the recording of " + recording.header.scenario + " has no samples; re-record it");
  }
  if (auto problem = faults::unsupported_in_process(scenario.faults)) {
    return unfit(scenario.file + ": " + *problem);
  }
  session::InprocSessionConfig config;
  config.plant = options.plant.value_or(scenario.plant);
  config.firmware = scenario.firmware;
  config.robot = scenario.robot;
  config.seed = options.seed.value_or(recording.header.seed);
  const std::size_t wheels = emulator::plant::wheel_count(config.plant.chassis.kind);
  if (wheels != recording.header.wheel_names.size()) {
    return unfit("the plant has " + std::to_string(wheels) + " wheels but the recording " +
                 std::to_string(recording.header.wheel_names.size()) +
                 "; replay onto a plant of the recording's drivetrain");
  }
  std::optional<session::InprocSession> session;
  try {
    session.emplace(config);
  } catch (const std::invalid_argument& e) {
    return unfit(scenario.file + ": the robot cannot be driven: " + e.what());
  }
  const session::ConnectResult connected = session->connect();
  if (!connected.ok) return unfit("the replay could not connect: " + connected.error);

  trace::Trace out;
  out.header = recording.header;
  out.header.seed = config.seed;
  out.header.ports.clear();
  if (options.plant) out.header.plant = options.plant_file;
  emulator::Emulator& emulator = session->emulator();
  faults::EmulatorFaultApplier applier(emulator, scenario.noise_scale);
  // Link faults are refused above (unsupported_in_process), so the engine needs no channels.
  faults::FaultEngine engine(scenario.faults, config.seed, applier, faults::FaultLinks{});
  RecordedLink link(recording, emulator, out);
  const auto starts = step_starts(recording);
  std::size_t next_step = 0;
  const auto start_steps_until = [&](std::uint64_t t_us) {
    for (; next_step < starts.size() && starts[next_step].second <= t_us; ++next_step) {
      engine.step_started(starts[next_step].first, starts[next_step].second);
    }
  };

  const std::uint64_t start_us = emulator.now_us();
  const std::uint64_t period_us = session->control_period_us();
  const std::uint64_t end_us = last_time_us(recording);
  start_steps_until(0);
  out.samples.push_back(truth_sample(emulator, 0));
  std::uint64_t next_sample_us = out.header.sample_period_us;
  std::uint64_t t_us = 0;
  while (t_us < end_us) {
    (void)engine.advance_to(t_us);
    t_us += period_us;
    emulator.advance_to(start_us + t_us);
    link.feed_until(t_us);
    start_steps_until(t_us);
    if (t_us >= next_sample_us) {
      out.samples.push_back(truth_sample(emulator, t_us));
      next_sample_us = t_us + out.header.sample_period_us;
    }
  }
  (void)engine.finish(t_us);
  out.verdict.passed = true;
  return out;
}

std::vector<SignalDeviation> replay_deviations(const trace::Trace& replay,
                                               const trace::Trace& recording) {
  std::vector<SignalDeviation> out;
  for (const trace::SampleColumn& column : trace::sample_columns(replay.header)) {
    if (!is_replayed_signal(column)) continue;
    SignalDeviation deviation{column.name};
    auto reference = recording.samples.begin();
    for (const trace::Sample& sample : replay.samples) {
      reference = std::lower_bound(reference, recording.samples.end(), sample.time_us,
                                   [](const trace::Sample& s, std::uint64_t t) {
                                     return s.time_us < t;
                                   });
      if (reference == recording.samples.end()) break;
      if (reference->time_us != sample.time_us) continue;
      const double difference =
          std::abs(trace::column_value(column, sample) - trace::column_value(column, *reference));
      ++deviation.samples;
      if (difference > deviation.max_abs || std::isnan(difference)) {
        deviation.max_abs = difference;
        deviation.at_us = sample.time_us;
      }
    }
    out.push_back(deviation);
  }
  return out;
}

}  // namespace hil::bench::scenario
