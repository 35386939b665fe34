// `hilbench replay`: reads a fixture recording and the scenario its recording.json names, feeds
// the recorded host-to-firmware bytes (or CAN frames) to a fresh emulator at their recorded
// times (scenario/replay.hpp), prints the final ground-truth pose against the recording's and the
// largest deviation of every ground-truth and wheel-speed column, then checks the bands: those
// given with --band, else the scenario's `compare` bands on those columns. Exit 0 every band
// held, 1 a band was left, 2 usage, configuration or file errors.
#include "replay_command.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "hil/cli/shared_options.hpp"
#include "hil/bench/trace/candump_codec.hpp"
#include "hil/bench/scenario/scenario_file.hpp"
#include "hil/bench/trace/fixture_recording.hpp"
#include "hil/bench/trace/number_text.hpp"
#include "hil/bench/scenario/recording_check.hpp"
#include "hil/bench/scenario/replay.hpp"
#include "hil/bench/trace/sample_columns.hpp"
#include "hil/bench/trace/wire_pcapng.hpp"

namespace hil::bench::app {
namespace {

namespace sc = hil::bench::scenario;
namespace tr = hil::bench::trace;

struct ReplayArgs {
  std::string recording;
  std::string plant_file;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> bands;
  std::string trace_dir;
};

int fail(const std::string& what) {
  std::fprintf(stderr, "hilbench replay: %s\n", what.c_str());
  return kExitBadInput;
}

// "truth_x_m=0.001" into a band on a column the replay has; nothing and `error` otherwise.
std::optional<tr::SignalBand> parse_band(const std::string& text, const tr::TraceHeader& header,
                                         std::string& error) {
  const auto equals = text.find('=');
  const std::optional<double> tolerance =
      equals == std::string::npos ? std::nullopt : tr::parse_number(text.substr(equals + 1));
  if (!tolerance || !std::isfinite(*tolerance) || *tolerance < 0.0) {
    error = "--band '" + text +
            "' is not COLUMN=TOLERANCE with a tolerance >= 0 in the "
            "column's unit, e.g. --band truth_x_m=0.001";
    return std::nullopt;
  }
  const std::string column = text.substr(0, equals);
  std::string known;
  for (const tr::SampleColumn& candidate : tr::sample_columns(header)) {
    if (candidate.field != tr::SampleField::kTruthX &&
        candidate.field != tr::SampleField::kTruthY &&
        candidate.field != tr::SampleField::kTruthHeading &&
        candidate.field != tr::SampleField::kWheelSpeed) {
      continue;
    }
    if (candidate.name == column) return tr::SignalBand{column, *tolerance};
    known += (known.empty() ? "" : ", ") + candidate.name;
  }
  error = "--band '" + text + "': a replay has no column '" + column + "'; use one of " + known;
  return std::nullopt;
}

// The scenario's compare bands on the columns a replay produces.
tr::ComparisonSpec scenario_bands(const sc::Scenario& scenario, const tr::TraceHeader& header) {
  if (!scenario.expect.compare) return {};
  tr::ComparisonSpec spec = sc::comparison_spec(*scenario.expect.compare, header);
  std::erase_if(spec.bands, [&](const tr::SignalBand& band) {
    for (const tr::SampleColumn& column : tr::sample_columns(header)) {
      if (column.name == band.column) return false;
    }
    return true;
  });
  return spec;
}

void print_report(const tr::Trace& replay, const tr::Trace& recording, std::size_t commands) {
  const tr::PoseWorld& got = replay.samples.back().truth_world;
  const tr::PoseWorld& want = recording.samples.back().truth_world;
  std::printf("replayed %zu host-to-firmware chunks or frames of %s (seed %llu) over %s s\n",
              commands, recording.header.scenario.c_str(),
              static_cast<unsigned long long>(replay.header.seed),
              tr::format_time_s(replay.samples.back().time_us).c_str());
  std::printf(
      "final truth pose: x %s m, y %s m, heading %s rad; recording: x %s m, y %s m, "
      "heading %s rad; %s cm apart\n",
      tr::format_fixed(got.x_m, 4).c_str(), tr::format_fixed(got.y_m, 4).c_str(),
      tr::format_fixed(got.heading_rad, 4).c_str(), tr::format_fixed(want.x_m, 4).c_str(),
      tr::format_fixed(want.y_m, 4).c_str(), tr::format_fixed(want.heading_rad, 4).c_str(),
      tr::format_fixed(std::hypot(got.x_m - want.x_m, got.y_m - want.y_m) * 100.0, 2).c_str());
  std::printf("largest deviation from the recording, per column:\n");
  for (const sc::SignalDeviation& deviation : sc::replay_deviations(replay, recording)) {
    std::printf("  %-32s %-12s at t=%s s (%zu samples)\n", deviation.column.c_str(),
                tr::format_number(deviation.max_abs).c_str(),
                tr::format_time_s(deviation.at_us).c_str(), deviation.samples);
  }
}

int replay(const ReplayArgs& args) {
  auto recording = tr::read_fixture_recording(args.recording, tr::candump_codec());
  if (!recording.ok()) return fail(recording.error().message);
  const std::filesystem::path scenario_path =
      (std::filesystem::path(args.recording) / recording->provenance.scenario_file)
          .lexically_normal();
  std::optional<sc::Scenario> scenario;
  sc::ReplayOptions options;
  options.seed = args.seed;
  try {
    scenario =
        sc::load_scenario_file(scenario_path.string(), recording->provenance.scenario).scenario;
    if (!args.plant_file.empty()) {
      options.plant = emulator::load_plant_config(args.plant_file);
      options.plant_file = args.plant_file;
    }
  } catch (const std::exception& e) {
    return fail(std::string(e.what()) +
                (scenario ? "" : " (the scenario named by the recording's recording.json)"));
  }
  auto replayed = sc::replay_commands(*scenario, recording->trace, options);
  if (!replayed.ok()) return fail(replayed.error().message);

  tr::ComparisonSpec spec = scenario_bands(*scenario, replayed->header);
  if (!args.bands.empty()) {
    spec.bands.clear();
    for (const std::string& text : args.bands) {
      std::string error;
      const auto band = parse_band(text, replayed->header, error);
      if (!band) return fail(error);
      spec.bands.push_back(*band);
    }
  }
  if (spec.bands.empty()) {
    return fail(
        "no bands to check: the recording's scenario has no compare bands on ground "
        "truth or wheel speeds; give some, e.g. --band truth_x_m=0.001 --band "
        "truth_y_m=0.001");
  }
  std::size_t commands = 0;
  for (const tr::WireEvent& event : recording->trace.wire_events) {
    commands += event.direction == tr::WireDirection::kHostToFirmware ? 1U : 0U;
  }
  print_report(*replayed, recording->trace, commands);
  if (!args.trace_dir.empty()) {
    auto written = tr::write_trace_directory_with_capture(args.trace_dir, *replayed, tr::candump_codec());
    if (!written.ok()) return fail(written.error().message);
  }
  const std::vector<std::string> failures = sc::band_failures(*replayed, recording->trace, spec);
  for (const std::string& failure : failures) std::printf("FAIL %s\n", failure.c_str());
  std::printf("%zu bands checked, %zu left their band\n", spec.bands.size(), failures.size());
  return failures.empty() ? kExitOk : kExitFailures;
}

}  // namespace

void add_replay_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* replay_app = app.add_subcommand(
      "replay",
      "Feed a fixture recording's host-to-firmware stream to the in-process emulator at the "
      "recorded times, without the control stack, and compare the plant's ground truth and "
      "wheel speeds with the recording (docs/trace-format.md). Exit 0 every band held, 1 a "
      "band was left, 2 usage, configuration or file errors");
  replay_app
      ->add_option("recording", args->recording, "Recording directory written by hilbench record")
      ->required();
  hil::cli::add_plant_option(*replay_app, args->plant_file,
                             "replaces the scenario's (its wiring and map included)");
  hil::cli::add_seed_option(*replay_app, args->seed, "default: the recording's");
  replay_app->add_option("--band", args->bands,
                         "COLUMN=TOLERANCE on a truth_* or wheel_*_speed_rad_s column, in its "
                         "unit (repeatable); default: the scenario's compare bands on those")
      ->type_name("COLUMN=TOLERANCE");
  replay_app->add_option("--trace", args->trace_dir,
                         "Write the replay's trace files into this directory, with wire.pcapng "
                         "(docs/wireshark.md)")
      ->type_name("DIR");
  replay_app->callback([args, &exit_code] { exit_code = replay(*args); });
}

}  // namespace hil::bench::app
