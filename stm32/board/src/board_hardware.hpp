#pragma once
// The firmware core's Hardware on the real board: TIM2 for micros(), the H-bridge PWM, the ADCs,
// the IMU, and the host link on USART1 or CAN1.
#include "hil/emulator/firmware/hardware.hpp"
#include "hil/stm32/drivers/usart.hpp"

namespace hil::stm32::board {

class BoardHardware final : public emulator::firmware::Hardware {
 public:
  explicit BoardHardware(drivers::Usart& usart) : usart_(usart) {}

  std::uint32_t micros() const override;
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
  drivers::Usart& usart_;
};

}  // namespace hil::stm32::board
