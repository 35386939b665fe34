#pragma once
// A fake board for firmware-core tests: a settable clock, a log of every H-bridge write, and a
// first-order motor per port whose back-EMF the ADC reads, so closed-loop modes have something
// to regulate. Deliberately simple: the real plant is tested in tests/unit/emulator/plant.
#include <cstdint>
#include <deque>
#include <vector>

#include "hil/emulator/firmware/hardware.hpp"

namespace hil::emulator::firmware::test {

struct BridgeWrite {
  std::uint32_t at_us;
  std::uint8_t port;
  BridgeState state;
  std::int16_t duty_counts;
};

class FakeHardware : public Hardware {
 public:
  // Steady-state BEMF counts per duty count when driven, and the motor time constants.
  static constexpr double kCountsPerDuty = 1400.0 / 339.0;  // ~1400 counts at 85 % duty
  static constexpr double kDriveTauS = 0.05;
  static constexpr double kCoastTauS = 0.5;
  static constexpr double kBrakeTauS = 0.02;
  static constexpr std::int32_t kMidScale = 2048;

  std::uint32_t micros() const override { return now_us; }
  void set_bridge(std::uint8_t port, BridgeState state, std::int16_t duty_counts) override {
    bridges[port] = BridgeWrite{now_us, port, state, duty_counts};
    writes.push_back(bridges[port]);
  }
  TerminalSample read_terminals(std::uint8_t port) override {
    terminal_reads.push_back(now_us);
    double value = speed_counts[port] + offset_counts[port];
    if (!glitches.empty()) {
      value = glitches.front();
      glitches.pop_front();
    }
    const auto half = static_cast<std::int32_t>(value / 2.0);
    return TerminalSample{static_cast<std::uint16_t>(kMidScale + half),
                          static_cast<std::uint16_t>(kMidScale - (static_cast<std::int32_t>(value) - half))};
  }
  std::uint16_t read_battery_adc() override { return battery_adc; }
  ImuSample read_imu() override {
    imu_reads.push_back(now_us);
    return imu;
  }
  std::uint16_t read_analog(std::uint8_t channel) override { return analog[channel]; }
  bool read_digital(std::uint8_t channel) override { return ((digital_mask >> channel) & 1U) != 0; }
  std::size_t serial_read(std::uint8_t* buffer, std::size_t capacity) override {
    std::size_t n = 0;
    while (n < capacity && !serial_in.empty()) {
      buffer[n++] = serial_in.front();
      serial_in.pop_front();
    }
    return n;
  }
  bool serial_write(const std::uint8_t* data, std::size_t size) override {
    serial_out.insert(serial_out.end(), data, data + size);
    return true;
  }
  bool can_receive(hil::protocol::CanFrame& frame) override {
    if (can_in.empty()) {
      return false;
    }
    frame = can_in.front();
    can_in.pop_front();
    return true;
  }
  bool can_send(const hil::protocol::CanFrame& frame) override {
    can_out.push_back(frame);
    return true;
  }

  // Moves the clock and the fake motors forward by exactly dt_us, in steps of at most 10 us.
  void advance(std::uint32_t dt_us) {
    while (dt_us > 0) {
      const std::uint32_t step_us = dt_us < 10 ? dt_us : 10;
      for (std::uint8_t port = 0; port < kMotorPorts; ++port) {
        step_motor(port, step_us * 1e-6);
      }
      now_us += step_us;
      dt_us -= step_us;
    }
  }

  // Lockstep like the emulator assembly: advance exactly to each event of `core`, then service.
  template <typename Core>
  void run(Core& core, std::uint32_t duration_us) {
    const std::uint32_t end_us = now_us + duration_us;
    for (;;) {
      const std::uint32_t next_us = core.next_event_us();
      const bool event_first = static_cast<std::int32_t>(next_us - end_us) <= 0;
      const std::uint32_t target_us = event_first ? next_us : end_us;
      if (static_cast<std::int32_t>(target_us - now_us) > 0) {
        advance(target_us - now_us);
      }
      if (!event_first) {
        return;
      }
      core.service();
    }
  }

  std::uint32_t now_us = 0;
  BridgeWrite bridges[kMotorPorts] = {};
  std::vector<BridgeWrite> writes;
  std::vector<std::uint32_t> terminal_reads;
  std::vector<std::uint32_t> imu_reads;
  double speed_counts[kMotorPorts] = {};
  double offset_counts[kMotorPorts] = {};
  bool stalled[kMotorPorts] = {};  // a jammed wheel: its motor never turns, whatever the drive
  std::deque<double> glitches;  // replace the next terminal readings, one each
  std::uint16_t battery_adc = 2400;
  ImuSample imu{};
  std::uint16_t analog[kAnalogPorts] = {};
  std::uint16_t digital_mask = 0;
  std::deque<std::uint8_t> serial_in;
  std::vector<std::uint8_t> serial_out;
  std::deque<hil::protocol::CanFrame> can_in;
  std::vector<hil::protocol::CanFrame> can_out;

 private:
  void step_motor(std::uint8_t port, double dt_s) {
    if (stalled[port]) {
      speed_counts[port] = 0.0;
      return;
    }
    const BridgeWrite& bridge = bridges[port];
    double target = 0.0;
    double tau = kCoastTauS;
    if (bridge.state == BridgeState::kDrive) {
      target = kCountsPerDuty * bridge.duty_counts;
      tau = kDriveTauS;
    } else if (bridge.state == BridgeState::kShortBrake) {
      tau = kBrakeTauS;
    }
    speed_counts[port] += (target - speed_counts[port]) * dt_s / tau;
  }
};

}  // namespace hil::emulator::firmware::test
