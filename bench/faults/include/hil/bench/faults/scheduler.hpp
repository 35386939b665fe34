#pragma once
// Decides, from the simulated time and the mission's step starts, which faults of a timeline
// are active, and reports every activation and deactivation at its exact time (the trace
// records them as markers). No clock of its own: the runner tells it the time.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "hil/bench/faults/timeline.hpp"

namespace hil::bench::faults {

enum class FaultTransition : std::uint8_t { kActivated, kDeactivated };

struct FaultEvent {
  std::size_t fault_index = 0;  // index in the timeline
  FaultTransition transition = FaultTransition::kActivated;
  std::uint64_t at_us = 0;

  bool operator==(const FaultEvent&) const = default;
};

// When a fault was (or will be) active, as far as known so far.
struct FaultWindow {
  std::optional<std::uint64_t> start_us;  // nothing: its step has not started yet
  std::optional<std::uint64_t> end_us;    // nothing: open (until the end, or not started)
};

class FaultScheduler {
 public:
  explicit FaultScheduler(FaultTimeline timeline);

  // The mission step `name` starts at t_us. Faults anchored to it (first start only) get their
  // start time. t_us must not be earlier than the last advance_to(); an earlier time is taken
  // as that time, because events already reported cannot be moved back.
  void step_started(std::string_view name, std::uint64_t t_us);

  // Every transition at or before t_us not reported yet, ordered by time, then timeline index,
  // activation before deactivation (a zero-length fault reports both). Call it before pushing
  // or popping link traffic at t_us so faults starting at t_us already apply.
  std::vector<FaultEvent> advance_to(std::uint64_t t_us);

  // The run ends at t_us: reports what advance_to(t_us) would, then closes every fault still
  // active at t_us. Later calls report nothing.
  std::vector<FaultEvent> finish(std::uint64_t t_us);

  bool is_active(std::size_t fault_index) const;
  const FaultWindow& window(std::size_t fault_index) const;
  // Faults whose step never started (useful for a "fault never applied" warning at the end).
  std::vector<std::size_t> never_started() const;
  const FaultTimeline& timeline() const { return timeline_; }

 private:
  struct State {
    FaultWindow window;
    bool activation_reported = false;
    bool deactivation_reported = false;
  };

  void resolve_start(std::size_t index, std::uint64_t start_us);

  FaultTimeline timeline_;
  std::vector<State> states_;
  std::uint64_t now_us_ = 0;
  bool finished_ = false;
};

}  // namespace hil::bench::faults
