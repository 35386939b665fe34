#include "board_hardware.hpp"

#include "hil/stm32/board/board.hpp"
#include "hil/stm32/drivers/adc.hpp"
#include "hil/stm32/drivers/bxcan.hpp"
#include "hil/stm32/drivers/gpio.hpp"
#include "hil/stm32/drivers/hbridge.hpp"
#include "hil/stm32/drivers/micros_timer.hpp"
#include "hil/stm32/drivers/mpu9250.hpp"

namespace hil::stm32::board {

namespace fw = emulator::firmware;
using drivers::adc::Unit;

std::uint32_t BoardHardware::micros() const { return drivers::micros_timer::now_us(); }

void BoardHardware::set_bridge(std::uint8_t port, fw::BridgeState state, std::int16_t duty_counts) {
  drivers::hbridge::set(port, state, duty_counts);
}

fw::TerminalSample BoardHardware::read_terminals(std::uint8_t port) {
  if (port >= fw::kMotorPorts) {
    return {};
  }
  return {drivers::adc::convert(Unit::kAdc1, kMotorTerminals[port].high_channel),
          drivers::adc::convert(Unit::kAdc1, kMotorTerminals[port].low_channel)};
}

std::uint16_t BoardHardware::read_battery_adc() {
  return drivers::adc::convert(Unit::kAdc1, kBatteryChannel);
}

fw::ImuSample BoardHardware::read_imu() { return drivers::mpu9250::read(micros()); }

std::uint16_t BoardHardware::read_analog(std::uint8_t channel) {
  return channel < fw::kAnalogPorts ? drivers::adc::convert(Unit::kAdc3, kAnalogChannels[channel])
                                    : 0;
}

bool BoardHardware::read_digital(std::uint8_t channel) {
  // Pulled up: a closed switch pulls the pin low.
  return channel < fw::kDigitalPorts && !drivers::gpio::read({kDigitalPort, channel});
}

std::size_t BoardHardware::serial_read(std::uint8_t* buffer, std::size_t capacity) {
  return usart_.read(buffer, capacity);
}

bool BoardHardware::serial_write(const std::uint8_t* data, std::size_t size) {
  return usart_.write(data, size);
}

bool BoardHardware::can_receive(protocol::CanFrame& frame) { return drivers::bxcan::receive(frame); }

bool BoardHardware::can_send(const protocol::CanFrame& frame) { return drivers::bxcan::send(frame); }

}  // namespace hil::stm32::board
