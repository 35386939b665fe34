#pragma once
// The plant served to the firmware core on the STM32 image in QEMU (stm32/pil): it answers the
// image's plant-channel requests (hil/emulator/firmware/plant_exchange.hpp) from the plant,
// holds the simulated present, keeps the MCU faults the control channel sets until the image
// collects them with its next advance, and sums what each firmware event cost on the chip.
#include <cstdint>

#include "control_target.hpp"
#include "hil/emulator/firmware/firmware_config.hpp"
#include "hil/emulator/firmware/plant_exchange.hpp"
#include "hil/emulator/plant.hpp"

namespace hil::emulator::app {

// Instructions the image executed per firmware event and per simulated millisecond.
struct FirmwareCost {
  std::uint64_t events = 0;
  std::uint64_t instructions = 0;
  std::uint32_t max_per_event = 0;
  std::uint64_t milliseconds = 0;  // complete simulated milliseconds so far
  std::uint64_t max_per_ms = 0;
};

class PilPlant final : public ControlTarget {
 public:
  PilPlant(const PlantConfig& plant, std::uint64_t seed, const firmware::FirmwareConfig& firmware);

  // The hello and every reading; the request's bridge states apply first.
  [[nodiscard]] firmware::exchange::Reply answer(const firmware::exchange::Request& request);
  // An advance request: its bridges apply, its cost is booked; returns the simulated time the
  // core asks for (never before the present).
  std::uint64_t begin_advance(const firmware::exchange::Request& request);
  // Runs the plant to t_us (not before the present).
  void advance_to(std::uint64_t t_us);
  // The reply telling the image the present has come, with the MCU faults.
  [[nodiscard]] firmware::exchange::Reply reached();

  [[nodiscard]] const FirmwareCost& cost() const { return cost_; }

  std::uint64_t now_us() const override { return now_us_; }
  Plant& plant() override { return plant_; }
  const Plant& plant() const override { return plant_; }
  void reset_firmware() override { reset_pending_ = true; }
  void set_held_in_reset(bool held) override;
  void set_link_watchdog_tripped(bool tripped) override { watchdog_tripped_ = tripped; }

 private:
  void apply_bridges(const firmware::exchange::Request& request);
  void book(std::uint32_t instructions);

  Plant plant_;
  firmware::FirmwareConfig firmware_;
  std::uint64_t now_us_ = 0;
  bool held_in_reset_ = false;
  bool watchdog_tripped_ = false;
  bool reset_pending_ = false;
  FirmwareCost cost_;
  std::uint64_t last_event_us_ = 0;   // the event the next booked cost belongs to
  std::uint64_t open_ms_ = 0;         // the simulated millisecond being summed
  std::uint64_t open_ms_instructions_ = 0;
};

}  // namespace hil::emulator::app
