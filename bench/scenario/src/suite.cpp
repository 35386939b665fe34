#include "hil/bench/scenario/suite.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>

namespace hil::bench::scenario {
namespace {

namespace fs = std::filesystem;

std::vector<SuiteEntry> scan_directory(const fs::path& root) {
  std::vector<SuiteEntry> found;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    fs::path relative = entry.path().lexically_relative(root);
    relative.replace_extension();
    found.push_back({entry.path().string(), relative.generic_string()});
  }
  std::sort(found.begin(), found.end(),
            [](const SuiteEntry& a, const SuiteEntry& b) { return a.name < b.name; });
  return found;
}

std::optional<std::size_t> parse_count(std::string_view text) {
  std::size_t value = 0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

}  // namespace

SuiteListing discover_scenarios(const std::vector<std::string>& paths) {
  SuiteListing listing;
  for (const std::string& path : paths) {
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      std::vector<SuiteEntry> found = scan_directory(path);
      if (found.empty()) {
        listing.error = path + ": no *.yaml scenario files in this directory; give a directory "
                               "of scenarios or scenario files";
        return listing;
      }
      listing.entries.insert(listing.entries.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(path, ec)) {
      listing.entries.push_back({path, fs::path(path).stem().string()});
    } else {
      listing.error = path + ": no such file or directory; check the path";
      return listing;
    }
  }
  return listing;
}

std::optional<Shard> parse_shard(std::string_view text, std::string& error) {
  const auto slash = text.find('/');
  const std::optional<std::size_t> index =
      slash == std::string_view::npos ? std::nullopt : parse_count(text.substr(0, slash));
  const std::optional<std::size_t> count =
      slash == std::string_view::npos ? std::nullopt : parse_count(text.substr(slash + 1));
  if (!index || !count || *count == 0 || *index == 0 || *index > *count) {
    error = "--shard '" + std::string(text) +
            "' is not K/N with 1 <= K <= N; e.g. --shard 2/4 runs the second of four parts";
    return std::nullopt;
  }
  return Shard{*index, *count};
}

std::vector<SuiteEntry> select_shard(const std::vector<SuiteEntry>& entries, const Shard& shard) {
  std::vector<SuiteEntry> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (i % shard.count == shard.index - 1) out.push_back(entries[i]);
  }
  return out;
}

}  // namespace hil::bench::scenario
