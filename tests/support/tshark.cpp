#include "tshark.hpp"

#include <algorithm>
#include <cstdlib>
#include <span>
#include <map>
#include <sstream>

#include "command_run.hpp"
#include "hil/protocol/serial.hpp"
#include "hil/protocol/wireshark_dissector.hpp"

namespace hil::test {
namespace {

namespace text = protocol::text;

const std::string kDissector = std::string(HIL_SOURCE_DIR) + "/" + std::string(text::kDissectorPath);
constexpr const char* kInstallHint =
    "install Debian's tshark (apt-get install tshark; ci/lib.sh lists it in HIL_PACKAGES, so ci/test installs it)";

// Header columns of comparison_fields(), before the message fields.
enum Column : std::size_t { kDirection, kSequence, kNode, kCounter, kMessageId, kExpert, kInfo, kFirstField };

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) {
    parts.push_back(part);
  }
  if (!text.empty() && text.back() == separator) {
    parts.emplace_back();
  }
  return parts;
}

// A field's occurrence in a column, "" when it has fewer.
std::string occurrence(const std::string& column, std::size_t index) {
  const std::vector<std::string> values = split(column, ',');
  return index < values.size() ? values[index] : "";
}

// tshark prints integers in decimal or, for hex fields, as 0x..; both read back here.
std::string as_decimal(const std::string& value) {
  char* end = nullptr;
  const long long number = std::strtoll(value.c_str(), &end, 0);
  return value.empty() || *end != '\0' ? "'" + value + "'" : std::to_string(number);
}

void check(FieldComparison& comparison, const BenchPacket& bench, const std::string& what,
           const std::string& tshark, const std::string& expected) {
  ++comparison.compared;
  if (tshark == expected) {
    ++comparison.equal;
  } else {
    comparison.differences.push_back(bench.origin + ": " + what + ": tshark " + tshark + ", bench " + expected);
  }
}

}  // namespace

std::string tshark_missing() {
  if (run_command("command -v tshark").exit_code != 0) {
    return std::string("tshark is not on PATH: ") + kInstallHint;
  }
  return {};
}

std::string tshark_problem() {
  if (std::string missing = tshark_missing(); !missing.empty()) {
    return missing;
  }
  const CommandRun protocols = run_command("tshark -G protocols -X lua_script:" + shell_quoted(kDissector));
  if (protocols.exit_code == 0 && protocols.output.find("\thilbench\n") != std::string::npos) {
    return {};
  }
  const CommandRun version = run_command("tshark --version");
  if (version.exit_code != 0) {
    return "tshark does not run (" + version.errors + "): " + kInstallHint;
  }
  if (version.output.find("with Lua") == std::string::npos) {
    return "this tshark is built without Lua, which the dissector needs: " + std::string(kInstallHint);
  }
  return "tshark did not load " + kDissector + " (" + protocols.errors + ")";
}

namespace {

TsharkRows run_fields(const std::string& input, const std::vector<std::string>& fields, Dissector dissector) {
  std::string command = "tshark -n";
  if (dissector == Dissector::kLoaded) {
    command += " -X lua_script:" + shell_quoted(kDissector);
  }
  command += " " + input + " -T fields -E occurrence=a -E aggregator=, -E quote=n";
  for (const std::string& field : fields) {
    command += " -e " + field;
  }
  const CommandRun run = run_command(command);
  TsharkRows result;
  if (run.exit_code != 0) {
    result.problem = command + " failed (exit " + std::to_string(run.exit_code) + "): " + run.errors;
    return result;
  }
  for (const std::string& line : split(run.output, '\n')) {
    if (line.empty()) {
      continue;
    }
    result.rows.push_back(split(line, '\t'));
    if (result.rows.back().size() != fields.size()) {
      result.problem = "tshark printed " + std::to_string(result.rows.back().size()) + " columns for " +
                       std::to_string(fields.size()) + " fields: " + line;
      return result;
    }
  }
  return result;
}

}  // namespace

TsharkRows tshark_fields(const std::string& capture, const std::vector<std::string>& fields,
                         const std::string& options, Dissector dissector) {
  return run_fields("-r " + shell_quoted(capture) + " " + options, fields, dissector);
}

TsharkRows tshark_live_fields(const std::string& interface, int packets, const std::string& capture,
                              const std::vector<std::string>& fields) {
  return run_fields("-i " + shell_quoted(interface) + " -c " + std::to_string(packets) + " -a duration:60 -w " +
                        shell_quoted(capture) + " -P",
                    fields, Dissector::kLoaded);
}

namespace {

// One packet's bytes (can.id, can.len and data.data as tshark prints them) through the bench's
// decoder; empty when it decodes.
std::string decode_packet(const std::vector<std::string>& raw, BenchPacket& packet) {
  const auto data = text::parse_hex(raw[2]);
  if (!data.ok()) {
    return "packet bytes '" + raw[2] + "': " + data.error();
  }
  const std::vector<std::uint8_t>& bytes = data.value();
  if (raw[0].empty()) {
    // Serial: the pseudo-header, idle delimiters, then one frame.
    auto frame = std::span<const std::uint8_t>(bytes);
    frame = frame.empty() ? frame : frame.subspan(1);
    while (!frame.empty() && frame.front() == protocol::kFrameDelimiter) {
      frame = frame.subspan(1);
    }
    if (frame.empty()) {
      return {};  // idle delimiters only
    }
    const auto decoded = text::decode_serial(frame);
    if (!decoded.ok()) {
      return decoded.error();
    }
    packet.sequence = decoded.value().sequence;
    packet.messages = decoded.value().messages;
    return {};
  }
  protocol::CanFrame frame;
  frame.id = static_cast<std::uint16_t>(std::strtoul(raw[0].c_str(), nullptr, 0));
  frame.len = static_cast<std::uint8_t>(bytes.size());
  if (bytes.size() > protocol::kCanMaxDataBytes || std::to_string(bytes.size()) != raw[1]) {
    return "CAN length " + raw[1] + " with " + std::to_string(bytes.size()) + " data bytes";
  }
  std::copy(bytes.begin(), bytes.end(), frame.data);
  const auto decoded = text::decode_can_frame(frame);
  if (!decoded.ok()) {
    return decoded.error();
  }
  packet.node = decoded.value().node;
  packet.counter = decoded.value().counter;
  packet.messages = {decoded.value().message};
  return {};
}

}  // namespace

BenchCapture bench_decode(const std::string& capture) {
  BenchCapture result;
  const TsharkRows raw = tshark_fields(capture, {"can.id", "can.len", "data.data"}, "", Dissector::kNotLoaded);
  if (!raw.problem.empty()) {
    result.problem = raw.problem;
    return result;
  }
  for (const std::vector<std::string>& row : raw.rows) {
    BenchPacket packet{"packet " + std::to_string(result.packets.size() + 1), {}, {}, {}, {}};
    if (const std::string why = decode_packet(row, packet); !why.empty()) {
      result.problem = packet.origin + " of " + capture + ": the bench's decoder rejects it: " + why;
      return result;
    }
    if (!packet.messages.empty()) {
      const bool to_firmware = packet.messages.front().message->direction == protocol::Direction::HostToFirmware;
      ++(to_firmware ? result.host_to_firmware : result.firmware_to_host);
    }
    result.packets.push_back(std::move(packet));
  }
  return result;
}

std::string FieldComparison::summary() const {
  return "fields compared: " + std::to_string(equal) + " of " + std::to_string(compared) + " equal";
}

std::string FieldComparison::details() const {
  std::string text;
  for (const std::string& difference : differences) {
    text += difference + "\n";
  }
  return text;
}

FieldComparison compare_capture(const std::vector<std::vector<std::string>>& rows, const std::vector<BenchPacket>& bench) {
  FieldComparison comparison;
  if (rows.size() != bench.size()) {
    comparison.differences.push_back("tshark decoded " + std::to_string(rows.size()) + " packets, the bench " +
                                     std::to_string(bench.size()));
    return comparison;
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    compare_packet(rows[i], bench[i], comparison);
  }
  return comparison;
}

std::vector<std::string> comparison_fields() {
  std::vector<std::string> fields = {"hilbench.direction", "hilbench.sequence", "hilbench.node",
                                     "hilbench.counter",   "hilbench.message_id", "_ws.expert.message",
                                     "_ws.col.Info"};
  for (const protocol::MessageDescriptor& message : protocol::messages()) {
    for (const protocol::FieldDescriptor& field : message.fields) {
      fields.push_back(text::wireshark_field_name(message, field));
    }
  }
  return fields;
}

void compare_packet(const std::vector<std::string>& row, const BenchPacket& bench, FieldComparison& comparison) {
  const auto optional_value = [](const std::optional<unsigned>& value) {
    return value ? std::to_string(*value) : std::string("'' (none)");
  };
  const auto tshark_value = [](const std::string& value) { return value.empty() ? "'' (none)" : as_decimal(value); };
  check(comparison, bench, "records", std::to_string(row[kMessageId].empty() ? 0 : split(row[kMessageId], ',').size()),
        std::to_string(bench.messages.size()));
  if (!bench.messages.empty()) {
    const protocol::Direction direction = bench.messages.front().message->direction;
    check(comparison, bench, "direction", as_decimal(occurrence(row[kDirection], 0)),
          std::to_string(static_cast<unsigned>(direction)));
  }
  check(comparison, bench, "sequence", tshark_value(row[kSequence]), optional_value(bench.sequence));
  check(comparison, bench, "node", tshark_value(row[kNode]), optional_value(bench.node));
  check(comparison, bench, "counter", tshark_value(row[kCounter]), optional_value(bench.counter));
  check(comparison, bench, "expert info", "'" + row[kExpert] + "'", "''");
  std::map<const protocol::MessageDescriptor*, std::size_t> seen;
  std::size_t column = kFirstField;
  std::map<const protocol::MessageDescriptor*, std::size_t> first_column;
  for (const protocol::MessageDescriptor& message : protocol::messages()) {
    first_column[&message] = column;
    column += message.fields.size();
  }
  for (std::size_t record = 0; record < bench.messages.size(); ++record) {
    const text::LogicalMessage& logical = bench.messages[record];
    const protocol::MessageDescriptor& message = *logical.message;
    const std::size_t index = seen[&message]++;
    const std::string where = std::string(message.name) + "[" + std::to_string(index) + "].";
    check(comparison, bench, where + "message_id", as_decimal(occurrence(row[kMessageId], record)),
          std::to_string(message.id));
    for (std::size_t f = 0; f < message.fields.size(); ++f) {
      const protocol::FieldDescriptor& field = message.fields[f];
      const std::string value = occurrence(row[first_column[&message] + f], index);
      char* end = nullptr;
      const double number = std::strtod(value.c_str(), &end);
      // At the field's resolution (its scale), as `hilbench frame decode` and the vectors print it.
      const std::string shown = value.empty() || *end != '\0' ? "'" + value + "'" : text::format_value(field, number);
      check(comparison, bench, where + std::string(field.name), shown, text::format_value(field, logical.values[f]));
    }
    const std::string logical_text = text::format_logical(logical);
    check(comparison, bench, where + "Info column",
          row[kInfo].find(logical_text) != std::string::npos ? logical_text : "'" + row[kInfo] + "'", logical_text);
  }
}

}  // namespace hil::test
