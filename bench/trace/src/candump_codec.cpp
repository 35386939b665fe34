#include "hil/bench/trace/candump_codec.hpp"

#include <algorithm>

#include "hil/bench/trace/candump_wire_log.hpp"
#include "hil/protocol/candump.hpp"

namespace hil::bench::trace {
namespace {

// "can:vcan0" names its interface; other links (in-process) log as can0.
std::string interface_of(const trace::TraceHeader& header) {
  constexpr std::string_view kPrefix = "can:";
  if (header.link_spec.rfind(kPrefix, 0) == 0) return header.link_spec.substr(kPrefix.size());
  return "can0";
}

}  // namespace

trace::CandumpCodec candump_codec() {
  trace::CandumpCodec codec;
  codec.render = [](const trace::TraceHeader& header, const std::vector<trace::WireEvent>& events) {
    std::string out;
    const std::string interface = interface_of(header);
    for (const trace::WireEvent& event : events) {
      const auto& frame = std::get<trace::CanFrameRecord>(event.payload);
      protocol::text::CandumpRecord record;
      record.timestamp = std::chrono::microseconds(event.time_us);
      record.interface = interface;
      record.frame.id = frame.id;
      record.frame.len = frame.len;
      std::copy(frame.data.begin(), frame.data.end(), record.frame.data);
      out += protocol::text::format_candump_line(record);
      out += '\n';
    }
    return out;
  };
  codec.parse = trace::parse_candump_wire_log;
  return codec;
}

}  // namespace hil::bench::trace
