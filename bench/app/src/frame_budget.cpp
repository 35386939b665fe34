#include "frame_budget.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "command.hpp"
#include "hil/cli/whole_number.hpp"
#include "hil/protocol/budget.hpp"
#include "hil/protocol/descriptor.hpp"

namespace hil::bench::app {
namespace {

// The ceiling: at most half of a link for the default rates, leaving room for bursts,
// retries and diagnostics.
constexpr double kHeadroomLimit = 0.5;

struct BudgetOptions {
  std::uint32_t baud = 1000000;
  std::uint32_t can_bitrate = 1000000;
};

const char* verdict(double utilisation) {
  return utilisation <= kHeadroomLimit ? "within 50 %" : "OVER 50 %";
}

void print_serial(std::span<const protocol::RateEntry> rates, std::uint32_t baud) {
  const protocol::SerialLoad load = protocol::serial_load(rates, baud);
  std::printf("serial %7u baud 8N1  host->firmware %9.0f bit/s %6.1f %% (%s)   firmware->host %9.0f bit/s %6.1f %% (%s)\n",
              baud, load.host_to_firmware.bits_per_s, 100.0 * load.host_to_firmware.utilisation,
              verdict(load.host_to_firmware.utilisation), load.firmware_to_host.bits_per_s,
              100.0 * load.firmware_to_host.utilisation, verdict(load.firmware_to_host.utilisation));
  const double worst = std::max(load.host_to_firmware.utilisation, load.firmware_to_host.utilisation);
  if (worst > kHeadroomLimit) {
    std::printf("  needs %.0f baud for 50 %%; at %u baud all rates must scale to %.0f %% (e.g. motor "
                "telemetry %.0f Hz instead of 200 Hz)\n",
                worst / kHeadroomLimit * baud, baud, 100.0 * kHeadroomLimit / worst,
                200.0 * kHeadroomLimit / worst);
  }
}

int run_budget(const BudgetOptions& options) {
  protocol::RateEntry rates[protocol::kMessageCount];
  const std::size_t n = protocol::default_rates(rates);
  const std::span<const protocol::RateEntry> defaults(rates, n);
  std::printf("Budget rates (protocol/SPEC.md; each serial message alone in a frame, CAN with worst-case stuffing):\n");
  std::printf("  %-16s %-16s %9s %9s %13s %13s\n", "message", "direction", "rate Hz", "x count", "serial bytes",
              "CAN bits");
  for (const protocol::RateEntry& entry : defaults) {
    const protocol::MessageDescriptor* message = protocol::find_message(entry.id);
    if (message == nullptr) {
      continue;  // default_rates() only lists table ids; nothing to print otherwise
    }
    const protocol::MessageDescriptor& m = *message;
    std::printf("  %-16.*s %-16s %9.1f %9u %13zu %13u\n", static_cast<int>(m.name.size()), m.name.data(),
                m.direction == protocol::Direction::HostToFirmware ? "host->firmware" : "firmware->host",
                entry.rate_hz, unsigned{entry.instances}, protocol::serial_wire_bytes_single(m.payload_bytes),
                protocol::can_frame_bits_worst_case(m.payload_bytes + 1U));
  }
  print_serial(defaults, options.baud);
  if (options.baud != 115200U) {
    print_serial(defaults, 115200U);
  }
  const protocol::LoadFigure can = protocol::can_load(defaults, options.can_bitrate);
  std::printf("CAN    %7u bit/s (shared bus)      %9.0f bit/s %6.1f %% (%s)\n", options.can_bitrate, can.bits_per_s,
              100.0 * can.utilisation, verdict(can.utilisation));
  return kExitOk;
}

}  // namespace

void add_frame_budget_command(CLI::App& frame, int& exit_code) {
  auto options = std::make_shared<BudgetOptions>();
  CLI::App* budget = frame.add_subcommand(
      "budget",
      "Link utilisation of the default message rates: serial 8N1 per direction and the shared CAN bus "
      "with worst-case bit stuffing, against the 50 % ceiling; always also shows 115200 baud.");
  budget->add_option("--baud", options->baud, "serial baud rate")
      ->transform(hil::cli::whole_number(1200U, 100000000U))->capture_default_str();
  budget->add_option("--can-bitrate", options->can_bitrate, "CAN bitrate in bit/s")
      ->transform(hil::cli::whole_number(10000U, 1000000U))->capture_default_str();
  budget->callback([options, &exit_code] { exit_code = run_budget(*options); });
}

}  // namespace hil::bench::app
