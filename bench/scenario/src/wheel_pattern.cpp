#include "hil/bench/scenario/wheel_pattern.hpp"

#include <algorithm>
#include <cmath>

#include "plant_wheels.hpp"

namespace hil::bench::scenario {
namespace {

// -1, 0, +1 for each total, zero below kStillFraction of the largest magnitude or the floor.
std::vector<int> signs_of(std::span<const double> totals, double floor) {
  double largest = 0.0;
  for (const double v : totals) largest = std::max(largest, std::abs(v));
  std::vector<int> out;
  for (const double v : totals) {
    const bool still = largest < floor || std::abs(v) < kStillFraction * largest;
    out.push_back(still ? 0 : (v > 0.0 ? 1 : -1));
  }
  return out;
}

struct Words {
  std::vector<std::string> labels;      // "front-right", "port 1"
  const char* moved;                    // "turned", "was commanded"
  const char* names[3];                 // for -1, 0, +1
  const char* swapped_suffix;           // "" or " commands"
  const char* spins[2];                 // one reversed: for observed -1 and +1
};

std::string name_of(const Words& words, int sign) { return words.names[sign + 1]; }

std::vector<std::string> explain(std::span<const std::optional<int>> expected,
                                 std::span<const int> observed, const Words& words) {
  std::vector<std::size_t> wrong;
  for (std::size_t i = 0; i < expected.size() && i < observed.size(); ++i) {
    if (expected[i] && *expected[i] != observed[i]) wrong.push_back(i);
  }
  if (wrong.empty()) return {};
  if (wrong.size() == 2) {
    const std::size_t a = wrong[0];
    const std::size_t b = wrong[1];
    if (observed[a] == *expected[b] && observed[b] == *expected[a]) {
      return {words.labels[a] + " and " + words.labels[b] + words.swapped_suffix +
              " look swapped: " + words.labels[a] + " " + words.moved + " " +
              name_of(words, observed[a]) + " and " + words.labels[b] + " " +
              name_of(words, observed[b]) + ", expected the other way round; check the wiring "
              "or the robot file's motor ports"};
    }
  }
  // Exactly one wheel turning against its expected direction is the finding a user can act on;
  // wheels that merely stalled or crept are its consequence (the others fight it).
  std::vector<std::size_t> opposite;
  for (const std::size_t i : wrong) {
    if (observed[i] != 0 && observed[i] == -*expected[i]) opposite.push_back(i);
  }
  std::vector<std::string> out;
  if (opposite.size() == 1) {
    const std::size_t i = opposite[0];
    out.push_back(words.labels[i] + " " + words.spins[observed[i] > 0 ? 1 : 0] + " (expected " +
                  name_of(words, *expected[i]) + "); check that motor's polarity or its "
                  "'inverted' flag in the robot file");
  }
  for (const std::size_t i : wrong) {
    if (opposite.size() == 1 && i == opposite[0]) continue;
    out.push_back(words.labels[i] + " " + words.moved + " " + name_of(words, observed[i]) +
                  ", expected " + name_of(words, *expected[i]));
  }
  return out;
}

int sign_of(WheelDirection d) {
  return d == WheelDirection::forward ? 1 : (d == WheelDirection::backward ? -1 : 0);
}
int sign_of(CommandSign s) {
  return s == CommandSign::positive ? 1 : (s == CommandSign::negative ? -1 : 0);
}

template <class T>
std::vector<std::optional<int>> optional_signs(std::span<const std::optional<T>> values) {
  std::vector<std::optional<int>> out;
  for (const auto& v : values) out.push_back(v ? std::optional<int>(sign_of(*v)) : std::nullopt);
  return out;
}

template <class T>
std::vector<int> plain_signs(std::span<const T> values) {
  std::vector<int> out;
  for (const T& v : values) out.push_back(sign_of(v));
  return out;
}

}  // namespace

const char* to_string(WheelDirection direction) {
  switch (direction) {
    case WheelDirection::forward: return "forward";
    case WheelDirection::backward: return "backward";
    case WheelDirection::still: return "still";
  }
  return "?";
}

const char* to_string(CommandSign sign) {
  switch (sign) {
    case CommandSign::positive: return "positive";
    case CommandSign::negative: return "negative";
    case CommandSign::zero: return "zero";
  }
  return "?";
}

std::vector<WheelDirection> classify_wheels(std::span<const double> rotation_rad, double floor_rad) {
  std::vector<WheelDirection> out;
  for (const int s : signs_of(rotation_rad, floor_rad)) {
    out.push_back(s > 0 ? WheelDirection::forward
                        : (s < 0 ? WheelDirection::backward : WheelDirection::still));
  }
  return out;
}

std::vector<CommandSign> classify_commands(std::span<const double> command_integral, double floor) {
  std::vector<CommandSign> out;
  for (const int s : signs_of(command_integral, floor)) {
    out.push_back(s > 0 ? CommandSign::positive : (s < 0 ? CommandSign::negative : CommandSign::zero));
  }
  return out;
}

std::vector<std::string> explain_wheels(std::span<const std::optional<WheelDirection>> expected,
                                        std::span<const WheelDirection> observed,
                                        std::span<const std::string> wheel_names) {
  Words words{{}, "turned", {"backward", "still", "forward"}, "", {"spins backwards", "spins forwards"}};
  for (std::string name : wheel_names) {
    std::replace(name.begin(), name.end(), '_', '-');
    words.labels.push_back(name);
  }
  return explain(optional_signs(expected), plain_signs(observed), words);
}

std::vector<std::string> explain_commands(std::span<const std::optional<CommandSign>> expected,
                                          std::span<const CommandSign> observed) {
  Words words{{}, "was commanded", {"negative", "zero", "positive"}, " commands",
              {"is commanded negative", "is commanded positive"}};
  for (std::size_t port = 0; port < expected.size(); ++port) {
    words.labels.push_back("port " + std::to_string(port));
  }
  return explain(optional_signs(expected), plain_signs(observed), words);
}

std::optional<std::string> explain_polarity(std::span<const WheelDirection> wheels,
                                            std::span<const CommandSign> commands,
                                            const stack::Wheels<stack::MotorCalibration>& motors,
                                            std::span<const std::string> wheel_names) {
  struct Disobeying {
    std::size_t wheel;  // the plant's index
    stack::MotorCalibration motor;
  };
  std::optional<Disobeying> against;
  bool several = false;
  stack::for_each_wheel(motors, [&](auto wheel, const stack::MotorCalibration& motor) {
    const std::optional<std::size_t> i = detail::plant_wheel_index(wheel_names, wheel);
    if (!i || *i >= wheels.size() || motor.port >= commands.size()) return;
    const int command = sign_of(commands[motor.port]) * (motor.inverted ? -1 : 1);
    if (command == 0 || sign_of(wheels[*i]) != -command) return;
    several = several || against.has_value();
    against = Disobeying{*i, motor};
  });
  if (!against || several) return std::nullopt;
  const stack::MotorCalibration& motor = against->motor;
  const WheelDirection turned = wheels[against->wheel];
  std::string name = wheel_names[against->wheel];
  std::replace(name.begin(), name.end(), '_', '-');
  return name + " turned " + to_string(turned) + " while port " +
         std::to_string(motor.port) + " was commanded " + to_string(commands[motor.port]) +
         (motor.inverted ? " (declared inverted)" : "") + " to turn it " +
         (sign_of(turned) > 0 ? "backward" : "forward") +
         ": that motor runs reversed; check its polarity or its 'inverted' flag in the robot file";
}

}  // namespace hil::bench::scenario
