#pragma once
// Link faults on the in-process link. The session puts its fault channels between the
// emulator's endpoint and the platform when the timeline has link faults; the engine toggles
// them in run time (since the mission started) while the channels run on the emulator's clock,
// so every activation and deactivation is moved onto that clock on the way.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "hil/bench/faults/engine.hpp"
#include "hil/bench/faults/faulty_endpoint.hpp"
#include "hil/bench/faults/link_fault_target.hpp"
#include "hil/bench/faults/timeline.hpp"

namespace hil::bench::faults {

[[nodiscard]] bool has_link_faults(const faults::FaultTimeline& timeline);

// One channel direction seen from the engine: run times in, emulator times out.
class RunTimeChannel final : public faults::LinkFaultTarget {
 public:
  RunTimeChannel(faults::LinkFaultTarget& channel, std::uint64_t origin_us)
      : channel_(channel), origin_us_(origin_us) {}
  void activate(std::size_t fault_index, const faults::LinkFaultKind& kind, faults::FaultRng rng,
                std::uint64_t at_us) override;
  void deactivate(std::size_t fault_index, std::uint64_t at_us) override;

 private:
  faults::LinkFaultTarget& channel_;
  std::uint64_t origin_us_;
};

// The engine's FaultLinks over a session's fault channels (none: a timeline without link
// faults). Holds what the engine points to, so it must outlive the engine and stay in place.
class EngineLinks {
 public:
  // `origin_us`: the emulator's time when the mission started (run time 0).
  EngineLinks(faults::FaultyEndpoint* channels, std::uint64_t origin_us);
  EngineLinks(const EngineLinks&) = delete;
  EngineLinks& operator=(const EngineLinks&) = delete;

  [[nodiscard]] faults::FaultLinks links();

 private:
  std::optional<RunTimeChannel> host_to_fw_;
  std::optional<RunTimeChannel> fw_to_host_;
};

}  // namespace hil::bench::faults
