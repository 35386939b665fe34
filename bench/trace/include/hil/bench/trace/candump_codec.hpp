#pragma once
// The candump -L writer and reader the trace files need for CAN links, both on the one codec
// (hil/protocol/candump.hpp): the writer formats each event's line, the reader is
// parse_candump_wire_log (which recovers each frame's direction from its identifier).
#include "hil/bench/trace/trace_files.hpp"

namespace hil::bench::trace {

[[nodiscard]] trace::CandumpCodec candump_codec();

}  // namespace hil::bench::trace
