#include "hil/bench/trace/trace_files.hpp"

#include <array>
#include <cstddef>
#include <nlohmann/json.hpp>

#include "hil/bench/trace/file_io.hpp"
#include "hil/bench/trace/samples_csv.hpp"
#include "hil/bench/trace/serial_wire_log.hpp"
#include "hil/bench/trace/trace_hash.hpp"
#include "hil/bench/trace/validate.hpp"
#include "run_json.hpp"

namespace hil::bench::trace {

namespace {

using Json = nlohmann::ordered_json;
constexpr int kIndent = 1;

std::string_view wire_file_name(WireMedium medium) {
  return medium == WireMedium::kSerial ? kSerialWireFileName : kCanWireFileName;
}

Result<std::string> render_wire_log(const Trace& trace, const CandumpCodec& candump) {
  if (trace.header.wire_medium == WireMedium::kSerial) {
    return render_serial_wire_log(trace.wire_events);
  }
  if (!candump.render) {
    return Error{ErrorCode::kMissingHook,
                 "the trace of a CAN link needs a candump -L writer: pass candump_codec() "
                 "(hil/bench/trace/candump_codec.hpp)"};
  }
  return candump.render(trace.header, trace.wire_events);
}

Result<std::vector<WireEvent>> parse_wire_log(const TraceHeader& header, std::string_view text,
                                              const std::string& source_name,
                                              const CandumpCodec& candump) {
  if (header.wire_medium == WireMedium::kSerial) {
    return parse_serial_wire_log(text, source_name);
  }
  if (!candump.parse) {
    return Error{ErrorCode::kMissingHook,
                 source_name + ": reading a CAN trace needs a candump -L reader: pass "
                               "candump_codec() (hil/bench/trace/candump_codec.hpp)"};
  }
  return candump.parse(text, source_name);
}

struct ManifestEntry {
  std::string name;
  std::size_t size = 0;
  std::string hash;
};

struct Manifest {
  std::vector<ManifestEntry> files;
  std::uint64_t trace_hash = 0;
};

Result<Manifest> parse_manifest(std::string_view text,
                                                  const std::string& source_name) {
  try {
    const Json json = Json::parse(text);
    if (json.at("format").get<std::string>() != "hilbench-trace" ||
        json.at("version").get<int>() != kTraceFormatVersion) {
      throw std::invalid_argument("not a hilbench-trace manifest of version " +
                                  std::to_string(kTraceFormatVersion));
    }
    Manifest manifest;
    for (const Json& file : json.at("files")) {
      manifest.files.push_back({file.at("name").get<std::string>(),
                                file.at("bytes").get<std::size_t>(),
                                file.at("fnv1a64").get<std::string>()});
    }
    const auto hash = parse_hash(json.at("trace_hash").get<std::string>());
    if (!hash) {
      throw std::invalid_argument("trace_hash is not 0x and 16 hex digits");
    }
    manifest.trace_hash = *hash;
    return manifest;
  } catch (const std::exception& error) {
    return Error{ErrorCode::kBadFile, source_name + ": " + error.what() +
                                          "; manifest.json is written by hilbench, re-record "
                                          "the trace rather than editing it"};
  }
}

Result<std::string> read_checked(const std::filesystem::path& directory,
                                 const ManifestEntry& entry) {
  const std::filesystem::path path = directory / entry.name;
  auto bytes = read_whole_file(path);
  if (!bytes) {
    return bytes;
  }
  if (bytes->size() != entry.size || format_hash(fnv1a64(*bytes)) != entry.hash) {
    return Error{ErrorCode::kBadFile,
                 path.string() + ": size or hash differs from manifest.json (" +
                     std::to_string(bytes->size()) + " bytes, " + format_hash(fnv1a64(*bytes)) +
                     "; manifest says " + std::to_string(entry.size) + " bytes, " + entry.hash +
                     "); the recording was edited or truncated, regenerate it with the command "
                     "in its README"};
  }
  return bytes;
}

}  // namespace

Result<std::vector<TraceFile>> render_data_files(const Trace& trace, const CandumpCodec& candump) {
  if (auto valid = validate_trace(trace); !valid) {
    return valid.error();
  }
  auto wire_log = render_wire_log(trace, candump);
  if (!wire_log) {
    return wire_log.error();
  }
  return std::vector<TraceFile>{
      {std::string(kRunFileName), render_run_json(trace)},
      {std::string(kSamplesFileName), render_samples_csv(trace.header, trace.samples)},
      {std::string(wire_file_name(trace.header.wire_medium)), std::move(*wire_log)}};
}

std::uint64_t trace_hash(const std::vector<TraceFile>& data_files) {
  std::uint64_t hash = kFnv1a64Offset;
  constexpr std::string_view kSeparator("\0", 1);
  for (const TraceFile& file : data_files) {
    hash = fnv1a64(file.name, hash);
    hash = fnv1a64(kSeparator, hash);
    hash = fnv1a64(std::to_string(file.bytes.size()), hash);
    hash = fnv1a64(kSeparator, hash);
    hash = fnv1a64(file.bytes, hash);
  }
  return hash;
}

Result<std::uint64_t> trace_hash(const Trace& trace, const CandumpCodec& candump) {
  auto files = render_data_files(trace, candump);
  if (!files) {
    return files.error();
  }
  return trace_hash(*files);
}

std::string render_manifest(const std::vector<TraceFile>& data_files) {
  Json files = Json::array();
  for (const TraceFile& file : data_files) {
    files.push_back({{"name", file.name},
                     {"bytes", file.bytes.size()},
                     {"fnv1a64", format_hash(fnv1a64(file.bytes))}});
  }
  const Json json = {{"format", "hilbench-trace"},
                     {"version", kTraceFormatVersion},
                     {"files", files},
                     {"trace_hash", format_hash(trace_hash(data_files))}};
  return json.dump(kIndent) + "\n";
}

Result<std::uint64_t> write_trace_directory(const std::filesystem::path& directory,
                                            const Trace& trace, const CandumpCodec& candump) {
  auto files = render_data_files(trace, candump);
  if (!files) {
    return files.error();
  }
  if (auto created = make_directories(directory); !created) {
    return created.error();
  }
  for (const TraceFile& file : *files) {
    if (auto written = write_whole_file(directory / file.name, file.bytes); !written) {
      return written.error();
    }
  }
  if (auto written = write_whole_file(directory / kManifestFileName, render_manifest(*files));
      !written) {
    return written.error();
  }
  return trace_hash(*files);
}

namespace {

Result<Manifest> read_manifest(const std::filesystem::path& manifest_path) {
  auto manifest_text = read_whole_file(manifest_path);
  if (!manifest_text) {
    return manifest_text.error();
  }
  return parse_manifest(*manifest_text, manifest_path.string());
}

}  // namespace

Result<Trace> read_trace_directory(const std::filesystem::path& directory,
                                   const CandumpCodec& candump) {
  const std::filesystem::path manifest_path = directory / kManifestFileName;
  auto manifest = read_manifest(manifest_path);
  if (!manifest) {
    return manifest.error();
  }
  const std::vector<ManifestEntry>& entries = manifest->files;
  if (entries.size() != 3 || entries[0].name != kRunFileName ||
      entries[1].name != kSamplesFileName) {
    return Error{ErrorCode::kBadFile, manifest_path.string() +
                                          ": expected run.json, samples.csv and a wire log; "
                                          "re-record the trace"};
  }
  std::array<std::string, 3> texts;
  for (std::size_t i = 0; i < texts.size(); ++i) {
    auto bytes = read_checked(directory, entries.at(i));
    if (!bytes) {
      return bytes.error();
    }
    texts.at(i) = std::move(*bytes);
  }
  auto trace = parse_run_json(texts[0], (directory / kRunFileName).string());
  if (!trace) {
    return trace;
  }
  const std::string wire_name(wire_file_name(trace->header.wire_medium));
  if (entries[2].name != wire_name) {
    return Error{ErrorCode::kBadFile, manifest_path.string() + ": a " +
                                          to_string(trace->header.wire_medium) +
                                          " trace's wire log is " + wire_name +
                                          "; re-record the trace"};
  }
  auto samples = parse_samples_csv(texts[1], trace->header, (directory / kSamplesFileName).string());
  if (!samples) {
    return samples.error();
  }
  trace->samples = std::move(*samples);
  auto events = parse_wire_log(trace->header, texts[2], (directory / wire_name).string(), candump);
  if (!events) {
    return events.error();
  }
  trace->wire_events = std::move(*events);
  return trace;
}

Result<std::uint64_t> read_trace_hash(const std::filesystem::path& directory) {
  auto manifest = read_manifest(directory / kManifestFileName);
  if (!manifest) {
    return manifest.error();
  }
  return manifest->trace_hash;
}

}  // namespace hil::bench::trace
