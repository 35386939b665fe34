#pragma once
// The four motor ports and the BEMF measurement round robin that drives them: every 1250 us the
// next motor coasts, settles 500 us and is sampled three times; each completed conversion runs
// the controller of all four motors on the latest (held) measurements. In Speed Mode there are
// no windows, only a plain controller refresh every slot.
//
// This is also the firmware's internal command interface: every setter validates first and
// changes nothing when it refuses.
#include <array>
#include <cstdint>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/firmware/motor_channel.hpp"
#include "hil/emulator/firmware/timing.hpp"

namespace hil::emulator::firmware {

enum class CommandResult : std::uint8_t {
  kOk,
  kInvalidPort,          // port outside 0..kMotorPorts-1
  kOutOfRange,           // a value outside what the firmware can honour
  kRefusedInSpeedMode,   // velocity and position modes need BEMF, which Speed Mode switches off
};

// How the latest measurement cycle of a motor ended.
enum class CycleOutcome : std::uint8_t { kMeasured, kDiscarded, kAborted };

// Velocity targets and MTP limits beyond what the BEMF guard can measure cannot be regulated.
inline constexpr std::int32_t kMaxBemfTargetCounts = 2000;

class MotorControl {
 public:
  MotorControl(Hardware& hardware, bool speed_mode_at_boot);

  // Power-on state: every motor coasting, defaults restored, schedule restarted at micros().
  void reset(bool speed_mode);
  std::uint32_t next_event_us() const;
  void service();

  CommandResult set_off(std::uint8_t port);
  CommandResult set_brake(std::uint8_t port);
  CommandResult set_pwm(std::uint8_t port, std::int16_t duty_counts);
  CommandResult set_velocity(std::uint8_t port, std::int32_t target_counts);
  CommandResult set_position_goal(std::uint8_t port, std::int32_t goal_ticks,
                                  std::int32_t speed_limit_counts);
  CommandResult set_gains(std::uint8_t port, const PidGains& gains);
  CommandResult set_limits(const PidLimits& limits);
  CommandResult set_offset(std::uint8_t port, std::int32_t offset_counts);
  CommandResult reset_position(std::uint8_t port);
  void set_speed_mode(bool enabled);
  // Watchdog, emergency stop and shutdown: every motor to OFF (coast) at once.
  void coast_all();
  // True once for each move-to-position that gave up since the last call (motor now braked).
  bool take_abandoned_move(std::uint8_t port) { return channels_[port].take_abandoned_move(); }

  bool speed_mode() const { return speed_mode_; }
  const MotorChannel& channel(std::uint8_t port) const { return channels_[port]; }
  const PidLimits& limits() const { return limits_; }
  std::uint32_t aborted_cycles() const { return aborted_cycles_; }
  std::uint32_t discarded_samples() const { return discarded_samples_; }
  CycleOutcome cycle_outcome(std::uint8_t port) const { return cycle_outcomes_[port]; }

 private:
  std::uint32_t sample_due_us() const;
  void start_slot(std::uint32_t now_us);
  void take_sample(std::uint32_t now_us);
  void finish_window(std::uint32_t now_us);
  void end_window();
  void update_all(std::uint32_t now_us);
  void apply(std::uint8_t port);
  void apply_if_open_loop(std::uint8_t port);

  Hardware& hardware_;
  std::array<MotorChannel, kMotorPorts> channels_{};
  PidLimits limits_;
  bool speed_mode_ = false;
  std::uint32_t next_slot_us_ = 0;
  std::uint8_t next_port_ = 0;
  bool window_active_ = false;
  std::uint8_t window_port_ = 0;
  std::uint32_t window_start_us_ = 0;
  std::uint8_t samples_taken_ = 0;
  std::int32_t raw_counts_[kBemfSamplesPerWindow] = {};
  std::uint32_t aborted_cycles_ = 0;
  std::uint32_t discarded_samples_ = 0;
  std::array<CycleOutcome, kMotorPorts> cycle_outcomes_{};
};

}  // namespace hil::emulator::firmware
