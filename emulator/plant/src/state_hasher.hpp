#pragma once
// FNV-1a over the exact bit patterns of the state, so two states hash equal only if every
// double and float is bit-identical (a tolerance would hide nondeterminism).
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace hil::emulator::plant {

class StateHasher {
 public:
  template <typename T>
  void add(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    unsigned char bytes[sizeof(T)];
    std::memcpy(bytes, &value, sizeof(T));
    for (const unsigned char byte : bytes) {
      hash_ = (hash_ ^ byte) * 0x100000001B3ULL;
    }
  }

  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xCBF29CE484222325ULL;
};

}  // namespace hil::emulator::plant
