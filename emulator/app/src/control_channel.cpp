#include "control_channel.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <iostream>
#include <nlohmann/json.hpp>

namespace hil::emulator::app {
namespace {

using nlohmann::json;

// Reads a boolean-per-index array into `out`; false with `error` set when it does not fit.
template <std::size_t N>
bool read_flags(const json& record, const char* key, std::array<bool, N>& out, std::string& error) {
  if (!record.contains(key)) return true;
  const json& value = record.at(key);
  if (!value.is_array() || value.size() > N) {
    error = std::string("'") + key + "' must be an array of at most " + std::to_string(N) + " booleans";
    return false;
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!value[i].is_boolean()) {
      error = std::string("'") + key + "' must hold booleans";
      return false;
    }
    out[i] = value[i].get<bool>();
  }
  return true;
}

bool read_number(const json& record, const char* key, double& out, std::string& error) {
  if (!record.contains(key)) return true;
  if (!record.at(key).is_number()) {
    error = std::string("'") + key + "' must be a number";
    return false;
  }
  out = record.at(key).get<double>();
  return true;
}

bool read_bool(const json& record, const char* key, bool& out, std::string& error) {
  if (!record.contains(key)) return true;
  if (!record.at(key).is_boolean()) {
    error = std::string("'") + key + "' must be true or false";
    return false;
  }
  out = record.at(key).get<bool>();
  return true;
}

bool read_permutation(const json& record, plant::PlantFaults& faults, std::string& error) {
  if (!record.contains("port_permutation")) return true;
  const json& value = record.at("port_permutation");
  std::array<bool, firmware::kMotorPorts> used{};
  if (!value.is_array() || value.size() != firmware::kMotorPorts) {
    error = "'port_permutation' must list " + std::to_string(firmware::kMotorPorts) + " ports";
    return false;
  }
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!value[i].is_number_unsigned() || value[i].get<unsigned>() >= firmware::kMotorPorts ||
        used[value[i].get<unsigned>()]) {
      error = "'port_permutation' must be a permutation of the ports 0.." +
              std::to_string(firmware::kMotorPorts - 1);
      return false;
    }
    used[value[i].get<unsigned>()] = true;
    faults.port_permutation[i] = static_cast<std::uint8_t>(value[i].get<unsigned>());
  }
  return true;
}

constexpr std::array<const char*, 12> kPlantFaultKeys = {
    "type",           "port_permutation",   "motor_reversed",
    "motor_dead",     "wheel_blocked",      "bemf_glitch_probability",
    "noise_scale",    "imu_extra_bias_dps", "imu_yaw_sign_error",
    "battery_extra_resistance_ohm", "battery_voltage_drop_v", "low_friction_patches_enabled"};

// A plant_faults record is the whole fault state: a knob it leaves out is healthy.
std::string apply_plant_faults(const json& record, ControlTarget& target) {
  for (const auto& item : record.items()) {
    bool known = false;
    for (const char* key : kPlantFaultKeys) known = known || item.key() == key;
    if (!known) return "unknown key '" + item.key() + "' in a plant_faults record";
  }
  plant::PlantFaults faults;
  std::string error;
  const bool ok = read_permutation(record, faults, error) &&
                  read_flags(record, "motor_reversed", faults.motor_reversed, error) &&
                  read_flags(record, "motor_dead", faults.motor_dead, error) &&
                  read_flags(record, "wheel_blocked", faults.wheel_blocked, error) &&
                  read_number(record, "bemf_glitch_probability", faults.bemf_glitch_probability, error) &&
                  read_number(record, "noise_scale", faults.noise_scale, error) &&
                  read_number(record, "imu_extra_bias_dps", faults.imu_extra_bias_dps, error) &&
                  read_bool(record, "imu_yaw_sign_error", faults.imu_yaw_sign_error, error) &&
                  read_number(record, "battery_extra_resistance_ohm",
                              faults.battery_extra_resistance_ohm, error) &&
                  read_number(record, "battery_voltage_drop_v", faults.battery_voltage_drop_v, error) &&
                  read_bool(record, "low_friction_patches_enabled",
                            faults.low_friction_patches_enabled, error);
  if (!ok) return error;
  target.plant().faults() = faults;
  return {};
}

// The held-in-reset and watchdog-trip states as a whole; a key left out is off.
std::string apply_firmware_faults(const json& record, ControlTarget& target) {
  for (const auto& item : record.items()) {
    if (item.key() != "type" && item.key() != "held_in_reset" && item.key() != "link_watchdog_tripped") {
      return "unknown key '" + item.key() + "' in a firmware_faults record";
    }
  }
  bool held = false;
  bool tripped = false;
  std::string error;
  if (!read_bool(record, "held_in_reset", held, error) ||
      !read_bool(record, "link_watchdog_tripped", tripped, error)) {
    return error;
  }
  target.set_held_in_reset(held);
  target.set_link_watchdog_tripped(tripped);
  return {};
}

}  // namespace

ControlChannel::ControlChannel(int in_fd, int out_fd, std::uint64_t truth_period_us)
    : in_fd_(in_fd), out_fd_(out_fd), truth_period_us_(truth_period_us) {
  ::fcntl(in_fd_, F_SETFL, ::fcntl(in_fd_, F_GETFL) | O_NONBLOCK);
  ::fcntl(out_fd_, F_SETFL, ::fcntl(out_fd_, F_GETFL) | O_NONBLOCK);
}

std::string ControlChannel::apply_record(std::string_view line, ControlTarget& target) {
  const json record = json::parse(line, nullptr, false);
  if (record.is_discarded() || !record.is_object()) return "not a JSON object";
  if (!record.contains("type") || !record.at("type").is_string()) {
    return "no 'type' key; give \"type\": \"plant_faults\", \"firmware_faults\" or "
           "\"reset_firmware\"";
  }
  const std::string type = record.at("type").get<std::string>();
  if (type == "plant_faults") return apply_plant_faults(record, target);
  if (type == "reset_firmware") {
    if (record.size() != 1) return "a reset_firmware record has no other keys";
    target.reset_firmware();
    return {};
  }
  if (type == "firmware_faults") return apply_firmware_faults(record, target);
  return "unknown record type '" + type +
         "'; hilemu takes plant_faults, firmware_faults and reset_firmware";
}

bool ControlChannel::receive(ControlTarget& target) {
  std::array<char, 4096> buffer{};
  bool open = true;
  for (;;) {
    const ssize_t got = ::read(in_fd_, buffer.data(), buffer.size());
    if (got > 0) {
      pending_input_.append(buffer.data(), static_cast<std::size_t>(got));
      continue;
    }
    open = got < 0 && (errno == EAGAIN || errno == EINTR);
    break;
  }
  std::size_t start = 0;
  for (std::size_t end = pending_input_.find('\n'); end != std::string::npos;
       end = pending_input_.find('\n', start)) {
    const std::string_view line(pending_input_.data() + start, end - start);
    start = end + 1;
    if (line.empty()) continue;
    if (std::string error = apply_record(line, target); !error.empty()) {
      ++rejected_;
      std::cerr << "hilemu: control record refused: " << error << ": " << line << '\n';
      write_line(json{{"type", "error"}, {"message", error}}.dump());
    }
  }
  pending_input_.erase(0, start);
  return open;
}

std::string ControlChannel::truth_record(const ControlTarget& target) {
  const GroundTruth truth = target.plant().ground_truth();
  json wheels = json::array();
  for (std::size_t i = 0; i < truth.wheel_count; ++i) wheels.push_back(truth.wheels[i].angular_speed_rad_s);
  return json{{"type", "truth"},
              {"time_us", target.now_us()},
              {"x_m", truth.pose_world.x_m},
              {"y_m", truth.pose_world.y_m},
              {"heading_rad", truth.pose_world.heading_rad},
              {"wheel_speed_rad_s", wheels}}
      .dump();
}

void ControlChannel::send_truth(const ControlTarget& target) {
  write_line(truth_record(target));
  next_truth_us_ = target.now_us() + truth_period_us_;
}

void ControlChannel::send_firmware_cost(const FirmwareCost& cost) {
  write_line(json{{"type", "firmware_cost"},
                  {"events", cost.events},
                  {"instructions", cost.instructions},
                  {"instructions_per_event_max", cost.max_per_event},
                  {"simulated_ms", cost.milliseconds},
                  {"instructions_per_ms_max", cost.max_per_ms}}
                 .dump());
}

void ControlChannel::write_line(const std::string& line) {
  const std::string out = line + '\n';
  // A record is far below PIPE_BUF, so a pipe takes it whole or not at all.
  if (::write(out_fd_, out.data(), out.size()) != static_cast<ssize_t>(out.size())) ++dropped_;
}

}  // namespace hil::emulator::app
