#include "hil/bench/faults/engine.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "hil/bench/common/overloaded.hpp"

namespace hil::bench::faults {
namespace {

using common::Overloaded;

void add_plant_fault(PlantFaultState& s, const PlantFault& fault) {
  std::visit(Overloaded{
                 [&](const PortsSwapped& f) {
                   std::swap(s.port_permutation[f.port_a], s.port_permutation[f.port_b]);
                 },
                 [&](const MotorReversed& f) { s.motor_reversed[f.port] = true; },
                 [&](const WheelBlocked& f) { s.wheel_blocked[f.wheel] = true; },
                 [&](const MotorDead& f) { s.motor_dead[f.port] = true; },
                 [&](const BemfGlitches& f) {
                   s.bemf_glitch_probability =
                       1.0 - (1.0 - s.bemf_glitch_probability) * (1.0 - f.probability_per_sample);
                 },
                 [&](const NoiseScale& f) { s.noise_scale *= f.factor; },
                 [&](const ImuBias& f) { s.imu_yaw_rate_bias_rad_s += f.yaw_rate_bias_rad_s; },
                 [&](const ImuSignError&) { s.imu_yaw_sign_error = true; },
                 [&](const BatterySag& f) {
                   s.battery_voltage_drop_v += f.voltage_drop_v;
                   s.battery_extra_resistance_ohm += f.extra_resistance_ohm;
                 },
                 [&](const LowFrictionPatch&) { s.low_friction_patches_enabled = true; },
             },
             fault);
}

bool schedules_patches(const FaultTimeline& timeline) {
  for (const FaultEntry& e : timeline) {
    const auto* plant = std::get_if<PlantFault>(&e.spec);
    if (plant != nullptr && std::holds_alternative<LowFrictionPatch>(*plant)) {
      return true;
    }
  }
  return false;
}

void check_timeline(const FaultTimeline& timeline, const FaultLinks& links) {
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    const FaultSpec& spec = timeline[i].spec;
    const std::string where =
        "fault " + std::to_string(i) + " (" + std::string(fault_kind_name(spec)) + "): ";
    if (auto problem = validation_error(spec)) {
      throw std::invalid_argument(where + *problem);
    }
    if (std::holds_alternative<LinkFault>(spec) &&
        (links.host_to_fw == nullptr || links.fw_to_host == nullptr)) {
      throw std::invalid_argument(where +
                                  "a link fault needs the link's fault channels; give both "
                                  "directions to the fault engine");
    }
  }
}

}  // namespace

PlantFaultState plant_fault_state(const FaultTimeline& timeline, const FaultScheduler& scheduler) {
  PlantFaultState state;
  state.low_friction_patches_enabled = !schedules_patches(timeline);
  for (std::size_t i = 0; i < timeline.size(); ++i) {
    const auto* plant = std::get_if<PlantFault>(&timeline[i].spec);
    if (plant != nullptr && scheduler.is_active(i)) {
      add_plant_fault(state, *plant);
    }
  }
  return state;
}

FaultEngine::FaultEngine(FaultTimeline timeline, std::uint64_t scenario_seed, FaultApplier& applier,
                         FaultLinks links)
    : scheduler_((check_timeline(timeline, links), std::move(timeline))),
      seed_(scenario_seed),
      applier_(applier),
      links_(links) {
  plant_state_ = plant_fault_state(scheduler_.timeline(), scheduler_);
  applier_.apply(plant_state_);
  applier_.apply(firmware_state_);
}

void FaultEngine::step_started(std::string_view name, std::uint64_t t_us) {
  scheduler_.step_started(name, t_us);
}

std::vector<FaultEvent> FaultEngine::advance_to(std::uint64_t t_us) {
  return apply(scheduler_.advance_to(t_us));
}

std::vector<FaultEvent> FaultEngine::finish(std::uint64_t t_us) {
  return apply(scheduler_.finish(t_us));
}

void FaultEngine::apply_link(std::size_t index, const LinkFault& fault, const FaultEvent& event) {
  const auto toggle = [&](LinkFaultTarget& target, std::uint64_t stream) {
    if (event.transition == FaultTransition::kActivated) {
      target.activate(index, fault.kind, FaultRng::for_fault(seed_, index, stream), event.at_us);
    } else {
      target.deactivate(index, event.at_us);
    }
  };
  if (fault.direction != LinkDirection::kFirmwareToHost) {
    toggle(*links_.host_to_fw, kHostToFirmwareStream);
  }
  if (fault.direction != LinkDirection::kHostToFirmware) {
    toggle(*links_.fw_to_host, kFirmwareToHostStream);
  }
}

std::vector<FaultEvent> FaultEngine::apply(std::vector<FaultEvent> events) {
  if (events.empty()) {
    return events;
  }
  bool plant_changed = false;
  for (const FaultEvent& event : events) {
    const FaultSpec& spec = scheduler_.timeline()[event.fault_index].spec;
    if (const auto* link = std::get_if<LinkFault>(&spec)) {
      apply_link(event.fault_index, *link, event);
    } else if (std::holds_alternative<PlantFault>(spec)) {
      plant_changed = true;
    } else if (event.transition == FaultTransition::kActivated &&
               std::holds_alternative<FirmwareReset>(std::get<FirmwareFault>(spec))) {
      ++resets_;
    }
  }
  if (plant_changed) {
    PlantFaultState next = plant_fault_state(scheduler_.timeline(), scheduler_);
    if (next != plant_state_) {
      plant_state_ = next;
      applier_.apply(plant_state_);
    }
  }
  FirmwareFaultState next_fw;
  next_fw.resets = resets_;
  for (std::size_t i = 0; i < scheduler_.timeline().size(); ++i) {
    const auto* fw = std::get_if<FirmwareFault>(&scheduler_.timeline()[i].spec);
    if (fw != nullptr && scheduler_.is_active(i)) {
      next_fw.held_in_reset |= std::holds_alternative<FirmwareReset>(*fw);
      next_fw.link_watchdog_tripped |= std::holds_alternative<WatchdogTrip>(*fw);
    }
  }
  if (next_fw != firmware_state_) {
    firmware_state_ = next_fw;
    applier_.apply(firmware_state_);
  }
  return events;
}

}  // namespace hil::bench::faults
