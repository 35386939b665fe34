#include "served_link.hpp"

#include <type_traits>
#include <utility>
#include <variant>

#include "hil/transport/open_link.hpp"
#include "hil/transport/pty_pair.hpp"

namespace hil::emulator::app {
namespace {

transport::Result<ServedLink> opened(transport::Result<std::unique_ptr<transport::Endpoint>> link,
                                     std::string device) {
  if (!link) return link.error();
  return ServedLink{std::move(link).value(), std::move(device)};
}

}  // namespace

transport::Result<ServedLink> open_served_link(const transport::LinkSpec& spec) {
  return std::visit(
      [&spec](const auto& link) -> transport::Result<ServedLink> {
        using T = std::decay_t<decltype(link)>;
        if constexpr (std::is_same_v<T, transport::PtySpawnLink>) {
          auto pair = transport::create_pty_pair();
          if (!pair) return pair.error();
          return ServedLink{std::move(pair->master), std::move(pair->slave_path)};
        } else if constexpr (std::is_same_v<T, transport::SerialLink>) {
          return opened(transport::open_link(spec), link.path);
        } else if constexpr (std::is_same_v<T, transport::CanLink>) {
          return opened(transport::open_link(spec), link.interface);
        } else {
          return transport::Error{
              transport::ErrorCode::kInvalidSpec,
              "--link '" + transport::to_string(spec) + "' is a client's link; " +
                  std::string(kServedLinkForms)};
        }
      },
      spec);
}

}  // namespace hil::emulator::app
