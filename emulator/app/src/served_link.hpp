#pragma once
// The one link hilemu serves, opened through hil::transport from a `--link` spec: `pty` creates
// a pty pair and serves its master, `serial:PATH@BAUD` and `can:IFACE` open the device as any
// bench would. Specs that name a client's view (`inproc`, `pty:PATH`) are refused, saying which
// spec to use instead.
#include <memory>
#include <string>
#include <string_view>

#include "hil/transport/endpoint.hpp"
#include "hil/transport/link_spec.hpp"
#include "hil/transport/result.hpp"

namespace hil::emulator::app {

// What to tell a user who gave a link hilemu cannot serve.
inline constexpr std::string_view kServedLinkForms =
    "hilemu serves one of: --link pty (it creates the pty and prints its path), --link can:IFACE "
    "or --link serial:DEVICE@BAUD";

struct ServedLink {
  std::unique_ptr<transport::Endpoint> endpoint;
  // What clients connect to: the pty slave path, the serial device or the CAN interface.
  std::string device;
};

transport::Result<ServedLink> open_served_link(const transport::LinkSpec& spec);

}  // namespace hil::emulator::app
