#pragma once
// The options hilbench's subcommands and hilemu share, each with one name, one help text and one
// check wherever it appears (the vocabulary of docs/command-line.md): a robot file is the
// stack's, a plant file the emulator's.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

namespace hil::cli {

// `--seed N`: the seed of the emulated robot's sensor noise and motor spread (and, in a bench
// run, of the seeded faults). `when_absent` says what seed is used without the flag, e.g.
// "default: the scenario's".
CLI::Option* add_seed_option(CLI::App& app, std::optional<std::uint64_t>& seed,
                             const std::string& when_absent);
// The same with a fixed default, shown in --help.
CLI::Option* add_seed_option(CLI::App& app, std::uint64_t& seed);

// `--plant FILE`: a plant file (docs/plant-file.md), an existing file. `use` says what this
// command does with it.
CLI::Option* add_plant_option(CLI::App& app, std::string& plant_file, const std::string& use);

// `--hilemu FILE`: the hilemu executable a bench command spawns.
CLI::Option* add_hilemu_option(CLI::App& app, std::string& executable);

// `-j N`: how many runs go in parallel threads, 1 to kMaxJobs.
inline constexpr unsigned kMaxJobs = 256;
CLI::Option* add_jobs_option(CLI::App& app, unsigned& jobs, const std::string& what);

}  // namespace hil::cli
