#pragma once
// The interface ci/vcan-uml brings up for the vcan-labelled tests of this executable.
namespace hil::test {
inline constexpr const char* kInterface = "vcan0";
}  // namespace hil::test
