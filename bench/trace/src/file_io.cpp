#include "hil/bench/trace/file_io.hpp"

#include <cerrno>
#include <cstddef>
#include <cstring>
#include <fstream>
#include <system_error>

namespace hil::bench::trace {

Result<std::string> read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  std::string bytes;
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : -1;
  if (size >= 0) {
    bytes.resize(static_cast<std::size_t>(size));
    in.seekg(0);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  if (!in || size < 0) {
    return Error{ErrorCode::kIo, "cannot read " + path.string() + ": " + std::strerror(errno) +
                                     "; check that the file exists and is readable"};
  }
  return bytes;
}

Status write_whole_file(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) {
    return Error{ErrorCode::kIo, "cannot write " + path.string() + ": " + std::strerror(errno) +
                                     "; check the directory exists, is writable and has space"};
  }
  return Done{};
}

Status make_directories(const std::filesystem::path& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    return Error{ErrorCode::kIo, "cannot create directory " + directory.string() + ": " +
                                     error.message() + "; choose a writable location"};
  }
  return Done{};
}

}  // namespace hil::bench::trace
