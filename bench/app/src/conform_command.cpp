// `hilbench conform --link SPEC`: the protocol conformance suite against any firmware endpoint,
// one line per check, then `N passed, N failed`. With `--link pty`, or `--spawn` on a CAN
// interface, the bench starts hilemu itself on the link's other end and stops it afterwards.
#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "command.hpp"
#include "hil/cli/shared_options.hpp"
#include "link_option.hpp"
#include "hil/bench/conformance/conformance.hpp"
#include "hil/bench/hilemu_client/hilemu_process.hpp"
#include "hil/emulator/plant.hpp"
#include "hil/transport/link_spec.hpp"
#include "hil/transport/open_link.hpp"

namespace hil::bench::app {
namespace {

struct ConformArgs {
  std::optional<transport::LinkSpec> link;  // nothing: inproc
  std::string plant_file;
  std::string inproc_medium = "serial";
  std::uint64_t seed = 1;
  bool spawn = false;
  std::string hilemu_path;
};

int conform_in_process(const ConformArgs& args) {
  if (args.plant_file.empty()) {
    std::fprintf(stderr,
                 "hilbench conform: --link inproc runs the emulator in this process and needs its "
                 "plant: add --plant FILE (e.g. --plant fixtures/plants/mecanum.yaml)\n");
    return kExitBadInput;
  }
  emulator::PlantConfig plant;
  try {
    plant = emulator::load_plant_config(args.plant_file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "hilbench conform: %s\n", e.what());
    return kExitBadInput;
  }
  emulator::firmware::FirmwareConfig firmware;
  firmware.link = args.inproc_medium == "can" ? emulator::firmware::LinkKind::kCan
                                              : emulator::firmware::LinkKind::kSerial;
  const auto result =
      conformance::run_conformance_in_process(plant, firmware, args.seed, {}, std::cout);
  return result.ok() ? kExitOk : kExitFailures;
}

int conform_over_link(const transport::LinkSpec& spec) {
  auto endpoint = transport::open_link(spec);
  if (!endpoint) {
    std::fprintf(stderr, "hilbench conform: %s\n", endpoint.error().message.c_str());
    return kExitBadInput;
  }
  const auto result = conformance::run_conformance(**endpoint, {}, std::cout);
  return result.ok() ? kExitOk : kExitFailures;
}

// Whether the bench can start hilemu serving the spec; if not, says so.
bool hilemu_can_serve(const transport::LinkSpec& spec) {
  if (std::holds_alternative<transport::PtySpawnLink>(spec) ||
      std::holds_alternative<transport::CanLink>(spec)) {
    return true;
  }
  std::fprintf(stderr,
               "hilbench conform: --spawn starts hilemu on a CAN interface the bench shares with "
               "it (--link can:IFACE --spawn); for a serial line use --link pty, which spawns "
               "hilemu on a pty of its own; --link %s talks to a firmware already running\n",
               transport::to_string(spec).c_str());
  return false;
}

// hilemu on the link's other end for the duration of the suite. A crashed or unclean hilemu
// fails the run even if every check passed before it went.
int conform_with_hilemu(const ConformArgs& args, const transport::LinkSpec& spec) {
  if (!hilemu_can_serve(spec)) return kExitBadInput;
  if (args.plant_file.empty()) {
    std::fprintf(stderr,
                 "hilbench conform: spawning hilemu needs its plant: add --plant FILE (e.g. "
                 "--plant fixtures/plants/mecanum.yaml)\n");
    return kExitBadInput;
  }
  hilemu_client::HilemuOptions options;
  options.executable = args.hilemu_path;
  options.arguments = hilemu_client::serve_arguments(spec, args.plant_file, args.seed);
  auto hilemu = hilemu_client::HilemuProcess::start(options);
  if (!hilemu) {
    std::fprintf(stderr, "hilbench conform: %s\n", hilemu.error().message.c_str());
    return kExitBadInput;
  }
  const bool on_its_pty = std::holds_alternative<transport::PtySpawnLink>(spec);
  const transport::LinkSpec client =
      on_its_pty ? transport::LinkSpec{transport::PtyPathLink{hilemu->device()}} : spec;
  auto endpoint = transport::open_link(client);
  if (!endpoint) {
    std::fprintf(stderr, "hilbench conform: %s\n", endpoint.error().message.c_str());
    return kExitBadInput;
  }
  const auto result = conformance::run_conformance(**endpoint, {}, std::cout);
  endpoint->reset();
  const hilemu_client::HilemuExit exit = hilemu->stop();
  if (!exit.clean() || !result.ok()) {
    std::fprintf(stderr, "hilbench conform: hilemu (%s) ended with %s; its standard error:\n%s",
                 hilemu->command_line().c_str(), exit.describe().c_str(),
                 hilemu->stderr_tail().c_str());
  }
  return result.ok() && exit.clean() ? kExitOk : kExitFailures;
}

int run_conform(const ConformArgs& args) {
  const transport::LinkSpec spec = args.link.value_or(transport::InprocLink{});
  if (std::holds_alternative<transport::InprocLink>(spec)) {
    if (args.spawn) {
      std::fprintf(stderr, "hilbench conform: --link inproc runs the emulator in this process; "
                           "drop --spawn, or use --link pty to run hilemu as its own process\n");
      return kExitBadInput;
    }
    return conform_in_process(args);
  }
  if (args.spawn || std::holds_alternative<transport::PtySpawnLink>(spec)) {
    return conform_with_hilemu(args, spec);
  }
  return conform_over_link(spec);
}

}  // namespace

void add_conform_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<ConformArgs>();
  CLI::App* cmd = app.add_subcommand(
      "conform",
      "Run the protocol conformance suite against a firmware endpoint: the emulator in-process, "
      "hilemu over a pty or vcan (started by the bench or already running), or a real board on "
      "a serial port. Exit 0 all passed, 1 failures, 2 usage or configuration errors. On a real "
      "robot, lift the wheels: motor 0 is driven with small duties.");
  add_link_option(*cmd, args->link,
                  "inproc, pty (the bench starts hilemu on a new pty), pty:PATH, "
                  "serial:DEVICE@BAUD or can:IFACE (default inproc)");
  hil::cli::add_plant_option(*cmd, args->plant_file,
                             "the emulator the bench runs (inproc, pty, --spawn)");
  cmd->add_flag("--spawn", args->spawn,
                "with --link can:IFACE: start hilemu on that interface for the run and stop it "
                "afterwards (--link pty always does)");
  hil::cli::add_hilemu_option(*cmd, args->hilemu_path);
  cmd->add_option("--inproc-medium", args->inproc_medium,
                  "what the in-process emulator speaks: serial or can (default serial)")
      ->check(CLI::IsMember({"serial", "can"}));
  hil::cli::add_seed_option(*cmd, args->seed);
  cmd->callback([args, &exit_code] { exit_code = run_conform(*args); });
}

}  // namespace hil::bench::app
