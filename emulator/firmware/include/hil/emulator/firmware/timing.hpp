#pragma once
// Timer periods of the real firmware (docs/firmware-reference.md) and wrap-safe comparison of the
// 32-bit microsecond counter.
#include <cstdint>

namespace hil::emulator::firmware {

// One motor is measured every slot, round robin, so each motor every 4 slots (5 ms, 200 Hz).
inline constexpr std::uint32_t kBemfSlotPeriodUs = 1250;
inline constexpr std::uint32_t kBemfMeasurePeriodUs = kBemfSlotPeriodUs * 4;
// The measured motor coasts this long before sampling so the inductive kick has decayed.
inline constexpr std::uint32_t kBemfSettleUs = 500;
// Three conversions 22 us apart make the ~44 us sampling window; their median is the raw value.
inline constexpr std::uint32_t kBemfSampleSpacingUs = 22;
inline constexpr std::uint8_t kBemfSamplesPerWindow = 3;
// A measurement cycle not finished this long after it started is abandoned.
inline constexpr std::uint32_t kBemfCycleAbortUs = 2500;
// The MPU-9250 is polled at 50 Hz.
inline constexpr std::uint32_t kImuPollPeriodUs = 20000;

// True when `deadline_us` is at or before `now_us` on the wrapping counter (valid for gaps below ~35 minutes).
constexpr bool time_reached(std::uint32_t now_us, std::uint32_t deadline_us) {
  return static_cast<std::int32_t>(now_us - deadline_us) >= 0;
}

// The earlier of two future deadlines relative to `now_us`.
constexpr std::uint32_t earlier(std::uint32_t now_us, std::uint32_t a_us, std::uint32_t b_us) {
  return static_cast<std::int32_t>(a_us - now_us) <= static_cast<std::int32_t>(b_us - now_us)
             ? a_us
             : b_us;
}

}  // namespace hil::emulator::firmware
