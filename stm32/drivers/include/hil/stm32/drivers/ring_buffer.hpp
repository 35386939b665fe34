#pragma once
// A single-producer single-consumer queue between an interrupt handler and the main loop: one
// side only pushes, the other only pops, and each index is written by one side only, so no lock
// is needed. Capacity is a power of two; one slot stays free to tell full from empty.
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace hil::stm32::drivers {

template <class T, std::size_t Capacity>
class RingBuffer {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "a power of two");

 public:
  bool push(const T& value) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    const std::size_t next = (head + 1) & kMask;
    if (next == tail_.load(std::memory_order_acquire)) {
      return false;
    }
    slots_[head] = value;
    head_.store(next, std::memory_order_release);
    return true;
  }

  bool pop(T& value) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail == head_.load(std::memory_order_acquire)) {
      return false;
    }
    value = slots_[tail];
    tail_.store((tail + 1) & kMask, std::memory_order_release);
    return true;
  }

  // Producer side: room for `count` more before a push fails.
  bool has_room(std::size_t count) const {
    const std::size_t used =
        (head_.load(std::memory_order_relaxed) - tail_.load(std::memory_order_acquire)) & kMask;
    return used + count < Capacity;
  }

  bool empty() const {
    return head_.load(std::memory_order_acquire) == tail_.load(std::memory_order_acquire);
  }

 private:
  static constexpr std::size_t kMask = Capacity - 1;
  std::array<T, Capacity> slots_{};
  std::atomic<std::size_t> head_{0};
  std::atomic<std::size_t> tail_{0};
};

}  // namespace hil::stm32::drivers
