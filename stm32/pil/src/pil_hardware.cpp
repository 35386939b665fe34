#include "pil_hardware.hpp"

namespace hil::stm32::pil {

namespace fw = emulator::firmware;
namespace ex = emulator::firmware::exchange;

ex::Request PilHardware::request(ex::Op op, std::uint8_t channel) const {
  ex::Request request;
  request.op = op;
  request.channel = channel;
  request.bridges = bridges_;
  return request;
}

ex::Reply PilHardware::read(ex::Op op, std::uint8_t channel) {
  return plant_.exchange(request(op, channel));
}

void PilHardware::set_bridge(std::uint8_t port, fw::BridgeState state, std::int16_t duty_counts) {
  if (port < fw::kMotorPorts) {
    bridges_[port] = {state, duty_counts};
  }
}

fw::TerminalSample PilHardware::read_terminals(std::uint8_t port) {
  return read(ex::Op::kReadTerminals, port).terminals;
}

std::uint16_t PilHardware::read_battery_adc() { return read(ex::Op::kReadBattery, 0).counts; }

fw::ImuSample PilHardware::read_imu() { return read(ex::Op::kReadImu, 0).imu; }

const ex::Reply& PilHardware::sensor_ports() {
  if (!sensor_ports_valid_) {
    sensor_ports_ = read(ex::Op::kReadSensorPorts, 0);
    sensor_ports_valid_ = true;
  }
  return sensor_ports_;
}

std::uint16_t PilHardware::read_analog(std::uint8_t channel) {
  return channel < fw::kAnalogPorts ? sensor_ports().analog[channel] : 0;
}

bool PilHardware::read_digital(std::uint8_t channel) {
  return channel < fw::kDigitalPorts && ((sensor_ports().digital_bits >> channel) & 1U) != 0U;
}

std::size_t PilHardware::serial_read(std::uint8_t* buffer, std::size_t capacity) {
  return usart_.read(buffer, capacity);
}

bool PilHardware::serial_write(const std::uint8_t* data, std::size_t size) {
  return usart_.write(data, size);
}

bool PilHardware::can_receive(protocol::CanFrame&) { return false; }

bool PilHardware::can_send(const protocol::CanFrame&) { return false; }

}  // namespace hil::stm32::pil
