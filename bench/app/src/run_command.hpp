#pragma once
// `hilbench run [PATH...] [--link SPEC] [--seed N] [--seeds N] [--shard K/N] [-j N]
//  [--junit F] [--report DIR] [--trace DIR]`: runs scenario files and directories of them.
#include <CLI/CLI.hpp>

namespace hil::bench::app {

void add_run_command(CLI::App& app, int& exit_code);

}  // namespace hil::bench::app
