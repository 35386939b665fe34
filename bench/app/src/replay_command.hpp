#pragma once
// `hilbench replay RECORDING [--plant FILE] [--seed N] [--band COLUMN=TOL]... [--trace DIR]`:
// feeds a fixture recording's host-to-firmware stream to the in-process emulator, without the
// control stack, and compares what the plant did with the recording.
#include <CLI/CLI.hpp>

namespace hil::bench::app {

void add_replay_command(CLI::App& app, int& exit_code);

}  // namespace hil::bench::app
