#pragma once
// The error model of the trace and report code: runtime failures (a file that cannot be written,
// a recording that does not parse) are values the caller must look at. C++20 has no
// std::expected, and clang-14 used for the fuzz builds lacks it.
#include <string>

#include "hil/transport/result.hpp"

namespace hil::bench::trace {

enum class ErrorCode {
  kInconsistentTrace,  // a sample or event disagrees with the trace header
  kMissingHook,        // CAN wire events but no candump renderer was given
  kIo,                 // a file or directory could not be read or written
  kBadFile,            // a trace file that does not parse
  kBadComparison,      // a comparison spec naming unknown signals or negative tolerances
};

struct Error {
  ErrorCode code;
  std::string message;  // what, where and what to do, ready to show to a user
};

template <typename T>
using Result = transport::BasicResult<T, Error>;

using transport::Done;
using Status = Result<Done>;

}  // namespace hil::bench::trace
