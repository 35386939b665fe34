#include "hil/bench/trace/validate.hpp"

#include <algorithm>
#include <cstddef>
#include <string>

#include "hil/bench/trace/sample_columns.hpp"

namespace hil::bench::trace {

namespace {

constexpr std::uint16_t kMaxStandardCanId = 0x7FF;
constexpr std::uint8_t kMaxCanDataBytes = 8;

Error inconsistent(const std::string& what) {
  return {ErrorCode::kInconsistentTrace,
          "inconsistent trace: " + what + " (a bug in the code that filled the trace)"};
}

Status validate_header(const TraceHeader& header) {
  if (header.sample_period_us == 0) {
    return inconsistent("sample_period_us is 0");
  }
  for (std::size_t i = 0; i < header.wheel_names.size(); ++i) {
    const std::string& name = header.wheel_names[i];
    if (!is_valid_wheel_name(name)) {
      return inconsistent("wheel name '" + name + "' is not a lowercase identifier [a-z0-9_]");
    }
    if (std::count(header.wheel_names.begin(), header.wheel_names.end(), name) > 1) {
      return inconsistent("wheel name '" + name + "' appears twice");
    }
  }
  for (const std::uint8_t port : header.ports) {
    if (std::count(header.ports.begin(), header.ports.end(), port) > 1) {
      return inconsistent("port " + std::to_string(port) + " appears twice");
    }
  }
  return Done{};
}

Status validate_samples(const Trace& trace) {
  for (std::size_t i = 0; i < trace.samples.size(); ++i) {
    const Sample& sample = trace.samples[i];
    const std::string where = "sample " + std::to_string(i);
    if (sample.wheel_speed_rad_s.size() != trace.header.wheel_names.size()) {
      return inconsistent(where + " has " + std::to_string(sample.wheel_speed_rad_s.size()) +
                          " wheel speeds, the header names " +
                          std::to_string(trace.header.wheel_names.size()) + " wheels");
    }
    if (sample.ports.size() != trace.header.ports.size()) {
      return inconsistent(where + " has " + std::to_string(sample.ports.size()) +
                          " ports, the header lists " + std::to_string(trace.header.ports.size()));
    }
    if (i > 0 && sample.time_us <= trace.samples[i - 1].time_us) {
      return inconsistent(where + " does not come after the previous one in time");
    }
  }
  return Done{};
}

bool payload_matches(const WireEvent& event, WireMedium medium) {
  if (medium == WireMedium::kSerial) {
    return std::holds_alternative<SerialChunk>(event.payload);
  }
  const auto* frame = std::get_if<CanFrameRecord>(&event.payload);
  return frame != nullptr && frame->id <= kMaxStandardCanId && frame->len <= kMaxCanDataBytes;
}

Status validate_events(const Trace& trace) {
  for (std::size_t i = 0; i < trace.wire_events.size(); ++i) {
    const WireEvent& event = trace.wire_events[i];
    if (!payload_matches(event, trace.header.wire_medium)) {
      return inconsistent("wire event " + std::to_string(i) + " is not a valid " +
                          to_string(trace.header.wire_medium) + " payload");
    }
    if (i > 0 && event.time_us < trace.wire_events[i - 1].time_us) {
      return inconsistent("wire event " + std::to_string(i) + " goes back in time");
    }
  }
  for (std::size_t i = 0; i < trace.faults.size(); ++i) {
    if (trace.faults[i].end_us < trace.faults[i].start_us) {
      return inconsistent("fault " + std::to_string(i) + " ends before it starts");
    }
  }
  for (std::size_t i = 0; i < trace.steps.size(); ++i) {
    if (trace.steps[i].end_us < trace.steps[i].start_us) {
      return inconsistent("step " + std::to_string(i) + " ends before it starts");
    }
  }
  return Done{};
}

}  // namespace

Status validate_trace(const Trace& trace) {
  if (auto header = validate_header(trace.header); !header) {
    return header;
  }
  if (auto samples = validate_samples(trace); !samples) {
    return samples;
  }
  return validate_events(trace);
}

}  // namespace hil::bench::trace
