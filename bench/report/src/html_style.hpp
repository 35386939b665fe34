#pragma once
// The stylesheet every report page embeds, and the page frame around a body.
#include <string>
#include <string_view>

namespace hil::bench::report {

[[nodiscard]] std::string html_page(std::string_view title, std::string_view body);

}  // namespace hil::bench::report
