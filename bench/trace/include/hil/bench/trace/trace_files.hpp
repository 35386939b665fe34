#pragma once
// A trace directory: run.json, samples.csv, the wire log (wire.log for serial links,
// wire.candump.log for CAN links) and manifest.json, which lists the other files with their sizes
// and FNV-1a hashes and the trace hash over all of them. A fixture recording is such a directory.
//
// The CAN wire log is the candump -L format, whose one codec is hil/protocol/candump.hpp. The
// trace writer takes it as a CandumpCodec, so these files stay testable without it;
// candump_codec.hpp adapts the codec to it (reading through candump_wire_log.hpp).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "hil/bench/trace/result.hpp"
#include "hil/bench/trace/trace.hpp"

namespace hil::bench::trace {

inline constexpr std::string_view kRunFileName = "run.json";
inline constexpr std::string_view kSamplesFileName = "samples.csv";
inline constexpr std::string_view kSerialWireFileName = "wire.log";
inline constexpr std::string_view kCanWireFileName = "wire.candump.log";
inline constexpr std::string_view kManifestFileName = "manifest.json";

struct CandumpCodec {
  // All events carry CanFrameRecord payloads; the text must be identical for identical events.
  std::function<std::string(const TraceHeader&, const std::vector<WireEvent>&)> render;
  std::function<Result<std::vector<WireEvent>>(std::string_view text, std::string_view source_name)>
      parse;
};

struct TraceFile {
  std::string name;
  std::string bytes;
  friend bool operator==(const TraceFile&, const TraceFile&) = default;
};

// The data files in manifest order (run.json, samples.csv, the wire log).
[[nodiscard]] Result<std::vector<TraceFile>> render_data_files(const Trace& trace,
                                                               const CandumpCodec& candump);

// Over each data file in order: its name, a NUL, its size in decimal, a NUL, its bytes.
[[nodiscard]] std::uint64_t trace_hash(const std::vector<TraceFile>& data_files);
[[nodiscard]] Result<std::uint64_t> trace_hash(const Trace& trace, const CandumpCodec& candump);

[[nodiscard]] std::string render_manifest(const std::vector<TraceFile>& data_files);

// Creates `directory` if needed and writes the data files, then manifest.json last, so a
// directory with a manifest is complete. Returns the trace hash.
[[nodiscard]] Result<std::uint64_t> write_trace_directory(const std::filesystem::path& directory,
                                                          const Trace& trace,
                                                          const CandumpCodec& candump);

// Reads a trace directory back, checking each file against the manifest's size and hash so an
// edited or truncated recording is reported rather than compared.
[[nodiscard]] Result<Trace> read_trace_directory(const std::filesystem::path& directory,
                                                 const CandumpCodec& candump);

// The trace hash a directory's manifest records.
[[nodiscard]] Result<std::uint64_t> read_trace_hash(const std::filesystem::path& directory);

}  // namespace hil::bench::trace
