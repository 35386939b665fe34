#include "hil/bench/trace/candump_wire_log.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "hil/protocol/can.hpp"
#include "hil/protocol/descriptor.hpp"
#include "hil/transport/candump_log.hpp"

namespace hil::bench::trace {
namespace {

std::string hex3(std::uint16_t id) {
  char text[8];
  std::snprintf(text, sizeof text, "%03X", static_cast<unsigned>(id));
  return text;
}

Error bad_line(std::string_view source_name, std::size_t number, const std::string& why) {
  return Error{ErrorCode::kBadFile,
               std::string(source_name) + ":" + std::to_string(number) + ": " + why};
}

Result<WireEvent> wire_event(const transport::CandumpRecord& record) {
  const auto direction = can_frame_direction(record.frame.id);
  if (!direction) {
    const unsigned message_id = record.frame.id >> protocol::kCanNodeBits;
    char message[8];
    std::snprintf(message, sizeof message, "0x%02X", message_id);
    return Error{ErrorCode::kBadFile,
                 "CAN id " + hex3(record.frame.id) + " carries message id " + message +
                     ", which protocol/SPEC.md does not define, so its direction is unknown: "
                     "this is not the robot's protocol traffic; record only the robot's "
                     "frames or remove the line"};
  }
  CanFrameRecord frame;
  frame.id = record.frame.id;
  frame.len = record.frame.len;
  std::copy(record.frame.data, record.frame.data + protocol::kCanMaxDataBytes, frame.data.begin());
  return WireEvent{static_cast<std::uint64_t>(record.timestamp_since_epoch.count()), *direction,
                   frame};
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
  std::vector<WireEvent> events;
  std::size_t number = 0;
  while (!text.empty()) {
    ++number;
    const auto end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;
    auto record = transport::parse_candump_line(line);
    if (!record) return bad_line(source_name, number, record.error().message);
    auto event = wire_event(*record);
    if (!event) return bad_line(source_name, number, event.error().message);
    events.push_back(std::move(event).value());
  }
  return events;
}

}  // namespace hil::bench::trace
