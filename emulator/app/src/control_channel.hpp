#pragma once
// hilemu's control channel (`--control stdio`, docs/hilemu-control.md): a side channel to the
// process that spawned it, separate from the robot link. JSON lines: hilemu writes ground-truth
// records to stdout at a fixed period of simulated time; it reads plant-fault states and
// firmware resets from stdin. Neither direction ever blocks the real-time loop: a truth record
// the reader has no room for is dropped and counted, input is read as far as it has arrived.
#include <cstdint>
#include <string>
#include <string_view>

#include "control_target.hpp"
#include "pil_plant.hpp"

namespace hil::emulator::app {

class ControlChannel {
 public:
  // Reads records from in_fd and writes to out_fd, both switched to non-blocking.
  ControlChannel(int in_fd, int out_fd, std::uint64_t truth_period_us);

  // Applies every complete record that has arrived. False once the controller closed its end
  // (stdin at end of file): nobody is left to use the robot.
  bool receive(ControlTarget& target);

  // Simulated time of the next truth record; the loop advances the robot to it exactly.
  [[nodiscard]] std::uint64_t next_truth_us() const { return next_truth_us_; }
  // Writes the record for the target's present and schedules the next one.
  void send_truth(const ControlTarget& target);

  // Before the target moves on to target_us: once a truth record is due by then, applies the
  // input that arrived and writes every due truth record, advancing the target exactly to each
  // one's time with advance_to. False once the controller closed its end.
  template <class AdvanceTo>
  bool run_to(std::uint64_t target_us, ControlTarget& target, AdvanceTo&& advance_to) {
    if (next_truth_us_ > target_us) return true;
    if (!receive(target)) return false;
    while (next_truth_us_ <= target_us) {
      advance_to(next_truth_us_);
      send_truth(target);
    }
    return true;
  }

  // The running cost of the firmware image's events on the chip (hilemu --pil-channel).
  void send_firmware_cost(const FirmwareCost& cost);

  [[nodiscard]] std::uint64_t dropped_records() const { return dropped_; }
  [[nodiscard]] std::uint64_t rejected_records() const { return rejected_; }

  // One input record applied to the target; empty on success, else what was wrong with it.
  [[nodiscard]] static std::string apply_record(std::string_view line, ControlTarget& target);
  // The truth record of the target's present, without the newline.
  [[nodiscard]] static std::string truth_record(const ControlTarget& target);

 private:
  void write_line(const std::string& line);

  int in_fd_;
  int out_fd_;
  std::uint64_t truth_period_us_;
  std::uint64_t next_truth_us_ = 0;
  std::string pending_input_;
  std::uint64_t dropped_ = 0;
  std::uint64_t rejected_ = 0;
};

}  // namespace hil::emulator::app
