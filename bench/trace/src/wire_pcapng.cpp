#include "hil/bench/trace/wire_pcapng.hpp"

#include <algorithm>
#include <chrono>
#include <sstream>

#include "hil/bench/trace/file_io.hpp"
#include "hil/transport/pcapng_writer.hpp"

namespace hil::bench::trace {
namespace {

protocol::Direction direction_of(WireDirection direction) {
  return direction == WireDirection::kHostToFirmware ? protocol::Direction::HostToFirmware
                                                     : protocol::Direction::FirmwareToHost;
}

}  // namespace

std::string render_wire_pcapng(const Trace& trace) {
  std::ostringstream out;
  {
    transport::PcapngWriter writer(out, transport::CaptureSide::kHost);
    for (const WireEvent& event : trace.wire_events) {
      const std::chrono::microseconds time(static_cast<std::int64_t>(event.time_us));
      if (const auto* chunk = std::get_if<SerialChunk>(&event.payload)) {
        writer.write_serial(time, direction_of(event.direction), chunk->bytes);
      } else {
        const auto& record = std::get<CanFrameRecord>(event.payload);
        protocol::CanFrame frame{record.id, record.len, {}};
        const std::size_t length = std::min<std::size_t>(record.len, protocol::kCanMaxDataBytes);
        std::copy_n(record.data.begin(), length, frame.data);
        writer.write_can(time, direction_of(event.direction), frame);
      }
    }
  }
  return out.str();
}

Status write_wire_pcapng(const std::filesystem::path& file, const Trace& trace) {
  return write_whole_file(file, render_wire_pcapng(trace));
}

Result<std::uint64_t> write_trace_directory_with_capture(const std::filesystem::path& directory,
                                                         const Trace& trace, const CandumpCodec& candump) {
  auto written = write_trace_directory(directory, trace, candump);
  if (!written.ok()) {
    return written;
  }
  if (auto captured = write_wire_pcapng(directory / kWireCaptureFileName, trace); !captured.ok()) {
    return captured.error();
  }
  return written;
}

}  // namespace hil::bench::trace
