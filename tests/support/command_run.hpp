#pragma once
// Runs a command line through the shell as a user would, keeping its stdout and stderr apart,
// so a test can parse the output of a tool that also talks on stderr (tshark does, as root).
#include <string>

namespace hil::test {

struct CommandRun {
  int exit_code = -1;  // -1 when it did not exit normally or could not start
  std::string output;  // stdout
  std::string errors;  // stderr
};

CommandRun run_command(const std::string& command_line);

// A path or argument as one shell word.
std::string shell_quoted(const std::string& word);

}  // namespace hil::test
