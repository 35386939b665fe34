#include "link_recovery.hpp"

#include <optional>

namespace hil::bench::scenario::detail {

bool link_was_lost(const RunObservation& run) {
  for (const stack::StepResult& result : run.all_results) {
    if (result.reason == stack::TerminationReason::link_lost) return true;
  }
  return false;
}

LinkRecovery await_link_recovery(session::RunSession& session,
                                 const std::function<std::uint64_t()>& run_time_us,
                                 const std::function<void(std::uint64_t)>& before_tick,
                                 std::uint64_t until_us) {
  const session::ProtocolPlatform& platform = session.platform();
  // Statuses are told apart by their uptime: it grows by 100 ms from one to the next.
  std::optional<std::uint32_t> last_uptime_ms;
  if (platform.telemetry().status) last_uptime_ms = platform.telemetry().status->uptime_ms;
  while (run_time_us() < until_us) {
    before_tick(run_time_us());
    session.tick();
    const std::optional<protocol::FirmwareStatus>& status = platform.telemetry().status;
    if (!status || status->uptime_ms == last_uptime_ms) continue;
    last_uptime_ms = status->uptime_ms;
    if (platform.link_healthy()) return LinkRecovery{true, status->flags};
  }
  return {};
}

}  // namespace hil::bench::scenario::detail
