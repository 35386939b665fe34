#pragma once
// FNV-1a, 64 bit: a stable hash of bytes, the same on every machine and compiler, so the
// determinism gate can compare runs by a number.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace hil::bench::trace {

inline constexpr std::uint64_t kFnv1a64Offset = 0xcbf29ce484222325ULL;
inline constexpr std::uint64_t kFnv1a64Prime = 0x100000001b3ULL;

[[nodiscard]] constexpr std::uint64_t fnv1a64(std::string_view bytes,
                                              std::uint64_t hash = kFnv1a64Offset) {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kFnv1a64Prime;
  }
  return hash;
}

// "0x" and 16 lowercase hex digits, as manifests and reports print hashes, and its inverse.
[[nodiscard]] std::string format_hash(std::uint64_t hash);
[[nodiscard]] std::optional<std::uint64_t> parse_hash(std::string_view text);

}  // namespace hil::bench::trace
