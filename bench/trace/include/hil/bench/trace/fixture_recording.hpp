#pragma once
// A fixture recording: a trace directory (trace_files.hpp) written by `hilbench record`, plus
// recording.json saying where it came from and the command that regenerates it. recording.json
// is not part of the trace hash: it names the bench build, which changes while the trace stays
// bit-identical.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "hil/bench/trace/result.hpp"
#include "hil/bench/trace/trace.hpp"
#include "hil/bench/trace/trace_files.hpp"

namespace hil::bench::trace {

inline constexpr std::string_view kRecordingFileName = "recording.json";

struct RecordingProvenance {
  std::string scenario;       // the run's scenario name
  std::string scenario_file;  // relative to the recording directory
  std::uint64_t seed = 0;
  std::string bench_version;  // e.g. 0.1.0
  std::string bench_commit;   // the commit the bench was configured from; "" when unknown
  std::string command;        // regenerates the recording
  std::uint64_t trace_hash = 0;
  friend bool operator==(const RecordingProvenance&, const RecordingProvenance&) = default;
};

struct FixtureRecording {
  RecordingProvenance provenance;
  Trace trace;
};

// Writes the trace files and recording.json (with the trace hash filled in) into `directory`.
// Refuses (kIo) a directory that exists and is not empty unless `overwrite`; overwriting removes
// the files a recording consists of first, so a serial recording replacing a CAN one leaves no
// stale wire log. Returns the trace hash.
[[nodiscard]] Result<std::uint64_t> write_fixture_recording(const std::filesystem::path& directory,
                                                            const Trace& trace,
                                                            const CandumpCodec& candump,
                                                            RecordingProvenance provenance,
                                                            bool overwrite);

// Reads the trace (checked against its manifest) and recording.json, and checks that both name
// the same trace hash.
[[nodiscard]] Result<FixtureRecording> read_fixture_recording(
    const std::filesystem::path& directory, const CandumpCodec& candump);

[[nodiscard]] std::string render_recording_json(const RecordingProvenance& provenance);
[[nodiscard]] Result<RecordingProvenance> parse_recording_json(std::string_view text,
                                                               std::string_view source_name);

}  // namespace hil::bench::trace
