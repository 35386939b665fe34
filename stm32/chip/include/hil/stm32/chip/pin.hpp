#pragma once
// A GPIO pin by port and number, as boards name them (PE9 = {Port::E, 9}).
#include <cstdint>

namespace hil::stm32::chip {

enum class Port : std::uint8_t { A, B, C, D, E, F, G, H, I };

struct Pin {
  Port port;
  std::uint8_t number;  // 0..15
};

}  // namespace hil::stm32::chip
