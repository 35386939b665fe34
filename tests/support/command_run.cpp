#include "command_run.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace hil::test {

std::string shell_quoted(const std::string& word) {
  std::string quoted = "'";
  for (const char c : word) {
    quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  }
  return quoted + "'";
}

CommandRun run_command(const std::string& command_line) {
  CommandRun run;
  char errors_path[] = "/tmp/hil-command-stderr-XXXXXX";
  const int errors_fd = ::mkstemp(errors_path);
  if (errors_fd < 0) {
    run.errors = "cannot create a temporary file for the stderr of: " + command_line;
    return run;
  }
  ::close(errors_fd);
  FILE* pipe = ::popen(("{ " + command_line + "; } 2>" + errors_path).c_str(), "r");
  if (pipe != nullptr) {
    std::array<char, 4096> buffer{};
    std::size_t read = 0;
    while ((read = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) {
      run.output.append(buffer.data(), read);
    }
    const int status = ::pclose(pipe);
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  std::ifstream errors(errors_path);
  std::ostringstream text;
  text << errors.rdbuf();
  run.errors = pipe != nullptr ? text.str() : "cannot start: " + command_line;
  ::unlink(errors_path);
  return run;
}

}  // namespace hil::test
