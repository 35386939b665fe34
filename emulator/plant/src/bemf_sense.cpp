#include "bemf_sense.hpp"

#include "adc.hpp"

namespace hil::emulator::plant {
namespace {
constexpr std::uint64_t kNoiseStream = 0x42454D46;   // "BEMF"
constexpr std::uint64_t kSpreadStream = 0x53505244;  // "SPRD"
}  // namespace

BemfSense::BemfSense(const BemfSenseConfig& config, std::uint64_t seed)
    : config_(config), rng_(seed, kNoiseStream) {
  Rng spread(seed, kSpreadStream);
  for (std::uint8_t port = 0; port < firmware::kMotorPorts; ++port) {
    gain_[port] = 1.0 + config.gain_spread * spread.gaussian();
    offset_counts_[port] =
        config.offset_counts_min + (config.offset_counts_max - config.offset_counts_min) * spread.uniform();
  }
}

std::uint16_t BemfSense::terminal_counts(double lead_v, std::uint8_t port, double offset,
                                         double sigma) {
  const double pin_v = lead_v / config_.divider * gain_[port];
  return adc_counts(pin_v, offset + sigma * rng_.gaussian());
}

firmware::TerminalSample BemfSense::sample(std::uint8_t port, const LeadVoltages& leads,
                                           double noise_scale, double extra_glitch_probability) {
  const double sigma = config_.noise_counts * noise_scale;
  // The standstill offset sits on the high-side input, as an amplifier offset would.
  firmware::TerminalSample sample{terminal_counts(leads.a_v, port, offset_counts_[port], sigma),
                                  terminal_counts(leads.b_v, port, 0.0, sigma)};
  const double glitch_probability = config_.glitch_probability + extra_glitch_probability;
  if (glitch_probability > 0.0 && rng_.uniform() < glitch_probability) {
    const auto garbage = static_cast<std::uint16_t>(rng_.next_u64() % (firmware::kAdcFullScaleCounts + 1U));
    if ((rng_.next_u64() & 1U) != 0U) {
      sample.high_counts = garbage;
    } else {
      sample.low_counts = garbage;
    }
  }
  return sample;
}

}  // namespace hil::emulator::plant
