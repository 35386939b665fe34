#pragma once
// The emulator's simulated clock counts microseconds; its tests write durations in milliseconds
// as `20 * kMs`. One definition for every test file, since test executables compile their
// sources in unity batches.
#include <cstdint>

namespace hil::emulator::test {

inline constexpr std::uint64_t kMs = 1000;

}  // namespace hil::emulator::test
