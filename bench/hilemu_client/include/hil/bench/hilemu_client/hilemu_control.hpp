#pragma once
// The bench's end of a spawned hilemu's control channel (`hilemu --control stdio`,
// docs/hilemu-control.md): ground-truth records in, plant-fault states and firmware resets out,
// as JSON lines over hilemu's stdout and stdin. Never the robot link: the firmware cannot see
// this channel, the bench only uses it for what a real board has no way to tell (where the
// robot really is) or to do (break its own wiring).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

#include "hil/bench/faults/applier.hpp"
#include "hil/bench/hilemu_client/hilemu_process.hpp"
#include "hil/bench/hilemu_client/truth_sample.hpp"
#include "hil/emulator/plant/faults.hpp"

namespace hil::bench::hilemu_client {

// An `error` record: hilemu refused something the bench sent.
struct ControlRefusal {
  std::string message;
};
// A line that is not a record hilemu writes: the channel is broken.
struct ControlGarbage {
  std::string why;
};
using ControlRecord = std::variant<TruthSample, ControlRefusal, ControlGarbage>;

[[nodiscard]] ControlRecord decode_control_record(std::string_view line);
// The whole plant-fault state as one record (knobs hilemu does not get keep their healthy value).
[[nodiscard]] std::string encode_plant_faults(const emulator::plant::PlantFaults& faults);
[[nodiscard]] std::string encode_firmware_reset();
// Held in reset and the forced watchdog trip, as a whole.
[[nodiscard]] std::string encode_firmware_faults(bool held_in_reset, bool link_watchdog_tripped);

class HilemuControl {
 public:
  explicit HilemuControl(HilemuProcess& process) : process_(process) {}

  // Reads every record that has arrived; false once the channel broke (see failure()).
  bool poll();
  [[nodiscard]] const std::optional<TruthSample>& truth() const { return truth_; }
  [[nodiscard]] std::uint64_t truth_records() const { return truth_records_; }
  // Empty while the channel works; otherwise what went wrong, with hilemu's stderr tail.
  [[nodiscard]] const std::string& failure() const { return failure_; }

  bool send(const std::string& record);

 private:
  void fail(const std::string& why);

  HilemuProcess& process_;
  std::string pending_;
  std::optional<TruthSample> truth_;
  std::uint64_t truth_records_ = 0;
  std::string failure_;
};

// Plant and firmware faults of the fault engine, sent to a spawned hilemu.
class HilemuFaultApplier final : public faults::FaultApplier {
 public:
  HilemuFaultApplier(HilemuControl& control, double noise_scale)
      : control_(control), noise_scale_(noise_scale) {}
  void apply(const faults::PlantFaultState& state) override;
  void apply(const faults::FirmwareFaultState& state) override;

 private:
  HilemuControl& control_;
  double noise_scale_;
  std::uint32_t resets_done_ = 0;
};

}  // namespace hil::bench::hilemu_client
