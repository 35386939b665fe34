// hilemu: the emulated robot (plant + firmware core) as a standalone real-time process serving
// one link (pty, serial device or SocketCAN), for hosts that talk to it like to the real board.
#include <signal.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>

#include "control_channel.hpp"
#include "hil/cli/retired_flag.hpp"
#include "hil/cli/shared_options.hpp"
#include "hil/cli/whole_number.hpp"
#include "hil/emulator/emulator.hpp"
#include "hil/transport/link_spec.hpp"
#include "link_pump.hpp"
#include "pil_server.hpp"
#include "plant_overrides.hpp"
#include "pty_symlink.hpp"
#include "served_link.hpp"
#include "wire_capture.hpp"

namespace {

namespace app = hil::emulator::app;
namespace transport = hil::transport;

// Exit codes: 0 clean shutdown, 1 the link failed while serving (device unplugged) or the
// capture could not be written, 2 bad arguments, plant file, device or capture file.
constexpr int kExitLinkFailed = 1;
constexpr int kExitUsage = 2;
// Upper bound of one wait, so a signal is noticed within it even when idle (the transport's
// waits resume after a signal until their deadline).
constexpr std::chrono::milliseconds kMaxSleep{10};
// Shortest wait between passes while on time: output batching of at most this, well inside the
// 5 ms telemetry period and the host's 10 ms control period.
constexpr std::chrono::milliseconds kMinWait{2};
// Simulated time one pass may run to catch up with the clock; real time beyond it is slipped.
// Ten telemetry periods: a native process descheduled on a loaded machine (measured at most
// 14 ms at a load of 14 on 2 cores) catches up in full.
constexpr std::uint64_t kMaxStepUs = 50000;

volatile sig_atomic_t g_stop_requested = 0;

// Until the next firmware event after a pass that reached the present, within
// [kMinWait, kMaxSleep].
std::chrono::milliseconds wait_before_next_pass(const hil::emulator::Emulator& emulator) {
  const auto until_next = std::chrono::ceil<std::chrono::milliseconds>(
      std::chrono::microseconds(emulator.next_event_us() - emulator.now_us()));
  return std::clamp(until_next, kMinWait, kMaxSleep);
}

void request_stop(int) { g_stop_requested = 1; }

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = request_stop;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART; a link wait still runs to its deadline, <= kMaxSleep
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

struct Options {
  std::string link = "pty";
  std::string pty_link;
  std::string plant_file;
  std::uint64_t seed = 0;
  std::uint32_t watchdog_timeout_ms = hil::emulator::firmware::kDefaultWatchdogTimeoutMs;
  bool speed_mode_at_boot = false;
  app::PlantOverrides overrides;
  std::string control = "none";
  std::uint32_t truth_period_ms = 10;
  std::string pil_channel;
  std::string pcap;
};

// What the real-time loop reports for hilemu's closing line.
struct PacingStats {
  std::uint64_t slipped_us = 0;  // real time the emulator gave up because it could not keep up
};

// Simulated time follows the steady clock from start. Between passes the process waits on the
// link until the host sends something, or until the firmware's next event but at least
// kMinWait: the firmware's timing stays exact in simulated time, only its output leaves in
// batches, up to kMinWait after its simulated time. Each pass costs system calls, and where
// those are slow trapped calls (User-Mode Linux on a loaded machine, the vcan runs) fewer
// passes, one clock read per pass and no read after a quiet wait are what keep real time.
// A machine too slow for real time makes the emulator slip rather than fall ever further
// behind: a real board never answers late, so a bounded delay is the lesser deviation.
// With a control channel, the emulator stops exactly at every truth record's time on the way,
// and faults it receives apply from the present on.
transport::Status run_real_time(hil::emulator::Emulator& emulator, app::LinkPump& pump,
                                transport::Endpoint& endpoint, app::ControlChannel* control,
                                PacingStats& stats) {
  app::EmulatorTarget target(emulator);
  const auto start = std::chrono::steady_clock::now();
  bool readable = true;  // the host may have written before the first pass
  while (g_stop_requested == 0) {
    if (readable) {
      if (auto received = pump.receive(emulator); !received) return received;
    }
    const auto real_us = static_cast<std::uint64_t>(
        std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::steady_clock::now() -
                                                              start)
            .count());
    const std::uint64_t now_us = real_us - stats.slipped_us;
    const std::uint64_t reachable_us = emulator.now_us() + kMaxStepUs;
    if (now_us > reachable_us) {
      if (stats.slipped_us == 0) {
        std::cerr << "hilemu: this machine cannot run the emulator in real time now (too "
                     "loaded, or a slow virtual machine); it slips behind real time, so rates "
                     "and timeouts a host measures will be off\n";
      }
      stats.slipped_us += now_us - reachable_us;
    }
    const std::uint64_t target_us = std::min(now_us, reachable_us);
    // The control input is read once per truth period, not every pass: each read is a system
    // call, a slow trap inside User-Mode Linux; faults apply within one truth period.
    if (control != nullptr &&
        !control->run_to(target_us, target, [&](std::uint64_t t_us) { emulator.advance_to(t_us); })) {
      std::cerr << "hilemu: the controller closed the control channel; stopping\n";
      break;
    }
    emulator.advance_to(target_us);
    if (auto sent = pump.transmit(emulator); !sent) return sent;
    if (readable) {
      // Host input reaches the firmware at its next event (at most one BEMF slot away): the
      // pass at that moment sends the answer, as a board's link interrupt would, instead of
      // one kMinWait later. This is what keeps the command round trip under a millisecond.
      std::this_thread::sleep_until(
          start + std::chrono::microseconds(emulator.next_event_us() + stats.slipped_us));
      readable = false;
      continue;
    }
    auto waited = endpoint.wait_readable(wait_before_next_pass(emulator));
    if (!waited) return waited.error();
    readable = *waited;
  }
  return transport::Done{};
}

hil::emulator::firmware::FirmwareConfig firmware_config(const Options& options) {
  hil::emulator::firmware::FirmwareConfig firmware;
  firmware.watchdog_timeout_ms = options.watchdog_timeout_ms;
  firmware.speed_mode_at_boot = options.speed_mode_at_boot;
  return firmware;
}

// Serves the plant to the firmware image in QEMU over the plant channel, until a signal.
int serve_pil(const Options& options) {
  hil::emulator::PlantConfig plant = hil::emulator::load_plant_config(options.plant_file);
  app::apply_overrides(options.overrides, plant);
  install_signal_handlers();
  std::optional<app::ControlChannel> control;
  if (options.control == "stdio") {
    control.emplace(STDIN_FILENO, STDOUT_FILENO, options.truth_period_ms * 1000ULL);
  }
  const app::PilOptions pil{options.pil_channel, options.seed, firmware_config(options)};
  return app::serve_pil(pil, plant, control ? &*control : nullptr, g_stop_requested);
}

// Opens the link (and the --pty-link symlink), builds the emulator and serves until a signal.
int serve(const Options& options, const transport::LinkSpec& spec) {
  hil::emulator::PlantConfig plant = hil::emulator::load_plant_config(options.plant_file);
  app::apply_overrides(options.overrides, plant);
  auto link = app::open_served_link(spec);
  if (!link) {
    std::cerr << "hilemu: " << link.error().message << '\n';
    return kExitUsage;
  }
  std::optional<app::PtySymlink> symlink;
  if (!options.pty_link.empty()) {
    auto created = app::PtySymlink::create(options.pty_link, link->device);
    if (!created) {
      std::cerr << "hilemu: " << created.error().message << '\n';
      return kExitUsage;
    }
    symlink.emplace(std::move(created).value());
  }
  std::unique_ptr<app::WireCapture> capture;
  if (!options.pcap.empty()) {
    auto opened = app::WireCapture::open(options.pcap);
    if (!opened) {
      std::cerr << "hilemu: " << opened.error().message << '\n';
      return kExitUsage;
    }
    capture = std::move(opened).value();
  }
  app::LinkPump pump(*link->endpoint, capture.get());
  hil::emulator::firmware::FirmwareConfig firmware = firmware_config(options);
  firmware.link = pump.link_kind();
  hil::emulator::Emulator emulator(plant, firmware, options.seed);

  // Before the ready line: a client may send SIGTERM as soon as it has read it.
  install_signal_handlers();
  std::cout << link->device << std::endl;  // the first line, flushed: clients wait for it
  std::optional<app::ControlChannel> control;
  if (options.control == "stdio") {
    control.emplace(STDIN_FILENO, STDOUT_FILENO, options.truth_period_ms * 1000ULL);
  }
  PacingStats pacing;
  const transport::Status served =
      run_real_time(emulator, pump, *link->endpoint, control ? &*control : nullptr, pacing);
  std::cerr << "hilemu: stopped after " << emulator.now_us() / 1000U << " ms; "
            << pump.dropped() << " writes or frames the host did not take; slipped "
            << pacing.slipped_us / 1000U << " ms behind real time\n";
  if (control) {
    std::cerr << "hilemu: control channel: " << control->dropped_records()
              << " truth records the controller had no room for, "
              << control->rejected_records() << " records refused\n";
  }
  if (capture && !capture->finish()) {
    std::cerr << "hilemu: --pcap " << capture->path() << ": writing the capture failed (disk full?); it is incomplete\n";
    return kExitLinkFailed;
  }
  if (!served) {
    std::cerr << "hilemu: " << served.error().message << '\n';
    return kExitLinkFailed;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"hilemu: the emulated STM32 motor controller and robot plant, in real time, "
               "serving one link"};
  Options options;
  cli.add_option("--link", options.link,
                 "pty | can:IFACE | serial:DEVICE@BAUD (pty prints the slave device path as "
                 "the first line of stdout)")
      ->type_name("SPEC")
      ->capture_default_str();
  cli.add_option("--pty-link", options.pty_link,
                 "with --link pty: also create this symlink to the slave device")
      ->type_name("PATH");
  hil::cli::add_plant_option(cli, options.plant_file,
                             "what this process emulates (--map and --wire change it)")
      ->required();
  hil::cli::retire_flag(cli, {"--robot", "--plant", "the emulator's plant file"});
  hil::cli::add_seed_option(cli, options.seed);
  cli.add_option("--watchdog-timeout-ms", options.watchdog_timeout_ms,
                 "link watchdog timeout until the host's Heartbeat sets one")
      ->capture_default_str()
      ->transform(hil::cli::whole_number(20U, hil::emulator::firmware::kMaxWatchdogTimeoutMs));
  cli.add_flag("--speed-mode-at-boot", options.speed_mode_at_boot,
               "start with Speed Mode (BEMF disabled) on, as a board configured so");
  cli.add_option("--map", options.overrides.map_file,
                 "map file replacing the plant file's map, e.g. fixtures/maps/open_floor.yaml")
      ->type_name("FILE");
  cli.add_option("--wire", options.overrides.wires,
                 "repeated: replaces the plant's wiring as a whole; wheels by index "
                 "(differential 0 left, 1 right; mecanum 0 front-left, 1 front-right, "
                 "2 back-left, 3 back-right)")
      ->type_name("PORT:WHEEL[:reversed]");
  cli.add_option("--control", options.control,
                 "stdio: a control channel on stdin/stdout after the first line (JSON lines: "
                 "ground-truth records out, plant faults and firmware resets in; hilemu stops "
                 "when stdin closes); see docs/hilemu-control.md")
      ->check(CLI::IsMember({"none", "stdio"}))
      ->capture_default_str();
  cli.add_option("--truth-period-ms", options.truth_period_ms,
                 "with --control stdio: simulated time between ground-truth records")
      ->transform(hil::cli::whole_number(1U, 1000U))
      ->capture_default_str();
  cli.add_option("--pil-channel", options.pil_channel,
                 "serve the plant to the firmware image running in QEMU (stm32/pil) instead of "
                 "serving a link: creates the FIFOs DIR/to_plant and DIR/to_firmware, prints DIR "
                 "as the first line, and paces the image's simulated time to the wall clock; "
                 "the host talks to QEMU's USART1. See docs/firmware-board.md")
      ->check(CLI::ExistingDirectory);
  cli.add_option("--pcap", options.pcap,
                 "write the link's traffic, both directions, to this pcapng file (Wireshark, "
                 "tshark with share/hilbench/wireshark/hilbench.lua; docs/wireshark.md), time "
                 "since hilemu began serving")
      ->type_name("FILE");
  cli.footer("Exit status: 0 stopped by SIGINT/SIGTERM (or, with --control stdio, stdin closed), "
             "1 the link failed while serving or the --pcap file could not be written, "
             "2 bad arguments, plant file or device.");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::CallForHelp& help) {
    return cli.exit(help);
  } catch (const CLI::ParseError& error) {
    std::cerr << "hilemu: " << error.what() << "; see hilemu --help\n";
    return kExitUsage;
  }

  if (!options.pil_channel.empty()) {
    if (cli.get_option("--link")->count() > 0 || !options.pty_link.empty() || !options.pcap.empty()) {
      std::cerr << "hilemu: --pil-channel serves the plant, not a link: drop --link, --pty-link "
                   "and --pcap (the host connects to QEMU's USART1)\n";
      return kExitUsage;
    }
    try {
      return serve_pil(options);
    } catch (const std::runtime_error& failure) {
      std::cerr << "hilemu: " << failure.what() << '\n';
      return kExitUsage;
    }
  }
  const auto spec = transport::parse_link_spec(options.link);
  if (!spec) {
    std::cerr << "hilemu: --link: " << spec.error().message << "; " << app::kServedLinkForms
              << '\n';
    return kExitUsage;
  }
  if (!options.pty_link.empty() && !std::holds_alternative<transport::PtySpawnLink>(*spec)) {
    std::cerr << "hilemu: --pty-link only applies to --link pty; drop it or use --link pty\n";
    return kExitUsage;
  }
  try {
    return serve(options, *spec);
  } catch (const std::runtime_error& failure) {  // the plant file: says where and what to do
    std::cerr << "hilemu: " << failure.what() << '\n';
    return kExitUsage;
  }
}
