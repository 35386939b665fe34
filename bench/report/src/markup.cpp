#include "markup.hpp"

#include <cstddef>
#include <cstdint>

namespace hil::bench::report {

namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD in UTF-8

// Length of the valid UTF-8 sequence at `text[i]` and its code point, or 0 if invalid
// (overlong forms, surrogates and values above U+10FFFF included).
std::size_t decode_utf8(std::string_view text, std::size_t i, std::uint32_t& code_point) {
  const auto lead = static_cast<unsigned char>(text[i]);
  if (lead < 0x80U) {
    code_point = lead;
    return 1;
  }
  struct Form {
    unsigned char mask;
    unsigned char pattern;
    std::size_t length;
    std::uint32_t minimum;  // smaller values in this form are overlong
  };
  constexpr Form kForms[] = {{0xE0U, 0xC0U, 2, 0x80U}, {0xF0U, 0xE0U, 3, 0x800U},
                             {0xF8U, 0xF0U, 4, 0x10000U}};
  std::size_t length = 0;
  std::uint32_t minimum = 0;
  for (const Form& form : kForms) {
    if ((lead & form.mask) == form.pattern) {
      length = form.length;
      minimum = form.minimum;
      code_point = lead & static_cast<unsigned char>(~form.mask);
    }
  }
  if (length == 0) {
    return 0;
  }
  if (i + length > text.size()) {
    return 0;
  }
  for (std::size_t k = 1; k < length; ++k) {
    const auto next = static_cast<unsigned char>(text[i + k]);
    if ((next & 0xC0U) != 0x80U) {
      return 0;
    }
    code_point = (code_point << 6U) | (next & 0x3FU);
  }
  const bool surrogate = code_point >= 0xD800U && code_point <= 0xDFFFU;
  return (code_point < minimum || surrogate || code_point > 0x10FFFFU) ? 0 : length;
}

// XML 1.0 Char production, minus the line-structure characters handled by the callers.
bool is_xml_char(std::uint32_t c) {
  return c == 0x9U || c == 0xAU || c == 0xDU || (c >= 0x20U && c <= 0xD7FFU) ||
         (c >= 0xE000U && c <= 0xFFFDU) || (c >= 0x10000U && c <= 0x10FFFFU);
}

std::string escape(std::string_view text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  std::size_t i = 0;
  while (i < text.size()) {
    std::uint32_t code_point = 0;
    const std::size_t length = decode_utf8(text, i, code_point);
    if (length == 0 || !is_xml_char(code_point)) {
      out += kReplacement;
      i += length == 0 ? 1 : length;
      continue;
    }
    switch (code_point) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += attribute ? "&quot;" : "\""; break;
      case '\'': out += attribute ? "&#39;" : "'"; break;
      case '\t': out += attribute ? "&#9;" : "\t"; break;
      case '\n': out += attribute ? "&#10;" : "\n"; break;
      case '\r': out += "&#13;"; break;  // a raw CR would be normalised away even in content
      default: out += text.substr(i, length); break;
    }
    i += length;
  }
  return out;
}

}  // namespace

std::string escape_text(std::string_view text) { return escape(text, false); }
std::string escape_attribute(std::string_view text) { return escape(text, true); }

}  // namespace hil::bench::report
