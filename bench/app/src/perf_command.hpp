#pragma once
// `hilbench perf [--json] [--quick] [--reference DIR] [--suite DIR] [-j N] [--hilemu PATH]
//  [--can IFACE]`: the performance figures of issue 7 (docs/perf.md), each with its threshold.
#include <CLI/CLI.hpp>

namespace hil::bench::app {

void add_perf_command(CLI::App& app, int& exit_code);

}  // namespace hil::bench::app
