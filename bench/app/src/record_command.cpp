// `hilbench record`: runs one scenario in process (its `compare` key is not evaluated: the run
// is what a new recording will hold) and writes the trace directory plus recording.json with the
// scenario, seed, bench version and commit and the command that regenerates it. It refuses to
// replace an existing recording without --force, and to record a run whose verdict failed
// without --allow-failing: a golden recording of a failing run makes later runs pass exactly
// while they keep failing the same way. Exit 0 recorded, 1 the run failed (nothing written),
// 2 usage, configuration or file errors.
#include "record_command.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "command.hpp"
#include "hil/cli/shared_options.hpp"
#include "hil/bench/trace/candump_codec.hpp"
#include "hil/bench/scenario/runner.hpp"
#include "hil/bench/scenario/scenario_file.hpp"
#include "hil/bench/scenario/suite.hpp"
#include "hil/bench/trace/fixture_recording.hpp"
#include "hil/bench/trace/trace_hash.hpp"
#include "hil/bench/trace/wire_pcapng.hpp"

#ifndef HIL_BENCH_VERSION
#error "bench/CMakeLists.txt defines HIL_BENCH_VERSION for this file"
#endif
#ifndef HIL_BENCH_COMMIT
#error "bench/CMakeLists.txt defines HIL_BENCH_COMMIT for this file"
#endif

namespace hil::bench::app {
namespace {

namespace sc = hil::bench::scenario;

struct RecordOptions {
  std::string scenario;
  std::string out;
  std::optional<std::uint64_t> seed;
  bool force = false;
  bool allow_failing = false;
  std::string pcap;
};

int fail(const std::string& what, int code) {
  std::fprintf(stderr, "hilbench record: %s\n", what.c_str());
  return code;
}

std::string regenerate_command(const RecordOptions& options, std::uint64_t seed) {
  return "hilbench record " + options.scenario + " --out " + options.out + " --seed " +
         std::to_string(seed) + " --force" + (options.allow_failing ? " --allow-failing" : "");
}

trace::RecordingProvenance provenance_of(const RecordOptions& options, const sc::Scenario& scenario,
                                         std::uint64_t seed) {
  namespace fs = std::filesystem;
  trace::RecordingProvenance out;
  out.scenario = scenario.name;
  out.scenario_file = fs::absolute(options.scenario)
                          .lexically_normal()
                          .lexically_relative(fs::absolute(options.out).lexically_normal())
                          .generic_string();
  out.seed = seed;
  out.bench_version = HIL_BENCH_VERSION;
  out.bench_commit = HIL_BENCH_COMMIT;
  out.command = regenerate_command(options, seed);
  return out;
}

int record(const RecordOptions& options) {
  const sc::SuiteListing listing = sc::discover_scenarios({options.scenario});
  if (!listing.error.empty()) return fail(listing.error, kExitBadInput);
  if (listing.entries.size() != 1) {
    return fail(options.scenario + " holds " + std::to_string(listing.entries.size()) +
                    " scenarios; record one scenario file at a time",
                kExitBadInput);
  }
  std::optional<sc::Scenario> scenario;
  try {
    scenario = sc::load_scenario_file(listing.entries[0].path, listing.entries[0].name).scenario;
  } catch (const sc::ScenarioFileError& e) {
    return fail(e.what(), kExitBadInput);
  }
  scenario->expect.compare.reset();
  sc::RunOptions run_options;
  run_options.seed = options.seed;
  run_options.link = transport::InprocLink{};  // a golden recording must be reproducible bit for bit
  sc::RunResult result = sc::run_scenario(*scenario, run_options);
  if (!result.ok()) return fail(result.error().message, kExitBadInput);
  const trace::Trace& trace = result.trace();
  if (!trace.verdict.passed && !options.allow_failing) {
    for (const std::string& failure : trace.verdict.failures) {
      std::fprintf(stderr, "  %s\n", failure.c_str());
    }
    return fail("the run of " + scenario->name +
                    " failed (above), so nothing was recorded: a "
                    "golden recording of a failing run hides the failure; fix the scenario or "
                    "the bench, or pass --allow-failing if the failure is what the recording "
                    "must capture",
                kExitFailures);
  }
  const std::uint64_t seed = trace.header.seed;
  auto written =
      trace::write_fixture_recording(options.out, trace, trace::candump_codec(),
                                     provenance_of(options, *scenario, seed), options.force);
  if (!written.ok()) return fail(written.error().message, kExitBadInput);
  if (!options.pcap.empty()) {
    if (auto captured = trace::write_wire_pcapng(options.pcap, trace); !captured.ok()) {
      return fail(captured.error().message, kExitBadInput);
    }
  }
  std::printf("recorded %s (seed %llu, %s) into %s: %zu samples, %zu wire events, trace hash %s\n",
              scenario->name.c_str(), static_cast<unsigned long long>(seed),
              trace.verdict.passed ? "passed" : "FAILED, recorded with --allow-failing",
              options.out.c_str(), trace.samples.size(), trace.wire_events.size(),
              trace::format_hash(written.value()).c_str());
  return kExitOk;
}

}  // namespace

void add_record_command(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<RecordOptions>();
  CLI::App* record_app = app.add_subcommand(
      "record",
      "Run one scenario in process and write it as a fixture recording (trace files and "
      "recording.json with the regenerating command; docs/trace-format.md). The scenario's "
      "compare key is not evaluated. Exit 0 recorded, 1 the run failed and nothing was "
      "written, 2 usage, configuration or file errors (including a non-empty --out without "
      "--force)");
  record_app->add_option("scenario", options->scenario, "The scenario file to run")->required();
  record_app->add_option("--out", options->out, "Directory to write the recording into")
      ->type_name("DIR")
      ->required();
  hil::cli::add_seed_option(*record_app, options->seed, "default: the scenario's own");
  record_app->add_flag("--force", options->force,
                       "Replace the recording files in a non-empty --out directory");
  record_app->add_flag("--allow-failing", options->allow_failing,
                       "Record even when the run's verdict failed (the recording then holds "
                       "the failure)");
  record_app->add_option("--pcap", options->pcap,
                         "Also write the run's wire traffic, both directions, to this pcapng "
                         "file (not part of the recording; docs/wireshark.md)")
      ->type_name("FILE");
  record_app->callback([options, &exit_code] { exit_code = record(*options); });
}

}  // namespace hil::bench::app
