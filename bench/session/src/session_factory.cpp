#include "hil/bench/session/session_factory.hpp"

#include <type_traits>
#include <variant>

#include "hil/transport/open_link.hpp"

namespace hil::bench::session {
namespace {

using Opened = transport::Result<std::unique_ptr<RealtimeSession>>;

RealtimeSessionConfig realtime_config(const SessionRequest& request) {
  RealtimeSessionConfig config;
  config.robot = request.emulator.robot;
  config.platform = request.emulator.platform;
  config.link_spec = request.link;
  config.link_faults = request.emulator.link_faults;
  return config;
}

Opened connect_to(const transport::LinkSpec& spec, const SessionRequest& request,
                  std::optional<hilemu_client::HilemuProcess> hilemu) {
  auto endpoint = transport::open_link(spec);
  if (!endpoint) {
    if (!hilemu) return endpoint.error();
    return transport::Error{endpoint.error().code,
                            endpoint.error().message + " (served by " + hilemu->command_line() + ")"};
  }
  return std::make_unique<RealtimeSession>(std::move(endpoint).value(), realtime_config(request),
                                           std::move(hilemu));
}

Opened spawn(const SessionRequest& request, const transport::LinkSpec& served) {
  hilemu_client::HilemuOptions options;
  options.executable = request.hilemu;
  options.arguments = hilemu_arguments(request, served);
  options.control_channel = true;
  auto process = hilemu_client::HilemuProcess::start(options);
  if (!process) return process.error();
  const transport::LinkSpec client =
      std::holds_alternative<transport::PtySpawnLink>(served)
          ? transport::LinkSpec(transport::PtyPathLink{process->device()})
          : transport::LinkSpec(transport::CanLink{process->device()});
  return connect_to(client, request, std::move(process).value());
}

}  // namespace

std::vector<std::string> hilemu_arguments(const SessionRequest& request,
                                          const transport::LinkSpec& served) {
  const InprocSessionConfig& emulator = request.emulator;
  std::vector<std::string> arguments =
      hilemu_client::serve_arguments(served, request.plant_file, emulator.seed);
  arguments.insert(arguments.end(),
                   {"--watchdog-timeout-ms", std::to_string(emulator.firmware.watchdog_timeout_ms),
                    "--control", "stdio"});
  if (!request.map_file.empty()) {
    arguments.insert(arguments.end(), {"--map", request.map_file});
  }
  for (std::size_t port = 0; port < emulator.plant.wiring.size(); ++port) {
    const emulator::plant::PortWiring& wiring = emulator.plant.wiring[port];
    if (!wiring.connected) continue;
    arguments.insert(arguments.end(),
                     {"--wire", std::to_string(port) + ":" + std::to_string(wiring.wheel) +
                                    (wiring.polarity < 0 ? ":reversed" : "")});
  }
  if (emulator.firmware.speed_mode_at_boot) arguments.emplace_back("--speed-mode-at-boot");
  return arguments;
}

Opened open_realtime_session(const SessionRequest& request) {
  return std::visit(
      [&](const auto& link) -> Opened {
        using T = std::decay_t<decltype(link)>;
        if constexpr (std::is_same_v<T, transport::InprocLink>) {
          return transport::Error{transport::ErrorCode::kInvalidSpec,
                                  "the in-process link has no real-time session; build an "
                                  "InprocSession for it"};
        } else if constexpr (std::is_same_v<T, transport::PtySpawnLink> ||
                             std::is_same_v<T, transport::CanLink>) {
          return spawn(request, link);
        } else {
          return connect_to(link, request, std::nullopt);
        }
      },
      request.link);
}

}  // namespace hil::bench::session
