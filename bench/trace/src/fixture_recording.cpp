#include "hil/bench/trace/fixture_recording.hpp"

#include <nlohmann/json.hpp>
#include <system_error>

#include "hil/bench/trace/file_io.hpp"
#include "hil/bench/trace/trace_hash.hpp"

namespace hil::bench::trace {

namespace {

using Json = nlohmann::ordered_json;
constexpr int kIndent = 1;
constexpr const char* kFormat = "hilbench-recording";
constexpr int kVersion = 1;

Status refuse_if_occupied(const std::filesystem::path& directory, bool overwrite) {
  std::error_code error;
  const bool occupied =
      std::filesystem::exists(directory, error) && !std::filesystem::is_empty(directory, error);
  if (error) {
    return Error{ErrorCode::kIo, directory.string() + ": cannot be inspected: " + error.message()};
  }
  if (occupied && !overwrite) {
    return Error{ErrorCode::kIo, directory.string() +
                                     " already exists and is not empty; pass --force to replace "
                                     "the recording in it, or choose another --out"};
  }
  return Done{};
}

Status remove_recording_files(const std::filesystem::path& directory) {
  for (const std::string_view name : {kManifestFileName, kRunFileName, kSamplesFileName,
                                      kSerialWireFileName, kCanWireFileName, kRecordingFileName}) {
    std::error_code error;
    std::filesystem::remove(directory / name, error);
    if (error) {
      return Error{ErrorCode::kIo,
                   (directory / name).string() +
                       ": cannot be removed to overwrite the recording: " + error.message()};
    }
  }
  return Done{};
}

}  // namespace

std::string render_recording_json(const RecordingProvenance& provenance) {
  const Json json = {{"format", kFormat},
                     {"version", kVersion},
                     {"scenario", provenance.scenario},
                     {"scenario_file", provenance.scenario_file},
                     {"seed", provenance.seed},
                     {"bench_version", provenance.bench_version},
                     {"bench_commit", provenance.bench_commit},
                     {"regenerate", provenance.command},
                     {"trace_hash", format_hash(provenance.trace_hash)}};
  return json.dump(kIndent) + "\n";
}

Result<RecordingProvenance> parse_recording_json(std::string_view text,
                                                 std::string_view source_name) {
  try {
    const Json json = Json::parse(text);
    if (json.at("format").get<std::string>() != kFormat ||
        json.at("version").get<int>() != kVersion) {
      throw std::invalid_argument(std::string("not a ") + kFormat + " file of version " +
                                  std::to_string(kVersion));
    }
    RecordingProvenance out;
    out.scenario = json.at("scenario").get<std::string>();
    out.scenario_file = json.at("scenario_file").get<std::string>();
    out.seed = json.at("seed").get<std::uint64_t>();
    out.bench_version = json.at("bench_version").get<std::string>();
    out.bench_commit = json.at("bench_commit").get<std::string>();
    out.command = json.at("regenerate").get<std::string>();
    const auto hash = parse_hash(json.at("trace_hash").get<std::string>());
    if (!hash) throw std::invalid_argument("trace_hash is not 0x and 16 hex digits");
    out.trace_hash = *hash;
    return out;
  } catch (const std::exception& error) {
    return Error{ErrorCode::kBadFile, std::string(source_name) + ": " + error.what() +
                                          "; recording.json is written by hilbench record, "
                                          "regenerate the recording rather than editing it"};
  }
}

Result<std::uint64_t> write_fixture_recording(const std::filesystem::path& directory,
                                              const Trace& trace, const CandumpCodec& candump,
                                              RecordingProvenance provenance, bool overwrite) {
  if (auto free = refuse_if_occupied(directory, overwrite); !free) return free.error();
  if (auto removed = remove_recording_files(directory); !removed) return removed.error();
  auto hash = write_trace_directory(directory, trace, candump);
  if (!hash) return hash;
  provenance.trace_hash = *hash;
  if (auto written =
          write_whole_file(directory / kRecordingFileName, render_recording_json(provenance));
      !written) {
    return written.error();
  }
  return hash;
}

Result<FixtureRecording> read_fixture_recording(const std::filesystem::path& directory,
                                                const CandumpCodec& candump) {
  const std::filesystem::path path = directory / kRecordingFileName;
  auto text = read_whole_file(path);
  if (!text) return text.error();
  auto provenance = parse_recording_json(*text, path.string());
  if (!provenance) return provenance.error();
  auto trace = read_trace_directory(directory, candump);
  if (!trace) return trace.error();
  auto hash = read_trace_hash(directory);
  if (!hash) return hash.error();
  if (*hash != provenance->trace_hash) {
    return Error{ErrorCode::kBadFile,
                 path.string() + ": names trace hash " + format_hash(provenance->trace_hash) +
                     " but manifest.json has " + format_hash(*hash) +
                     "; the trace files were replaced without hilbench record, regenerate "
                     "the recording with: " +
                     provenance->command};
  }
  return FixtureRecording{std::move(*provenance), std::move(*trace)};
}

}  // namespace hil::bench::trace
