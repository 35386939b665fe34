#include "hil/protocol/golden.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "hil/protocol/can.hpp"
#include "hil/protocol/candump.hpp"

namespace hil::protocol::text {
namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) {
    s.remove_prefix(1);
  }
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) {
    s.remove_suffix(1);
  }
  return s;
}

// Raw value of field i in the vector kind: min, max, or a spread of interior values that
// differs per field so swapped fields show up.
std::int64_t vector_raw(const FieldDescriptor& field, std::string_view kind, std::size_t index,
                        std::size_t count) {
  if (kind == "min") {
    return field.raw_min;
  }
  if (kind == "max") {
    return field.raw_max;
  }
  const std::int64_t span = field.raw_max - field.raw_min;
  const auto numerator = span * static_cast<std::int64_t>(index + 1);
  const auto denominator = static_cast<std::int64_t>(count + 1);
  return field.raw_min + (numerator + denominator - 1) / denominator;
}

std::string header(const MessageDescriptor& message) {
  std::ostringstream out;
  out << "# Golden vectors of " << message.name << " (protocol v" << int{kProtocolVersion}
      << "). Generated from protocol/include/hil/protocol/message_table.def; do not edit.\n"
      << "# Regenerate: " << kRegenerateCommand << "\n";
  return out.str();
}

}  // namespace

std::string vector_file_name(const MessageDescriptor& message) { return snake_case(message.name) + ".vec"; }

std::vector<GoldenVector> generate_vectors(const MessageDescriptor& message) {
  std::vector<GoldenVector> vectors;
  unsigned number = 0;
  for (const std::string_view kind : {"min", "mid", "max"}) {
    LogicalMessage logical;
    logical.message = &message;
    for (std::size_t i = 0; i < message.fields.size(); ++i) {
      const FieldDescriptor& field = message.fields[i];
      logical.values[i] =
          static_cast<double>(vector_raw(field, kind, i, message.fields.size())) * field.scale;
    }
    GoldenVector vector;
    vector.name = std::string(message.name) + std::string(".") + std::string(kind);
    vector.logical = format_logical(logical);
    vector.sequence = number * 85U;  // 0, 85, 170: both nibbles vary across the set
    vector.node = kDefaultNodeId;
    vector.counter = number * 85U;
    const auto reparsed = parse_logical(vector.logical);
    const auto serial = encode_serial(reparsed.value(), static_cast<std::uint8_t>(vector.sequence));
    const auto can = encode_can_frame(reparsed.value(), static_cast<std::uint8_t>(vector.node),
                                      static_cast<std::uint8_t>(vector.counter));
    vector.serial_hex = to_hex(serial.value());
    vector.candump = format_candump_line(CandumpRecord{{}, "can0", can.value()});
    vectors.push_back(vector);
    ++number;
  }
  return vectors;
}

std::string render_vector_file(const MessageDescriptor& message) {
  std::ostringstream out;
  out << header(message);
  for (const GoldenVector& v : generate_vectors(message)) {
    out << "\n[" << v.name << "]\n"
        << "logical = " << v.logical << "\n"
        << "sequence = " << v.sequence << "\n"
        << "serial = " << v.serial_hex << "\n"
        << "node = " << v.node << "\n"
        << "counter = " << v.counter << "\n"
        << "candump = " << v.candump << "\n";
  }
  return out.str();
}

Result<std::vector<GoldenVector>> parse_vector_file(std::string_view content, std::string_view file_name) {
  using R = Result<std::vector<GoldenVector>>;
  std::vector<GoldenVector> vectors;
  std::size_t line_number = 0;
  const auto where = [&] { return std::string(file_name) + std::string(":") + std::to_string(line_number) + ": "; };
  const auto finish = [&]() -> std::string {
    if (vectors.empty()) {
      return {};
    }
    const GoldenVector& v = vectors.back();
    if (v.logical.empty() || v.serial_hex.empty() || v.candump.empty()) {
      return v.origin + ": vector " + v.name + " needs logical, serial and candump lines";
    }
    return {};
  };
  while (!content.empty()) {
    const std::size_t newline = content.find('\n');
    const std::string_view line = trim(content.substr(0, newline));
    content = newline == std::string_view::npos ? std::string_view{} : content.substr(newline + 1);
    ++line_number;
    if (line.empty() || line.front() == '#') {
      continue;
    }
    if (line.front() == '[') {
      if (line.back() != ']') {
        return R::failure(where() + "section header must be [name]");
      }
      if (const std::string missing = finish(); !missing.empty()) {
        return R::failure(missing);
      }
      GoldenVector v;
      v.name = std::string(line.substr(1, line.size() - 2));
      v.origin = std::string(file_name) + std::string(":") + std::to_string(line_number);
      vectors.push_back(v);
      continue;
    }
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos || vectors.empty()) {
      return R::failure(where() + "expected '[name]' or 'key = value' inside a vector section");
    }
    const std::string_view key = trim(line.substr(0, eq));
    const std::string value(trim(line.substr(eq + 1)));
    GoldenVector& v = vectors.back();
    const auto number = [&](unsigned& out) -> bool {
      if (value.empty() || !std::all_of(value.begin(), value.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }) ||
          value.size() > 3 || std::stoul(value) > 255U) {
        return false;
      }
      out = static_cast<unsigned>(std::stoul(value));
      return true;
    };
    if (key == "logical") {
      v.logical = value;
    } else if (key == "serial") {
      v.serial_hex = value;
    } else if (key == "candump") {
      v.candump = value;
    } else if (key == "sequence" || key == "node" || key == "counter") {
      if (!number(key == "sequence" ? v.sequence : key == "node" ? v.node : v.counter)) {
        return R::failure(where() + std::string(key) + " must be an integer 0..255");
      }
    } else {
      return R::failure(where() + std::string("unknown key '") + std::string(key) +
                        "' (logical, sequence, serial, node, counter, candump)");
    }
  }
  if (const std::string missing = finish(); !missing.empty()) {
    return R::failure(missing);
  }
  return R::success(vectors);
}

Result<std::vector<GoldenVector>> load_vector_dir(const std::string& dir) {
  using R = Result<std::vector<GoldenVector>>;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    return R::failure(dir + ": not a directory; give the folder holding the *.vec files (e.g. fixtures/protocol)");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    if (entry.path().extension() == ".vec") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty()) {
    return R::failure(dir + std::string(": no *.vec files; regenerate with: ") + std::string(kRegenerateCommand));
  }
  std::vector<GoldenVector> all;
  for (const auto& path : files) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream content;
    content << in.rdbuf();
    if (!in) {
      return R::failure(path.string() + ": cannot be read");
    }
    auto parsed = parse_vector_file(content.str(), path.string());
    if (!parsed.ok()) {
      return parsed;
    }
    all.insert(all.end(), parsed.value().begin(), parsed.value().end());
  }
  return R::success(all);
}

Verdict verify(const GoldenVector& v) {
  const auto fail = [&](const std::string& what) { return Verdict{false, v.origin + ": " + what}; };
  const auto logical = parse_logical(v.logical);
  if (!logical.ok()) {
    return fail("logical: " + logical.error());
  }
  const auto expected_serial = parse_hex(v.serial_hex);
  if (!expected_serial.ok()) {
    return fail("serial: " + expected_serial.error());
  }
  const auto expected_can = parse_candump_line(v.candump);
  if (!expected_can.ok()) {
    return fail("candump: " + expected_can.error());
  }
  const std::string expected_text = format_logical(logical.value());
  std::string problems;
  const auto encoded_serial = encode_serial(logical.value(), static_cast<std::uint8_t>(v.sequence));
  if (!encoded_serial.ok()) {
    problems += "; logical -> serial fails: " + encoded_serial.error();
  } else if (encoded_serial.value() != expected_serial.value()) {
    problems += "; logical -> serial gives " + to_hex(encoded_serial.value()) + ", vector has " + v.serial_hex;
  }
  const auto encoded_can = encode_can_frame(logical.value(), static_cast<std::uint8_t>(v.node),
                                            static_cast<std::uint8_t>(v.counter));
  if (!encoded_can.ok()) {
    problems += "; logical -> CAN fails: " + encoded_can.error();
  } else if (const std::string encoded = format_candump_frame(encoded_can.value());
             encoded != format_candump_frame(expected_can.value().frame)) {
    problems += "; logical -> CAN gives " + encoded + ", vector has " + v.candump;
  }
  const auto decoded_serial = decode_serial(expected_serial.value());
  if (!decoded_serial.ok()) {
    problems += "; serial -> logical fails: " + decoded_serial.error();
  } else if (decoded_serial.value().messages.size() != 1U ||
             format_logical(decoded_serial.value().messages.front()) != expected_text ||
             decoded_serial.value().sequence != v.sequence) {
    problems += "; serial -> logical differs from the vector's logical line or sequence";
  }
  const auto decoded_can = decode_can_frame(expected_can.value().frame);
  if (!decoded_can.ok()) {
    problems += "; CAN -> logical fails: " + decoded_can.error();
  } else if (format_logical(decoded_can.value().message) != expected_text ||
             decoded_can.value().node != v.node || decoded_can.value().counter != v.counter) {
    problems += "; CAN -> logical differs from the vector's logical line, node or counter";
  }
  if (!problems.empty()) {
    return fail(v.name + problems + " (if the wire format changed on purpose, regenerate: " +
                std::string(kRegenerateCommand) + ")");
  }
  return Verdict{true, v.name};
}

}  // namespace hil::protocol::text
