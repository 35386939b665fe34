#pragma once
// The firmware core's Hardware in the processor-in-the-loop image: the host link is the board's
// own USART driver on USART1 (QEMU connects it to a pty); the plant (bridges, ADCs, IMU, sensor
// ports) and the clock are behind the plant channel. micros() is the plant's present as the last
// advance reported it, so simulated time is the plant's. CAN is not offered: QEMU does not model
// bxCAN.
#include <array>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/emulator/firmware/plant_exchange.hpp"
#include "hil/stm32/drivers/usart.hpp"
#include "plant_link.hpp"

namespace hil::stm32::pil {

class PilHardware final : public emulator::firmware::Hardware {
 public:
  PilHardware(PlantLink& plant, drivers::Usart& usart) : plant_(plant), usart_(usart) {}

  // A request carrying the bridges as the core last set them.
  emulator::firmware::exchange::Request request(emulator::firmware::exchange::Op op,
                                                std::uint8_t channel = 0) const;
  void set_now(std::uint32_t now_us) {
    now_us_ = now_us;
    sensor_ports_valid_ = false;
  }

  std::uint32_t micros() const override { return now_us_; }
  void set_bridge(std::uint8_t port, emulator::firmware::BridgeState state,
                  std::int16_t duty_counts) override;
  emulator::firmware::TerminalSample read_terminals(std::uint8_t port) override;
  std::uint16_t read_battery_adc() override;
  emulator::firmware::ImuSample read_imu() override;
  std::uint16_t read_analog(std::uint8_t channel) override;
  bool read_digital(std::uint8_t channel) override;
  std::size_t serial_read(std::uint8_t* buffer, std::size_t capacity) override;
  bool serial_write(const std::uint8_t* data, std::size_t size) override;
  bool can_receive(protocol::CanFrame& frame) override;
  bool can_send(const protocol::CanFrame& frame) override;

 private:
  emulator::firmware::exchange::Reply read(emulator::firmware::exchange::Op op,
                                           std::uint8_t channel);
  // The sensor ports of this event, fetched together on the first read (kReadSensorPorts).
  const emulator::firmware::exchange::Reply& sensor_ports();

  PlantLink& plant_;
  drivers::Usart& usart_;
  std::uint32_t now_us_ = 0;
  std::array<emulator::firmware::exchange::Bridge, emulator::firmware::kMotorPorts> bridges_{};
  emulator::firmware::exchange::Reply sensor_ports_{};
  bool sensor_ports_valid_ = false;
};

}  // namespace hil::stm32::pil
