#pragma once
// The `--pty-link PATH` symlink to the pty slave: a stable name for clients whose configuration
// cannot follow /dev/pts numbering. It lives exactly as long as this object.
#include <string>

#include "hil/transport/result.hpp"

namespace hil::emulator::app {

class PtySymlink {
 public:
  // Replaces a stale symlink left by an earlier run; never replaces a file or directory.
  static transport::Result<PtySymlink> create(const std::string& link_path,
                                              const std::string& slave_path);

  PtySymlink(PtySymlink&& other) noexcept;
  PtySymlink& operator=(PtySymlink&&) = delete;
  PtySymlink(const PtySymlink&) = delete;
  PtySymlink& operator=(const PtySymlink&) = delete;
  ~PtySymlink();

 private:
  explicit PtySymlink(std::string link_path) : link_path_(std::move(link_path)) {}
  std::string link_path_;  // empty once moved from
};

}  // namespace hil::emulator::app
