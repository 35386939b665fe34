#pragma once
// Whole-file reads and writes with errors a user can act on, for every file the bench writes
// (traces, recordings, reports).
#include <filesystem>
#include <string>
#include <string_view>

#include "hil/bench/trace/result.hpp"

namespace hil::bench::trace {

[[nodiscard]] Result<std::string> read_whole_file(const std::filesystem::path& path);
// Binary mode: the bytes on disk are exactly `bytes` on every platform.
[[nodiscard]] Status write_whole_file(const std::filesystem::path& path, std::string_view bytes);
[[nodiscard]] Status make_directories(const std::filesystem::path& directory);

}  // namespace hil::bench::trace
