#pragma once
// The candump -L writer and reader the trace files need for CAN links: the writer adapts
// transport's codec, the reader is trace's parse_candump_wire_log (which recovers each frame's
// direction from its identifier).
#include "hil/bench/trace/trace_files.hpp"

namespace hil::bench::trace {

[[nodiscard]] trace::CandumpCodec candump_codec();

}  // namespace hil::bench::trace
