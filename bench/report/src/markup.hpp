#pragma once
// Escaping for the XML and HTML the reports write. Step names and failure messages come from
// scenario files and from the firmware, so they can hold markup characters, control bytes and
// invalid UTF-8; the output must still be well-formed: invalid UTF-8 sequences and characters
// XML 1.0 forbids become U+FFFD.
#include <string>
#include <string_view>

namespace hil::bench::report {

// For element content: & < > escaped.
[[nodiscard]] std::string escape_text(std::string_view text);
// For attribute values in double quotes: also " ' and tab/newline/CR as character references,
// which attribute-value normalisation would otherwise turn into spaces.
[[nodiscard]] std::string escape_attribute(std::string_view text);

}  // namespace hil::bench::report
