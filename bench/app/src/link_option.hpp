#pragma once
// `--link SPEC` of the subcommands that run on a link: parsed once, as the user gives it, into
// the typed link the run carries to its session; a spec that does not parse is a usage error
// naming the forms (exit 2).
#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "hil/transport/link_spec.hpp"

namespace hil::bench::app {

CLI::Option* add_link_option(CLI::App& app, std::optional<transport::LinkSpec>& link,
                             const std::string& description);

}  // namespace hil::bench::app
