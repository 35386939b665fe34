#include "text_lines.hpp"

#include <cstddef>

namespace hil::bench::trace {

std::vector<std::string_view> split_fields(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = line.find(separator, start);
    fields.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) {
      return fields;
    }
    start = end + 1;
  }
}

std::vector<std::string_view> split_lines(std::string_view text) {
  if (text.empty()) {
    return {};
  }
  if (text.back() == '\n') {
    text.remove_suffix(1);
  }
  return split_fields(text, '\n');
}

std::string quoted(std::string_view text) {
  std::string result;
  result.reserve(text.size() + 2);
  result += '\'';
  result += text;
  result += '\'';
  return result;
}

Error bad_line(std::string_view source_name, std::size_t line_number, const std::string& what,
               std::string_view what_to_do) {
  return {ErrorCode::kBadFile, std::string(source_name) + ":" + std::to_string(line_number) +
                                   ": " + what + "; " + std::string(what_to_do)};
}

}  // namespace hil::bench::trace
