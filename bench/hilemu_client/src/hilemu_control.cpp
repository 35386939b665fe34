#include "hil/bench/hilemu_client/hilemu_control.hpp"

#include <nlohmann/json.hpp>


namespace hil::bench::hilemu_client {
namespace {

using nlohmann::json;

template <std::size_t N>
json flags(const std::array<bool, N>& values) {
  json out = json::array();
  for (const bool value : values) out.push_back(value);
  return out;
}

ControlRecord decode_truth(const json& record) {
  TruthSample sample;
  const auto number = [&](const char* key, double& out) {
    if (!record.contains(key) || !record.at(key).is_number()) return false;
    out = record.at(key).get<double>();
    return true;
  };
  if (!record.contains("time_us") || !record.at("time_us").is_number_unsigned()) {
    return ControlGarbage{"a truth record without an unsigned 'time_us'"};
  }
  sample.time_us = record.at("time_us").get<std::uint64_t>();
  if (!number("x_m", sample.pose_world.x_m) || !number("y_m", sample.pose_world.y_m) ||
      !number("heading_rad", sample.pose_world.heading_rad)) {
    return ControlGarbage{"a truth record without numeric x_m, y_m and heading_rad"};
  }
  const json* wheels = record.contains("wheel_speed_rad_s") ? &record.at("wheel_speed_rad_s") : nullptr;
  if (wheels == nullptr || !wheels->is_array() || wheels->size() > sample.wheel_speed_rad_s.size()) {
    return ControlGarbage{"a truth record whose wheel_speed_rad_s is not an array of at most " +
                          std::to_string(sample.wheel_speed_rad_s.size()) + " numbers"};
  }
  for (std::size_t i = 0; i < wheels->size(); ++i) {
    if (!(*wheels)[i].is_number()) return ControlGarbage{"a non-numeric wheel speed"};
    sample.wheel_speed_rad_s[i] = (*wheels)[i].get<double>();
  }
  sample.wheel_count = static_cast<std::uint8_t>(wheels->size());
  return sample;
}

}  // namespace

ControlRecord decode_control_record(std::string_view line) {
  const json record = json::parse(line, nullptr, false);
  if (record.is_discarded() || !record.is_object() || !record.contains("type") ||
      !record.at("type").is_string()) {
    return ControlGarbage{"not a JSON object with a 'type'"};
  }
  const std::string type = record.at("type").get<std::string>();
  if (type == "truth") return decode_truth(record);
  if (type == "error" && record.contains("message") && record.at("message").is_string()) {
    return ControlRefusal{record.at("message").get<std::string>()};
  }
  return ControlGarbage{"an unknown record type '" + type + "'"};
}

std::string encode_plant_faults(const emulator::plant::PlantFaults& faults) {
  json permutation = json::array();
  for (const std::uint8_t port : faults.port_permutation) permutation.push_back(port);
  return json{{"type", "plant_faults"},
              {"port_permutation", permutation},
              {"motor_reversed", flags(faults.motor_reversed)},
              {"motor_dead", flags(faults.motor_dead)},
              {"wheel_blocked", flags(faults.wheel_blocked)},
              {"bemf_glitch_probability", faults.bemf_glitch_probability},
              {"noise_scale", faults.noise_scale},
              {"imu_extra_bias_dps", faults.imu_extra_bias_dps},
              {"imu_yaw_sign_error", faults.imu_yaw_sign_error},
              {"battery_extra_resistance_ohm", faults.battery_extra_resistance_ohm},
              {"battery_voltage_drop_v", faults.battery_voltage_drop_v},
              {"low_friction_patches_enabled", faults.low_friction_patches_enabled}}
      .dump();
}

std::string encode_firmware_reset() { return json{{"type", "reset_firmware"}}.dump(); }

std::string encode_firmware_faults(bool held_in_reset, bool link_watchdog_tripped) {
  return json{{"type", "firmware_faults"},
              {"held_in_reset", held_in_reset},
              {"link_watchdog_tripped", link_watchdog_tripped}}
      .dump();
}

void HilemuControl::fail(const std::string& why) {
  if (!failure_.empty()) return;
  failure_ = "the control channel of hilemu (" + process_.command_line() + ") broke: " + why;
  const std::string tail = process_.stderr_tail();
  if (!tail.empty()) failure_ += "\nhilemu's standard error:\n" + tail;
}

bool HilemuControl::poll() {
  if (!failure_.empty()) return false;
  pending_ += process_.take_stdout();
  std::size_t start = 0;
  for (std::size_t end = pending_.find('\n'); end != std::string::npos;
       end = pending_.find('\n', start)) {
    const std::string_view line(pending_.data() + start, end - start);
    start = end + 1;
    ControlRecord record = decode_control_record(line);
    if (auto* truth = std::get_if<TruthSample>(&record)) {
      truth_ = *truth;
      ++truth_records_;
    } else if (const auto* refusal = std::get_if<ControlRefusal>(&record)) {
      fail("hilemu refused a record: " + refusal->message);
    } else {
      fail(std::get<ControlGarbage>(record).why + ": " + std::string(line));
    }
  }
  pending_.erase(0, start);
  if (auto ended = process_.poll_exit()) fail("hilemu ended (" + ended->describe() + ")");
  return failure_.empty();
}

bool HilemuControl::send(const std::string& record) {
  if (auto written = process_.write_stdin(record + '\n'); !written) {
    fail(written.error().message);
  }
  return failure_.empty();
}

void HilemuFaultApplier::apply(const faults::PlantFaultState& state) {
  control_.send(encode_plant_faults(faults::plant_knobs(state, noise_scale_)));
}

// As the in-process EmulatorFaultApplier: a reset still held boots when released, one of zero
// length reboots now.
void HilemuFaultApplier::apply(const faults::FirmwareFaultState& state) {
  if (state.resets > resets_done_ && !state.held_in_reset) control_.send(encode_firmware_reset());
  resets_done_ = state.resets;
  control_.send(encode_firmware_faults(state.held_in_reset, state.link_watchdog_tripped));
}

}  // namespace hil::bench::hilemu_client
