#pragma once
// Replaying a recording's command stream: the host-to-firmware bytes (serial) or frames (CAN) of
// a fixture recording are fed to a fresh in-process emulator at their recorded times, with no
// control stack deciding anything, and the plant's ground truth is sampled as the recorder
// samples it. With the recording's plant, firmware and seed this reproduces the recorded truth
// bit for bit; with a changed plant (or seed) the deviations show what the change does to the
// same commands.
//
// The handshake before the mission is not in the recording (traces start at the mission start),
// so the replay connects the way the run did (the in-process session's handshake), then hands
// the link over to the recorded stream. The scenario's plant and firmware fault timeline is
// played again at the same times (mission steps start when the recording says they did). A
// scenario with link faults is refused: they act on the bench's protocol link, which a replay
// does not have.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hil/bench/scenario/scenario.hpp"
#include "hil/bench/trace/result.hpp"
#include "hil/bench/trace/trace.hpp"
#include "hil/emulator/plant.hpp"

namespace hil::bench::scenario {

struct ReplayOptions {
  std::optional<emulator::PlantConfig> plant;  // replaces the scenario's (wiring and map included)
  std::string plant_file;                      // names the replacement in the replay's header
  std::optional<std::uint64_t> seed;           // replaces the recording's seed
};

// The replay as a trace: header of the recording (its ports dropped: no stack, no port
// samples), the seed and plant actually used; samples with ground truth and wheel speeds (the
// stack's odometry, plan and setpoint are NaN); the bytes or frames fed and received.
// kInconsistentTrace when the recording does not fit the scenario (another drivetrain, no
// samples, link faults) or the replay cannot connect.
[[nodiscard]] trace::Result<trace::Trace> replay_commands(const Scenario& scenario,
                                                          const trace::Trace& recording,
                                                          const ReplayOptions& options = {});

// The largest |replay - recording| of one samples.csv column over the samples both have (the
// same sample times), and when it occurred.
struct SignalDeviation {
  std::string column;
  double max_abs = 0.0;
  std::uint64_t at_us = 0;
  std::size_t samples = 0;  // samples compared
};

// Ground-truth pose and wheel-speed columns, in samples.csv order.
[[nodiscard]] std::vector<SignalDeviation> replay_deviations(const trace::Trace& replay,
                                                             const trace::Trace& recording);

}  // namespace hil::bench::scenario
