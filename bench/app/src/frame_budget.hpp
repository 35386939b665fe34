#pragma once
#include <CLI/CLI.hpp>

namespace hil::bench::app {

// `hilbench frame budget`: link utilisation of the table's budget rates.
void add_frame_budget_command(CLI::App& frame, int& exit_code);

}  // namespace hil::bench::app
