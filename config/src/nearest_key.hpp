#pragma once
// The suggestion of an unknown key's message: the known key a typo most likely meant.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hil::config::detail {

// The key of `known` closest to `key` by edit distance (insertions, deletions, substitutions and
// swaps of neighbours), when it is close enough to be a typo: at most a third of the key's
// length, and at least one edit. Nothing otherwise.
[[nodiscard]] std::optional<std::string> nearest_key(std::string_view key,
                                                     const std::vector<std::string>& known);

}  // namespace hil::config::detail
