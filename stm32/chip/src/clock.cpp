#include "hil/stm32/chip/clock.hpp"

#include <cstdint>

#include "hil/stm32/chip/registers.hpp"

namespace hil::stm32::chip {
namespace {

// Polls a ready bit a bounded number of times: HSE start-up is specified at 2 ms at most, far
// below this budget at 16 MHz, so running out of it means the part is missing or broken.
constexpr std::uint32_t kReadyPolls = 200000;

bool wait_ready(std::uintptr_t address, std::uint32_t bit) {
  for (std::uint32_t poll = 0; poll < kReadyPolls; ++poll) {
    if ((reg(address) & bit) != 0U) {
      return true;
    }
  }
  return false;
}

// RCC_CFGR fields: SW (system clock switch) PLL, HPRE /1, PPRE1 /4, PPRE2 /2.
constexpr std::uint32_t kSwPll = 2U;
constexpr std::uint32_t kSwsMask = 3U << 2U;
constexpr std::uint32_t kSwsPll = 2U << 2U;
constexpr std::uint32_t kPpre1Div4 = 5U << 10U;
constexpr std::uint32_t kPpre2Div2 = 4U << 13U;
constexpr std::uint32_t kPllSourceHse = 1U << 22U;

}  // namespace

bool start_system_clock(const ClockPlan& plan) {
  reg(rcc::kCr) |= rcc::kCrHseOn;
  if (!wait_ready(rcc::kCr, rcc::kCrHseRdy)) {
    return false;
  }
  reg(rcc::kPllcfgr) = plan.pll_m | (plan.pll_n << 6U) | (((plan.pll_p / 2U) - 1U) << 16U) |
                       kPllSourceHse | (plan.pll_q << 24U);
  reg(rcc::kCr) |= rcc::kCrPllOn;
  if (!wait_ready(rcc::kCr, rcc::kCrPllRdy)) {
    return false;
  }
  reg(flash::kAcr) = plan.flash_wait_states | flash::kPrefetch | flash::kInstructionCache |
                     flash::kDataCache;
  reg(rcc::kCfgr) = kPpre1Div4 | kPpre2Div2 | kSwPll;
  return wait_ready(rcc::kCfgr, kSwsPll) && (reg(rcc::kCfgr) & kSwsMask) == kSwsPll;
}

}  // namespace hil::stm32::chip
