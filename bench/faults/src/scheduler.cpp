#include "hil/bench/faults/scheduler.hpp"

#include <algorithm>
#include <tuple>

namespace hil::bench::faults {
namespace {

void sort_events(std::vector<FaultEvent>& events) {
  std::sort(events.begin(), events.end(), [](const FaultEvent& a, const FaultEvent& b) {
    return std::tie(a.at_us, a.fault_index, a.transition) <
           std::tie(b.at_us, b.fault_index, b.transition);
  });
}

}  // namespace

FaultScheduler::FaultScheduler(FaultTimeline timeline)
    : timeline_(std::move(timeline)), states_(timeline_.size()) {
  for (std::size_t i = 0; i < timeline_.size(); ++i) {
    if (timeline_[i].start.step.empty()) {
      resolve_start(i, timeline_[i].start.offset_us);
    }
  }
}

void FaultScheduler::resolve_start(std::size_t index, std::uint64_t start_us) {
  FaultWindow& w = states_[index].window;
  w.start_us = start_us;
  if (const auto& duration = timeline_[index].duration_us) {
    w.end_us = start_us + *duration;
  }
}

void FaultScheduler::step_started(std::string_view name, std::uint64_t t_us) {
  const std::uint64_t step_start_us = std::max(t_us, now_us_);
  for (std::size_t i = 0; i < timeline_.size(); ++i) {
    const FaultStart& start = timeline_[i].start;
    if (!start.step.empty() && start.step == name && !states_[i].window.start_us) {
      resolve_start(i, step_start_us + start.offset_us);
    }
  }
}

std::vector<FaultEvent> FaultScheduler::advance_to(std::uint64_t t_us) {
  std::vector<FaultEvent> events;
  if (finished_) {
    return events;
  }
  now_us_ = std::max(now_us_, t_us);
  for (std::size_t i = 0; i < states_.size(); ++i) {
    State& s = states_[i];
    if (!s.window.start_us || *s.window.start_us > now_us_) {
      continue;
    }
    if (!s.activation_reported) {
      s.activation_reported = true;
      events.push_back({i, FaultTransition::kActivated, *s.window.start_us});
    }
    if (s.window.end_us && *s.window.end_us <= now_us_ && !s.deactivation_reported) {
      s.deactivation_reported = true;
      events.push_back({i, FaultTransition::kDeactivated, *s.window.end_us});
    }
  }
  sort_events(events);
  return events;
}

std::vector<FaultEvent> FaultScheduler::finish(std::uint64_t t_us) {
  std::vector<FaultEvent> events = advance_to(t_us);
  if (finished_) {
    return events;
  }
  for (std::size_t i = 0; i < states_.size(); ++i) {
    State& s = states_[i];
    if (s.activation_reported && !s.deactivation_reported) {
      s.deactivation_reported = true;
      s.window.end_us = now_us_;
      events.push_back({i, FaultTransition::kDeactivated, now_us_});
    }
  }
  finished_ = true;
  sort_events(events);
  return events;
}

bool FaultScheduler::is_active(std::size_t fault_index) const {
  const State& s = states_.at(fault_index);
  return s.activation_reported && !s.deactivation_reported;
}

const FaultWindow& FaultScheduler::window(std::size_t fault_index) const {
  return states_.at(fault_index).window;
}

std::vector<std::size_t> FaultScheduler::never_started() const {
  std::vector<std::size_t> missing;
  for (std::size_t i = 0; i < states_.size(); ++i) {
    if (!states_[i].window.start_us) {
      missing.push_back(i);
    }
  }
  return missing;
}

}  // namespace hil::bench::faults
