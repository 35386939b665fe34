#pragma once
// The can-utils log format, the one way CAN frames are written as text here: the bench's CAN
// wire logs (wire.candump.log), recordings, golden vectors, `hilbench frame`, and the logs that
// can-utils' `candump -L` writes and `canplayer -I` replays.
//
// A log is one frame per line:
//
//   (1436509052.249713) vcan0 123#DEADBEEF
//   (0.010000) can0 161#001C0000
//   (5.000001) vcan0 7FF#
//
//   line       = "(" seconds "." micros ")" SP interface SP frame [SP direction]
//   seconds    = 1*DIGIT             time as the writer's clock counts it: since the Unix epoch
//                                    in candump's logs, since the start of the run in the bench's
//   micros     = 6DIGIT              always six digits, as candump writes them
//   interface  = 1*VCHAR             the interface the frame was seen on (vcan0, can0)
//   frame      = id "#" *8(HEXDIG HEXDIG)     cansend's form; also accepted on its own
//   id         = 3HEXDIG             an 11-bit identifier, 000 to 7FF
//   direction  = "R" / "T"           received or transmitted, written by newer can-utils; read
//                                    and dropped (the protocol's identifiers carry direction)
//
// Fields are separated by spaces or tabs; a line may end in CR LF; a log's blank lines are
// skipped. Hex digits are read in either case and written upper case (`%03X`, `%02X`), so a line
// the writer produced reads back to the same record and the same text.
//
// Only what the protocol puts on a bus is accepted, and the rest is an error rather than dropped:
// a 29-bit extended identifier (8 hex digits), a remote frame (`123#R`), a CAN FD frame
// (`123##1DEAD`), more than 8 data bytes. Errors say what is wrong with which part of the line.
#include <chrono>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "hil/protocol/can_frame.hpp"
#include "hil/protocol/text.hpp"

namespace hil::protocol::text {

struct CandumpRecord {
  std::chrono::microseconds timestamp{0};  // the line's time as written (see `seconds` above)
  std::string interface;
  CanFrame frame;
};

// "123#DEADBEEF".
Result<CanFrame> parse_candump_frame(std::string_view text);
std::string format_candump_frame(const CanFrame& frame);

Result<CandumpRecord> parse_candump_line(std::string_view line);
std::string format_candump_line(const CandumpRecord& record);

struct CandumpLogLine {
  std::size_t line_number = 0;  // 1-based, counting blank lines
  CandumpRecord record;
};

// A whole log, in file order. An error names `source_name:line` first, then what is wrong.
Result<std::vector<CandumpLogLine>> read_candump_log(std::string_view text, std::string_view source_name);

}  // namespace hil::protocol::text
