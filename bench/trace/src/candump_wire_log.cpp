#include "hil/bench/trace/candump_wire_log.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "hil/protocol/can.hpp"
#include "hil/protocol/candump.hpp"
#include "hil/protocol/descriptor.hpp"
#include "text_lines.hpp"

namespace hil::bench::trace {
namespace {

std::string hex3(std::uint16_t id) {
  char text[8];
  std::snprintf(text, sizeof text, "%03X", static_cast<unsigned>(id));
  return text;
}

std::string undefined_message(std::uint16_t can_id) {
  char message[8];
  std::snprintf(message, sizeof message, "0x%02X", static_cast<unsigned>(can_id >> protocol::kCanNodeBits));
  return "CAN id " + hex3(can_id) + " carries message id " + message +
         ", which protocol/SPEC.md does not define, so its direction is unknown: this is not the "
         "robot's protocol traffic";
}

}  // namespace

std::optional<WireDirection> can_frame_direction(std::uint16_t can_id) {
  if (can_id > protocol::kCanMaxStandardId) return std::nullopt;
  const protocol::MessageDescriptor* message =
      protocol::find_message(static_cast<std::uint8_t>(can_id >> protocol::kCanNodeBits));
  if (message == nullptr) return std::nullopt;
  return message->direction == protocol::Direction::HostToFirmware
             ? WireDirection::kHostToFirmware
             : WireDirection::kFirmwareToHost;
}

Result<std::vector<WireEvent>> parse_candump_wire_log(std::string_view text,
                                                      std::string_view source_name) {
  const auto lines = protocol::text::read_candump_log(text, source_name);
  if (!lines.ok()) return Error{ErrorCode::kBadFile, lines.error()};
  std::vector<WireEvent> events;
  events.reserve(lines.value().size());
  for (const protocol::text::CandumpLogLine& line : lines.value()) {
    const protocol::CanFrame& frame = line.record.frame;
    const auto direction = can_frame_direction(frame.id);
    if (!direction) {
      return bad_line(source_name, line.line_number, undefined_message(frame.id),
                      "record only the robot's frames or remove the line");
    }
    CanFrameRecord payload;
    payload.id = frame.id;
    payload.len = frame.len;
    std::copy(frame.data, frame.data + protocol::kCanMaxDataBytes, payload.data.begin());
    events.push_back(WireEvent{static_cast<std::uint64_t>(line.record.timestamp.count()), *direction, payload});
  }
  return events;
}

}  // namespace hil::bench::trace
