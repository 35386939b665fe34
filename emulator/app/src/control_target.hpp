#pragma once
// What hilemu's control channel observes and drives: the plant (ground truth and plant faults),
// the simulated present, and the MCU faults. The in-process emulator is one; the plant serving
// the STM32 image in QEMU (pil_plant.hpp) is the other, so both take the same records.
#include <cstdint>

#include "hil/emulator/emulator.hpp"
#include "hil/emulator/plant.hpp"

namespace hil::emulator::app {

class ControlTarget {
 public:
  virtual std::uint64_t now_us() const = 0;
  virtual Plant& plant() = 0;
  virtual const Plant& plant() const = 0;
  virtual void reset_firmware() = 0;
  virtual void set_held_in_reset(bool held) = 0;
  virtual void set_link_watchdog_tripped(bool tripped) = 0;

 protected:
  ~ControlTarget() = default;
};

// The in-process emulator as a control target.
class EmulatorTarget final : public ControlTarget {
 public:
  explicit EmulatorTarget(Emulator& emulator) : emulator_(emulator) {}
  std::uint64_t now_us() const override { return emulator_.now_us(); }
  Plant& plant() override { return emulator_.plant(); }
  const Plant& plant() const override { return emulator_.plant(); }
  void reset_firmware() override { emulator_.reset_firmware(); }
  void set_held_in_reset(bool held) override { emulator_.set_held_in_reset(held); }
  void set_link_watchdog_tripped(bool tripped) override {
    emulator_.set_link_watchdog_tripped(tripped);
  }

 private:
  Emulator& emulator_;
};

}  // namespace hil::emulator::app
