#pragma once
// Units in flight, ordered by delivery time; units due at the same time leave in the order
// they were scheduled.
#include <algorithm>
#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "hil/bench/faults/delivery.hpp"

namespace hil::bench::faults::detail {

template <class Unit>
class DeliveryQueue {
 public:
  void schedule(Delivery<Unit> delivery) {
    const auto after = std::upper_bound(
        entries_.begin(), entries_.end(), delivery.deliver_us,
        [](std::uint64_t t_us, const Delivery<Unit>& e) { return t_us < e.deliver_us; });
    entries_.insert(after, std::move(delivery));
  }

  // Removes everything due at or after t_us (a link going down loses what is in flight).
  std::uint64_t drop_from(std::uint64_t t_us) {
    const auto first = std::lower_bound(
        entries_.begin(), entries_.end(), t_us,
        [](const Delivery<Unit>& e, std::uint64_t t) { return e.deliver_us < t; });
    const auto count = static_cast<std::uint64_t>(entries_.end() - first);
    entries_.erase(first, entries_.end());
    return count;
  }

  std::vector<Delivery<Unit>> pop_until(std::uint64_t t_us) {
    std::vector<Delivery<Unit>> due;
    while (!entries_.empty() && entries_.front().deliver_us <= t_us) {
      due.push_back(std::move(entries_.front()));
      entries_.pop_front();
    }
    return due;
  }

  std::optional<std::uint64_t> next_delivery_us() const {
    if (entries_.empty()) {
      return std::nullopt;
    }
    return entries_.front().deliver_us;
  }

 private:
  std::deque<Delivery<Unit>> entries_;
};

}  // namespace hil::bench::faults::detail
