#pragma once
// Runs the hilbench executable (HILBENCH_EXE) or another command line through the shell as a
// user would, collecting its exit code and its stdout and stderr together.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hil::bench::test {

struct CommandRun {
  int exit_code = -1;  // -1 when it did not exit normally
  std::string output;
};

inline CommandRun run_command(const std::string& command_line) {
  CommandRun run;
  FILE* pipe = ::popen((command_line + " 2>&1").c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "cannot run " << command_line;
    return run;
  }
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
    run.output += buffer.data();
  }
  const int status = ::pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline CommandRun hilbench(const std::string& arguments) {
  return run_command(std::string(HILBENCH_EXE) + " " + arguments);
}

inline std::string plant_file(const char* name = "mecanum") {
  return std::string(HIL_SOURCE_DIR) + "/fixtures/plants/" + name + ".yaml";
}

}  // namespace hil::bench::test
