#include "hil/bench/session/inproc_run_session.hpp"

#include "hil/bench/faults/emulator_applier.hpp"

namespace hil::bench::session {

hilemu_client::TruthSample truth_sample(const emulator::GroundTruth& truth, std::uint64_t time_us) {
  hilemu_client::TruthSample sample;
  sample.time_us = time_us;
  sample.pose_world = truth.pose_world;
  sample.wheel_count = truth.wheel_count;
  for (std::size_t i = 0; i < truth.wheel_count; ++i) {
    sample.wheel_speed_rad_s[i] = truth.wheels[i].angular_speed_rad_s;
  }
  return sample;
}

std::optional<hilemu_client::TruthSample> InprocRunSession::truth() const {
  return truth_sample(session_.emulator().plant().ground_truth(), session_.emulator().now_us());
}

std::unique_ptr<faults::FaultApplier> InprocRunSession::fault_applier(double noise_scale) {
  return std::make_unique<faults::EmulatorFaultApplier>(session_.emulator(), noise_scale);
}

}  // namespace hil::bench::session
