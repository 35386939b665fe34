#pragma once
// A 2S LiPo class pack as an open-circuit voltage behind an internal resistance. The load
// current is the previous interval's (the pack responds far faster than the motors), which
// breaks the algebraic loop between pack voltage and motor current without iterating.
#include "hil/emulator/plant/config.hpp"
#include "hil/emulator/plant/faults.hpp"

namespace hil::emulator::plant {

class Battery {
 public:
  explicit Battery(const BatteryConfig& config) : config_(config) {}

  double terminal_v(const PlantFaults& faults) const {
    const double resistance_ohm =
        config_.internal_resistance_ohm + faults.battery_extra_resistance_ohm;
    const double open_v = config_.open_circuit_v - faults.battery_voltage_drop_v;
    const double loaded_v = open_v - resistance_ohm * load_current_a_;
    return loaded_v > 0.0 ? loaded_v : 0.0;
  }

  void set_load(double motors_current_a) {
    load_current_a_ = config_.quiescent_current_a + motors_current_a;
  }
  double load_current_a() const { return load_current_a_; }

  template <typename Hasher>
  void hash_into(Hasher& hasher) const {
    hasher.add(load_current_a_);
  }

 private:
  BatteryConfig config_;
  double load_current_a_ = config_.quiescent_current_a;
};

}  // namespace hil::emulator::plant
