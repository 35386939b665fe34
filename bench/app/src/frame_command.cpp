// `hilbench frame ...`: encode, decode, verify golden vectors, and the link budget.
#include <cstdio>
#include <string>
#include <vector>

#include "command.hpp"
#include "frame_budget.hpp"
#include "hil/cli/retired_flag.hpp"
#include "hil/cli/whole_number.hpp"
#include "hil/protocol/can.hpp"
#include "hil/protocol/candump.hpp"
#include "hil/protocol/golden.hpp"
#include "hil/protocol/text.hpp"

namespace hil::bench::app {
namespace {

namespace text = hil::protocol::text;

std::string join(const std::vector<std::string>& words) {
  std::string joined;
  for (const std::string& word : words) {
    joined += joined.empty() ? "" : " ";
    joined += word;
  }
  return joined;
}

int bad_input(const std::string& what) {
  std::fprintf(stderr, "hilbench frame: %s\n", what.c_str());
  return kExitBadInput;
}

struct EncodeOptions {
  std::vector<std::string> message;
  unsigned sequence = 0;
  unsigned node = protocol::kDefaultNodeId;
  unsigned counter = 0;
  std::string interface = "can0";
};

int run_encode(const EncodeOptions& options) {
  const auto logical = text::parse_logical(join(options.message));
  if (!logical.ok()) {
    return bad_input(logical.error());
  }
  const auto serial = text::encode_serial(logical.value(), static_cast<std::uint8_t>(options.sequence));
  if (!serial.ok()) {
    return bad_input(serial.error());
  }
  const auto can = text::encode_can_frame(logical.value(), static_cast<std::uint8_t>(options.node),
                                          static_cast<std::uint8_t>(options.counter));
  if (!can.ok()) {
    return bad_input(can.error());
  }
  std::printf("%s", text::describe_logical(logical.value()).c_str());
  std::printf("serial:  %s\n", text::to_hex(serial.value()).c_str());
  const text::CandumpRecord record{{}, options.interface, can.value()};
  std::printf("candump: %s\n", text::format_candump_line(record).c_str());
  return kExitOk;
}

// A whole candump -L line starts with its timestamp; cansend's form is the frame alone.
text::Result<protocol::CanFrame> parse_can_input(const std::string& input) {
  if (!input.starts_with('(')) {
    return text::parse_candump_frame(input);
  }
  const auto record = text::parse_candump_line(input);
  if (!record.ok()) {
    return text::Result<protocol::CanFrame>::failure(record.error());
  }
  return text::Result<protocol::CanFrame>::success(record.value().frame);
}

int run_decode(const std::vector<std::string>& input) {
  const std::string joined = join(input);
  if (joined.find('#') != std::string::npos) {
    const auto frame = parse_can_input(joined);
    if (!frame.ok()) {
      return bad_input(frame.error());
    }
    const auto decoded = text::decode_can_frame(frame.value());
    if (!decoded.ok()) {
      return bad_input(decoded.error());
    }
    std::printf("CAN frame: node %u, rolling counter %u\n", unsigned{decoded.value().node},
                unsigned{decoded.value().counter});
    std::printf("%s", text::describe_logical(decoded.value().message).c_str());
    return kExitOk;
  }
  const auto bytes = text::parse_hex(joined);
  if (!bytes.ok()) {
    return bad_input("serial input: " + bytes.error() +
                     "; give one frame as hex (e.g. from `hilbench frame encode`) or a candump line");
  }
  const auto decoded = text::decode_serial(bytes.value());
  if (!decoded.ok()) {
    return bad_input(decoded.error());
  }
  std::printf("serial frame: sequence %u, %zu message(s)\n", unsigned{decoded.value().sequence},
              decoded.value().messages.size());
  for (const text::LogicalMessage& message : decoded.value().messages) {
    std::printf("%s", text::describe_logical(message).c_str());
  }
  return kExitOk;
}

int run_verify(const std::string& dir) {
  const auto vectors = text::load_vector_dir(dir);
  if (!vectors.ok()) {
    return bad_input(vectors.error());
  }
  int passed = 0;
  int failed = 0;
  for (const text::GoldenVector& vector : vectors.value()) {
    const text::Verdict verdict = text::verify(vector);
    std::printf("%s %s\n", verdict.passed ? "PASS" : "FAIL", verdict.detail.c_str());
    ++(verdict.passed ? passed : failed);
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? kExitOk : kExitFailures;
}

std::string message_list() {
  std::string list;
  for (const auto& m : protocol::messages()) {
    list += list.empty() ? "" : ", ";
    list += m.name;
  }
  return list;
}

}  // namespace

void add_frame_command(CLI::App& app, int& exit_code) {
  CLI::App* frame = app.add_subcommand("frame", "Encode, decode and check protocol frames (protocol/SPEC.md)");
  frame->require_subcommand(1);

  auto encode_options = std::make_shared<EncodeOptions>();
  CLI::App* encode = frame->add_subcommand(
      "encode",
      "Encode one message given as MESSAGE field=value ... (values in the units of SPEC.md); prints "
      "the serial frame as hex and the CAN frame as a candump -L line.\nMessages: " + message_list());
  encode->add_option("message", encode_options->message, "message name followed by every field=value")->required();
  encode->add_option("--sequence", encode_options->sequence, "serial frame sequence number")
      ->transform(hil::cli::whole_number(0U, 255U))->capture_default_str();
  encode->add_option("--node", encode_options->node, "CAN node id of the board")
      ->transform(hil::cli::whole_number(0U, protocol::kMaxNodeId))->capture_default_str();
  encode->add_option("--counter", encode_options->counter, "CAN rolling counter")
      ->transform(hil::cli::whole_number(0U, 255U))->capture_default_str();
  encode->add_option("--can-interface", encode_options->interface,
                     "SocketCAN interface named in the candump line")
      ->type_name("IFACE")
      ->capture_default_str();
  hil::cli::retire_flag(*encode, {"--interface", "--can-interface", "the SocketCAN interface"});
  encode->footer("Example: hilbench frame encode MotorVelocity motor=2 target_bemf_counts=-800 --sequence 5");
  encode->callback([encode_options, &exit_code] { exit_code = run_encode(*encode_options); });

  auto decode_input = std::make_shared<std::vector<std::string>>();
  CLI::App* decode = frame->add_subcommand(
      "decode",
      "Decode one serial frame given as hex (delimiter optional) or one CAN frame given as a candump -L "
      "line or ID#DATA; prints every message with units.");
  decode->add_option("input", *decode_input, "hex bytes, or a candump -L line such as '(0.000000) can0 301#0102' or its frame alone, 301#0102")
      ->required();
  decode->footer("Examples: hilbench frame decode 02010a09030106ffbc3b9a2d00\n"
                 "          hilbench frame decode '(0.000000) can0 091#0106FF00'");
  decode->callback([decode_input, &exit_code] { exit_code = run_decode(*decode_input); });

  auto verify_dir = std::make_shared<std::string>();
  CLI::App* verify = frame->add_subcommand(
      "verify",
      "Check every golden vector (*.vec) in DIR in both directions (logical -> bytes, bytes -> logical). "
      "One line per vector, then 'N passed, N failed'. Exit 1 if any failed.");
  verify->add_option("dir", *verify_dir, "folder of golden vectors, e.g. fixtures/protocol")->required();
  verify->callback([verify_dir, &exit_code] { exit_code = run_verify(*verify_dir); });

  add_frame_budget_command(*frame, exit_code);
}

}  // namespace hil::bench::app
