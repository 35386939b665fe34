#pragma once
// Reads a candump -L log back into wire events: the bench's own wire.candump.log or a log that
// can-utils' `candump -L` wrote on the robot's bus. candump lines carry no direction; the
// identifier does (protocol/SPEC.md "CAN mapping": identifier = message id << 4 | node id, and
// every message id of the table has one direction), so the direction is recovered from it.
//
// The log is read by the one candump -L reader (hil/protocol/candump.hpp, read_candump_log);
// this is the CandumpCodec::parse the trace files need for CAN links.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "hil/bench/trace/result.hpp"
#include "hil/bench/trace/trace.hpp"

namespace hil::bench::trace {

// The direction of a protocol frame with this 11-bit identifier, whatever its node id;
// nothing when its message id is not in the protocol's table.
[[nodiscard]] std::optional<WireDirection> can_frame_direction(std::uint16_t can_id);

// One event per frame line, in file order; blank lines are skipped. An event's time_us is the
// line's timestamp as written: microseconds since the run's start in the bench's own logs,
// since the Unix epoch in candump's. The interface name is not kept (the trace header names
// the link). Errors name `source_name:line`: a line that is not candump -L, or a frame whose
// message id the protocol does not define (not this robot's traffic).
[[nodiscard]] Result<std::vector<WireEvent>> parse_candump_wire_log(std::string_view text,
                                                                    std::string_view source_name);

}  // namespace hil::bench::trace
