#pragma once
// wire.log, the timestamped log of a serial link: a comment line naming the format, then one line
// per chunk of bytes as the transport delivered it:
//   0.012500 H>F 7E 05 01 00 10 27 9A 3C
//   <t_s>    <direction: H>F host to firmware, F>H firmware to host> <bytes, hex, space separated>
// CAN links log in the candump -L format instead (see trace_files.hpp: CandumpCodec).
#include <string>
#include <string_view>
#include <vector>

#include "hil/bench/trace/result.hpp"
#include "hil/bench/trace/trace.hpp"

namespace hil::bench::trace {

inline constexpr std::string_view kSerialWireLogFirstLine =
    "# hilbench serial wire log v1: t_s direction(H>F host to firmware, F>H firmware to host) "
    "bytes(hex)";

// Every event must carry a SerialChunk (validate_trace).
[[nodiscard]] std::string render_serial_wire_log(const std::vector<WireEvent>& events);

// Lines starting with '#' and empty lines are skipped; errors name `source_name:line`.
[[nodiscard]] Result<std::vector<WireEvent>> parse_serial_wire_log(std::string_view text,
                                                                   std::string_view source_name);

}  // namespace hil::bench::trace
