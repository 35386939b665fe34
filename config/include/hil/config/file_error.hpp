#pragma once
// The one error of every file hilbench reads as YAML (robot, plant, map and scenario files):
// its message starts with where (`file:line:column`, or `file` when no line applies), says what
// is wrong and what to write instead. A scenario that names a robot, plant or map file reports
// that file's error after its own location, so one type serves them all.
#include <stdexcept>

namespace hil::config {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace hil::config
