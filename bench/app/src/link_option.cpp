#include "link_option.hpp"

namespace hil::bench::app {

CLI::Option* add_link_option(CLI::App& app, std::optional<transport::LinkSpec>& link,
                             const std::string& description) {
  return app
      .add_option_function<std::string>(
          "--link",
          [&link](const std::string& text) {
            auto spec = transport::parse_link_spec(text);
            if (!spec) throw CLI::ValidationError("--link", spec.error().message);
            link = *spec;
          },
          description)
      ->type_name("SPEC");
}

}  // namespace hil::bench::app
