#pragma once
// What serial and CAN channels share once a unit's content is final: the unit-level fate
// (drop, duplicate, hold, delay), FIFO order for units not held, disconnect, the in-flight
// queue and the counters.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "active_link_faults.hpp"
#include "delivery_queue.hpp"
#include "hil/bench/faults/link_stats.hpp"

namespace hil::bench::faults::detail {

template <class Unit>
class ChannelCore {
 public:
  void activate(std::size_t index, const LinkFaultKind& kind, FaultRng rng, std::uint64_t at_us) {
    faults_.activate(index, kind, rng);
    if (std::holds_alternative<Disconnect>(kind)) {
      stats_.units_lost_disconnected += queue_.drop_from(at_us);
    }
  }
  void deactivate(std::size_t index) { faults_.deactivate(index); }

  ActiveLinkFaults& faults() { return faults_; }
  LinkStats& stats() { return stats_; }
  const LinkStats& stats() const { return stats_; }

  // Counts a unit lost because the link is down.
  void lose_disconnected() { ++stats_.units_lost_disconnected; }

  // Line noise reaches the receiver when it happens, whatever the data in flight does.
  void deliver_garbage(std::uint64_t sent_us, Unit unit) {
    ++stats_.units_garbage;
    queue_.schedule({sent_us, sent_us, std::move(unit)});
  }

  // Schedules a unit ready at the receiver at ready_us before delays.
  void deliver(std::uint64_t sent_us, std::uint64_t ready_us, Unit unit, const UnitFate& fate) {
    if (fate.dropped) {
      ++stats_.units_dropped;
      return;
    }
    std::uint64_t deliver_us = ready_us + fate.delay_us;
    if (fate.held) {
      ++stats_.units_held_for_reorder;
    } else {
      // A wire keeps its order: jitter may bunch units up but never swaps them.
      deliver_us = std::max(deliver_us, fifo_floor_us_);
      fifo_floor_us_ = deliver_us;
    }
    if (fate.duplicated) {
      ++stats_.units_duplicated;
      queue_.schedule({sent_us, deliver_us, unit});
    }
    queue_.schedule({sent_us, deliver_us, std::move(unit)});
  }

  std::vector<Delivery<Unit>> pop(std::uint64_t t_us) {
    std::vector<Delivery<Unit>> due = queue_.pop_until(t_us);
    stats_.units_delivered += due.size();
    return due;
  }
  std::optional<std::uint64_t> next_delivery_us() const { return queue_.next_delivery_us(); }

 private:
  ActiveLinkFaults faults_;
  DeliveryQueue<Unit> queue_;
  LinkStats stats_;
  std::uint64_t fifo_floor_us_ = 0;
};

}  // namespace hil::bench::faults::detail
