#pragma once
// The transport layer's error model: every runtime failure is a value the caller must look at
// (C++20 has no std::expected, and clang-14 used for the fuzz builds lacks it).
#include <string>
#include <utility>
#include <variant>

namespace hil::transport {

enum class ErrorCode {
  kInvalidSpec,       // a link spec that does not parse
  kUnsupportedBaud,   // not a standard termios rate
  kDeviceMissing,     // no such device file
  kDeviceBusy,        // another process holds the device
  kPermissionDenied,  // the user may not open the device
  kNotATerminal,      // the path is not a serial device or pty
  kNoCanSupport,      // the kernel has no SocketCAN
  kNoSuchInterface,   // no network interface of that name, or not a CAN one
  kInterfaceDown,     // the CAN interface exists but is not up
  kWrongMedium,       // byte I/O on a frame link or the reverse
  kInvalidFrame,      // a CAN frame the protocol cannot have: id past 11 bits, over 8 bytes
  kPeerClosed,        // the other end went away
  kTimeout,           // a bounded write did not complete in time
  kIo,                // any other operating-system failure
};

struct Error {
  ErrorCode code;
  std::string message;  // what, where and what to do, ready to show to a user
};

// A value or an error, for any error type: the bench's trace code instantiates it with its own
// Error (bench/trace/include/hil/bench/trace/result.hpp), so one template serves both layers.
template <typename T, typename E>
class [[nodiscard]] BasicResult {
 public:
  BasicResult(T value) : state_(std::move(value)) {}  // NOLINT: implicit like std::expected
  BasicResult(E error) : state_(std::move(error)) {}  // NOLINT

  [[nodiscard]] bool ok() const noexcept { return std::holds_alternative<T>(state_); }
  explicit operator bool() const noexcept { return ok(); }

  [[nodiscard]] T& value() & { return std::get<T>(state_); }
  [[nodiscard]] const T& value() const& { return std::get<T>(state_); }
  [[nodiscard]] T&& value() && { return std::get<T>(std::move(state_)); }
  [[nodiscard]] const E& error() const { return std::get<E>(state_); }

  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

 private:
  std::variant<T, E> state_;
};

template <typename T>
using Result = BasicResult<T, Error>;

// Success without a value.
struct Done {};
using Status = Result<Done>;

}  // namespace hil::transport
