#pragma once
// A run's wire traffic as a pcapng capture for Wireshark and tshark (docs/trace-format.md,
// "Packet captures"; docs/wireshark.md), taken at the host, timestamps in the run's time. It is
// written beside a trace directory's files as wire.pcapng, or anywhere by --pcap FILE, but it is
// not a data file of the trace: the wire log holds the same events, so the manifest does not
// list it and the trace hash does not cover it.
#include <filesystem>
#include <string>
#include <string_view>

#include "hil/bench/trace/result.hpp"
#include "hil/bench/trace/trace.hpp"
#include "hil/bench/trace/trace_files.hpp"

namespace hil::bench::trace {

inline constexpr std::string_view kWireCaptureFileName = "wire.pcapng";

[[nodiscard]] std::string render_wire_pcapng(const Trace& trace);
[[nodiscard]] Status write_wire_pcapng(const std::filesystem::path& file, const Trace& trace);
// What `--trace DIR` writes: write_trace_directory, then wire.pcapng beside the data files.
// Returns the trace hash.
[[nodiscard]] Result<std::uint64_t> write_trace_directory_with_capture(const std::filesystem::path& directory,
                                                                       const Trace& trace,
                                                                       const CandumpCodec& candump);

}  // namespace hil::bench::trace
