#pragma once
// The one check of every whole-number option (seeds, counts, durations, rates, ids): decimal
// digits only, within [min, max]. CLI11 alone reads `-3` into an unsigned option as 2^64 - 3 and
// `010` as octal 8; this refuses the first with the range and hands CLI11 the second as 10.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <limits>

namespace hil::cli {

// A validator for CLI::Option::transform (not check: CLI11 does not let a check hand on the
// decimal it read); its description, `[min..max]`, shows in --help.
CLI::Validator whole_number(std::uint64_t min,
                            std::uint64_t max = std::numeric_limits<std::uint64_t>::max());

}  // namespace hil::cli
