#pragma once
// One unit leaving a faulty channel: what arrives, when it was sent and when it arrives.
#include <cstdint>
#include <vector>

#include "hil/protocol/can_frame.hpp"

namespace hil::bench::faults {

template <class Unit>
struct Delivery {
  std::uint64_t sent_us = 0;
  std::uint64_t deliver_us = 0;  // never earlier than sent_us
  Unit unit;
};

using SerialDelivery = Delivery<std::vector<std::uint8_t>>;
using CanDelivery = Delivery<hil::protocol::CanFrame>;

}  // namespace hil::bench::faults
