#pragma once
// Debian's tshark running the checked-in dissector (protocol/wireshark/hilbench.lua), and the
// field-by-field comparison of what it decodes with what the bench's own decoder (the one
// `hilbench frame decode` prints) makes of the same packet.
#include <optional>
#include <string>
#include <vector>

#include "hil/protocol/text.hpp"

namespace hil::test {

// Empty when tshark runs the dissector; otherwise what is wrong and how to mend it.
std::string tshark_problem();
// Only whether tshark is on PATH (instant, where tshark_problem() takes a tshark start-up: half a
// minute inside User-Mode Linux); a dissector that fails to load then shows as a failed decode.
std::string tshark_missing();

// `tshark -T fields` over a capture: one row per packet, one column per field, a field's
// occurrences in a packet joined by ','. options go before the fields (-Y ...). Without the
// dissector, tshark shows what it knows by itself (can.id, data.data of a CAN frame).
enum class Dissector : bool { kLoaded, kNotLoaded };
struct TsharkRows {
  std::vector<std::vector<std::string>> rows;
  std::string problem;  // empty when tshark ran and every row has one column per field
};
TsharkRows tshark_fields(const std::string& capture, const std::vector<std::string>& fields,
                         const std::string& options = "", Dissector dissector = Dissector::kLoaded);
// The same, live: captures `packets` packets on a network interface (at most a minute), writes
// them to `capture` and decodes them with the dissector as they come.
TsharkRows tshark_live_fields(const std::string& interface, int packets, const std::string& capture,
                              const std::vector<std::string>& fields);

// What the bench's decoder makes of one packet: a serial frame or a CAN frame.
struct BenchPacket {
  std::string origin;  // where the packet comes from, for the messages of a difference
  std::optional<unsigned> sequence;
  std::optional<unsigned> node;
  std::optional<unsigned> counter;
  std::vector<protocol::text::LogicalMessage> messages;
};

// What the bench's decoder makes of every packet of a capture, from each packet's bytes as
// tshark reads them without the dissector: a serial packet is the direction pseudo-header and a
// frame, a CAN packet an identifier and data. problem names the first packet the bench rejects.
struct BenchCapture {
  std::vector<BenchPacket> packets;
  std::size_t host_to_firmware = 0;  // packets of each direction
  std::size_t firmware_to_host = 0;
  std::string problem;
};
BenchCapture bench_decode(const std::string& capture);

struct FieldComparison {
  int compared = 0;
  int equal = 0;
  std::vector<std::string> differences;
  std::string summary() const;  // "fields compared: N of M equal"
  // Every difference on a line of its own, for a failing test's message.
  std::string details() const;
};

// The fields compare_packet reads, in the order tshark_fields must be given them: the link
// header, the expert infos and Info column, then every field of every message.
std::vector<std::string> comparison_fields();

// Compares a decoded packet (a row of tshark_fields over comparison_fields()) with the bench's:
// direction, sequence or node and counter, message ids, every field at its resolution, no
// expert info, and the Info column holding the bench's logical text of every message.
void compare_packet(const std::vector<std::string>& row, const BenchPacket& bench, FieldComparison& comparison);
// compare_packet over a whole capture, packet by packet; a different packet count is a difference.
FieldComparison compare_capture(const std::vector<std::vector<std::string>>& rows, const std::vector<BenchPacket>& bench);

}  // namespace hil::test
