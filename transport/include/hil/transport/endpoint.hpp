#pragma once
// One end of a link to a firmware endpoint: either a byte stream (serial, pty, in-process bytes)
// or a carrier of CAN frames (SocketCAN, in-process frames). Every call returns within the
// timeout it is given, so the bench's 100 Hz control loop never stalls on the link. An endpoint
// belongs to one thread at a time.
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "hil/protocol/can_frame.hpp"
#include "hil/transport/result.hpp"

namespace hil::transport {

enum class Medium { kByteStream, kCanFrames };

class Endpoint {
 public:
  Endpoint() = default;
  Endpoint(const Endpoint&) = delete;
  Endpoint& operator=(const Endpoint&) = delete;
  virtual ~Endpoint() = default;

  [[nodiscard]] virtual Medium medium() const noexcept = 0;
  // What this end is connected to, as a link spec ("serial:/dev/ttyACM0@115200"), for messages.
  [[nodiscard]] virtual const std::string& description() const noexcept = 0;

  // Waits at most `timeout` (zero: just looks) until a read would return data; true if it would.
  // Microseconds, so a real-time loop can wait to its deadline (milliseconds convert to it).
  virtual Result<bool> wait_readable(std::chrono::microseconds timeout) = 0;

  // Byte-stream links. Reads never wait: they return what has arrived, 0 bytes if nothing has.
  // Writes send all of `bytes` within `timeout` or fail with kTimeout.
  virtual Result<std::size_t> read_bytes(std::span<std::uint8_t> out);
  virtual Status write_bytes(std::span<const std::uint8_t> bytes,
                             std::chrono::milliseconds timeout);
  // Takes what the link accepts now, without waiting, and says how many bytes that was, so a
  // writer that must not stall can keep the rest instead of cutting a frame. The default suits
  // links whose writes never wait (in memory): all of `bytes` or an error.
  virtual Result<std::size_t> write_some(std::span<const std::uint8_t> bytes);

  // CAN-frame links. Reads never wait: no value when no frame has arrived.
  virtual Result<std::optional<protocol::CanFrame>> read_frame();
  virtual Status write_frame(const protocol::CanFrame& frame, std::chrono::milliseconds timeout);
};

}  // namespace hil::transport
