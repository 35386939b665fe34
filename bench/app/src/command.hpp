#pragma once
// How a subcommand joins the hilbench executable: it adds itself to the CLI11 app and, when it
// runs, stores its exit code in the shared slot. Exit codes: 0 ok, 1 the check found failures,
// 2 bad input (with a message that says what and what to do), 3 (`hilbench run`) no failure,
// but a run was inconclusive: the machine could not keep real time.
#include <CLI/CLI.hpp>

namespace hil::bench::app {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailures = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInconclusive = 3;

void add_frame_command(CLI::App& app, int& exit_code);
void add_conform_command(CLI::App& app, int& exit_code);

}  // namespace hil::bench::app
