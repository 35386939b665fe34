#include "idle.hpp"

#include "hil/stm32/chip/cpu.hpp"
#include "hil/stm32/chip/registers.hpp"

namespace hil::stm32::pil::idle {
namespace {

namespace r = chip::systick;

// SysTick counts the processor clock, 168 MHz on netduinoplus2.
constexpr std::uint32_t kTicksPerUs = 168;
volatile bool g_expired = false;

}  // namespace

void sleep_for(std::uint32_t wall_us) {
  const std::uint32_t ticks = wall_us < r::kMaxReload / kTicksPerUs ? wall_us * kTicksPerUs
                                                                     : r::kMaxReload;
  g_expired = false;
  chip::reg(r::kLoad) = ticks;
  chip::reg(r::kVal) = 0;
  chip::reg(r::kCtrl) = r::kEnable | r::kTickInt | r::kProcessorClock;
  chip::disable_interrupts();
  if (!g_expired) {
    chip::wait_for_interrupt();  // SysTick, or a byte from the host
  }
  chip::enable_interrupts();
}

void on_systick() {
  chip::reg(r::kCtrl) = 0;
  g_expired = true;
}

}  // namespace hil::stm32::pil::idle
