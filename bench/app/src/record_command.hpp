#pragma once
// `hilbench record SCENARIO --out DIR [--seed N] [--force] [--allow-failing]`: runs a scenario
// in process and writes it as a fixture recording (docs/trace-format.md, "Fixture recordings").
#include <CLI/CLI.hpp>

namespace hil::bench::app {

void add_record_command(CLI::App& app, int& exit_code);

}  // namespace hil::bench::app
