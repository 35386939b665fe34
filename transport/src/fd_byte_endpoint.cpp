#include "fd_byte_endpoint.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

#include "fd_wait.hpp"

namespace hil::transport::detail {
namespace {

Error peer_closed(const std::string& description) {
  return Error{ErrorCode::kPeerClosed,
               description + ": the other end closed the link (device unplugged or server exited)"};
}

}  // namespace

FdByteEndpoint::FdByteEndpoint(UniqueFd fd, std::string description, UniqueFd keep_open)
    : fd_(std::move(fd)), description_(std::move(description)), keep_open_(std::move(keep_open)) {}

Result<bool> FdByteEndpoint::wait_readable(std::chrono::microseconds timeout) {
  return wait_fd(fd_.get(), POLLIN, timeout, description_);
}

Result<std::size_t> FdByteEndpoint::read_bytes(std::span<std::uint8_t> out) {
  if (out.empty()) return std::size_t{0};
  for (;;) {
    const ssize_t got = ::read(fd_.get(), out.data(), out.size());
    if (got > 0) return static_cast<std::size_t>(got);
    if (got == 0) return peer_closed(description_);
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return std::size_t{0};
    // Linux reports a hung-up pty or an unplugged USB serial device as EIO.
    if (errno == EIO) return peer_closed(description_);
    return os_error(description_ + ": read", errno);
  }
}

Result<std::size_t> FdByteEndpoint::write_some(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return std::size_t{0};
  for (;;) {
    const ssize_t sent = ::write(fd_.get(), bytes.data(), bytes.size());
    if (sent >= 0) return static_cast<std::size_t>(sent);
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return std::size_t{0};
    if (errno == EIO) return peer_closed(description_);
    return os_error(description_ + ": write", errno);
  }
}

Status FdByteEndpoint::write_bytes(std::span<const std::uint8_t> bytes,
                                   std::chrono::milliseconds timeout) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  while (!bytes.empty()) {
    const Result<std::size_t> sent = write_some(bytes);
    if (!sent) return sent.error();
    if (*sent > 0) {
      bytes = bytes.subspan(*sent);
      continue;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    auto writable =
        wait_fd(fd_.get(), POLLOUT, std::max(left, std::chrono::milliseconds{0}), description_);
    if (!writable) return writable.error();
    if (!*writable) {
      return Error{ErrorCode::kTimeout, description_ + ": " + std::to_string(bytes.size()) +
                                            " bytes still unsent after " +
                                            std::to_string(timeout.count()) +
                                            " ms; the other end is not reading (flow stalled)"};
    }
  }
  return Done{};
}

}  // namespace hil::transport::detail
