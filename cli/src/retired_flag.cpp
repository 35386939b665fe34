#include "hil/cli/retired_flag.hpp"

#include <vector>

namespace hil::cli {

void retire_flag(CLI::App& app, const RetiredFlag& flag) {
  const std::string message =
      flag.old_name + " is now " + flag.new_name + " (" + flag.meaning + ")";
  app.add_option_function<std::vector<std::string>>(
         flag.old_name,
         [message](const std::vector<std::string>&) {
           throw CLI::ParseError(message, CLI::ExitCodes::ValidationError);
         })
      ->expected(0, 1)
      ->group("");
}

}  // namespace hil::cli
