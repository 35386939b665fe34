#include "fd_wait.hpp"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

namespace hil::transport::detail {

Result<bool> wait_fd(int fd, short events, std::chrono::microseconds timeout,
                     const std::string& what) {
  using Clock = std::chrono::steady_clock;
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    // ppoll takes nanoseconds: poll's whole milliseconds overshot every deadline by up to 1 ms.
    const auto left = std::max(std::chrono::nanoseconds(deadline - Clock::now()), std::chrono::nanoseconds(0));
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(left);
    const timespec left_ts{static_cast<time_t>(seconds.count()), static_cast<long>((left - seconds).count())};
    pollfd entry{fd, events, 0};
    const int ready = ::ppoll(&entry, 1, &left_ts, nullptr);
    if (ready > 0) return true;
    if (ready == 0) return false;
    if (errno != EINTR) return os_error(what + ": poll", errno);
    if (Clock::now() >= deadline) return false;
  }
}

Error os_error(const std::string& what, int error_number) {
  return Error{ErrorCode::kIo, what + ": " + std::strerror(error_number)};
}

}  // namespace hil::transport::detail
