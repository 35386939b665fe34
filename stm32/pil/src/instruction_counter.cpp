#include "instruction_counter.hpp"

#include "hil/stm32/chip/registers.hpp"

namespace hil::stm32::pil::instruction_counter {

namespace r = chip::tim;

void start() {
  chip::reg(r::kTim2 + r::kPsc) = 0;
  chip::reg(r::kTim2 + r::kArr) = 0xFFFFFFFFU;
  chip::reg(r::kTim2 + r::kCr1) = r::kCr1Enable;
}

std::uint32_t now() { return chip::reg(r::kTim2 + r::kCnt); }

}  // namespace hil::stm32::pil::instruction_counter
