#pragma once
// The mecanum robot's wheel names in the stack's order, as the wheel-pattern and polarity tests
// name them (one definition: the two files compile in one unity batch).
#include <string>
#include <vector>

namespace hil::bench::scenario::test {

inline const std::vector<std::string> kMecanum = {"front_left", "front_right", "back_left", "back_right"};

}  // namespace hil::bench::scenario::test
