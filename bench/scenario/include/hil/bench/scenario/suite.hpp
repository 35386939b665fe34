#pragma once
// Which scenario files a `hilbench run` covers: files as given, directories searched
// recursively for *.yaml in sorted order, then an optional deterministic shard of that list.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hil::bench::scenario {

struct SuiteEntry {
  std::string path;
  // A file found in a directory: its path relative to that directory without ".yaml"
  // (wheel_order/mecanum_forward); a file given directly: its stem.
  std::string name;
};

struct SuiteListing {
  std::vector<SuiteEntry> entries;
  std::string error;  // a path that does not exist or holds no scenario; empty when fine
};

[[nodiscard]] SuiteListing discover_scenarios(const std::vector<std::string>& paths);

// `--shard K/N`: the K-th of N parts (1 <= K <= N).
struct Shard {
  std::size_t index = 1;
  std::size_t count = 1;
};
// Nothing and `error` set when the text is not K/N with 1 <= K <= N.
[[nodiscard]] std::optional<Shard> parse_shard(std::string_view text, std::string& error);
// Entry i (0-based, in sorted order) belongs to shard (i mod N) + 1, so every entry is in
// exactly one shard and the partition depends only on the sorted list.
[[nodiscard]] std::vector<SuiteEntry> select_shard(const std::vector<SuiteEntry>& entries,
                                                   const Shard& shard);

}  // namespace hil::bench::scenario
