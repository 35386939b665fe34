#pragma once
// Runs the hilbench executable as a user does, for the CLI tests of every bench command.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace hil::bench::test {

struct CliRun {
  int exit_code = -1;
  std::string output;  // what the redirection kept: stdout and stderr, or stdout alone
};

// `redirect` is the shell redirection of stderr: "2>&1" keeps both streams, "2>/dev/null" keeps
// stdout alone (the commands print progress on stderr).
inline CliRun run_hilbench(const std::string& arguments, const std::string& redirect = "2>&1") {
  const std::string command = std::string(HILBENCH_EXE) + " " + arguments + " " + redirect;
  CliRun run;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    ADD_FAILURE() << "cannot run " << command;
    return run;
  }
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), static_cast<int>(buffer.size()), pipe) != nullptr) {
    run.output += buffer.data();
  }
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace hil::bench::test
