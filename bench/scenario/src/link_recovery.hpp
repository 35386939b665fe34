#pragma once
// After a step ended `link lost` the mission is over, but what the firmware did about the silence
// is only known once it is heard again: its link-watchdog flag is latched until a status that
// reaches the host carries it. So the run goes on, the stack idle and the fault timeline still
// playing, until the link is back and a fresh status arrived, or the scenario's time is up.
#include <cstdint>
#include <functional>

#include "hil/bench/session/run_session.hpp"
#include "observation.hpp"

namespace hil::bench::scenario::detail {

struct LinkRecovery {
  bool link_back = false;
  std::uint8_t firmware_flags = 0;  // of the first status after the link came back
};

// Whether some step of the run ended `link lost`.
[[nodiscard]] bool link_was_lost(const RunObservation& run);

// Ticks `session` until the link is back and a status arrived, or run time reaches `until_us`.
// `run_time_us` gives the run time; `before_tick(t_us)` plays the faults up to t_us.
[[nodiscard]] LinkRecovery await_link_recovery(session::RunSession& session,
                                               const std::function<std::uint64_t()>& run_time_us,
                                               const std::function<void(std::uint64_t)>& before_tick,
                                               std::uint64_t until_us);

}  // namespace hil::bench::scenario::detail
