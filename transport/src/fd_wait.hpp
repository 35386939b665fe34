#pragma once
// Bounded waits on a descriptor: the one place the transports block, always with a deadline.
#include <chrono>
#include <string>

#include "hil/transport/result.hpp"

namespace hil::transport::detail {

// True when `fd` reports `events` (or a hangup/error, which the next I/O call reports) within
// `timeout`; false when the time ran out. Signals do not extend the wait.
Result<bool> wait_fd(int fd, short events, std::chrono::microseconds timeout,
                     const std::string& what);

// "what: strerror" for operating-system failures nothing more specific explains.
Error os_error(const std::string& what, int error_number);

}  // namespace hil::transport::detail
