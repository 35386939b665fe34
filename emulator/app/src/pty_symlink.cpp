#include "pty_symlink.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace hil::emulator::app {

transport::Result<PtySymlink> PtySymlink::create(const std::string& link_path,
                                                 const std::string& slave_path) {
  struct stat existing {};
  if (::lstat(link_path.c_str(), &existing) == 0 && S_ISLNK(existing.st_mode)) {
    ::unlink(link_path.c_str());
  }
  if (::symlink(slave_path.c_str(), link_path.c_str()) != 0) {
    return transport::Error{transport::ErrorCode::kIo,
                            "cannot create the --pty-link symlink " + link_path + " -> " +
                                slave_path + ": " + std::strerror(errno) +
                                "; choose a writable path that is not a file or directory"};
  }
  return PtySymlink(link_path);
}

PtySymlink::PtySymlink(PtySymlink&& other) noexcept
    : link_path_(std::exchange(other.link_path_, std::string())) {}

PtySymlink::~PtySymlink() {
  if (!link_path_.empty()) ::unlink(link_path_.c_str());
}

}  // namespace hil::emulator::app
