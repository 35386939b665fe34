#pragma once
// A flag an earlier version took under another name stays known, hidden from --help, so that a
// user's old command line is refused with the new name instead of "unknown option" (or, worse,
// read as something else). docs/command-line.md lists every retired flag.
#include <CLI/CLI.hpp>
#include <string>

namespace hil::cli {

struct RetiredFlag {
  std::string old_name;  // e.g. "--robot"
  std::string new_name;  // e.g. "--plant"
  std::string meaning;   // what the new flag takes, e.g. "the emulator's plant file"
};

// Adds the hidden `old_name` to `app`: given, with or without a value, parsing stops with a
// CLI::ParseError (exit code 2) whose text names the new flag, e.g.
// "--robot is now --plant (the emulator's plant file)".
void retire_flag(CLI::App& app, const RetiredFlag& flag);

}  // namespace hil::cli
