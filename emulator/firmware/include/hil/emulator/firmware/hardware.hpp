#pragma once
// The narrow hardware boundary of the firmware core. The emulator's plant is one implementation;
// a real STM32 port (timers, H-bridge GPIO, ADC, UART/CAN peripherals) would be another. Nothing
// behind this interface may allocate or throw, so the core stays portable.
#include <cstddef>
#include <cstdint>

#include "hil/protocol/can_frame.hpp"

namespace hil::emulator::firmware {

inline constexpr std::uint8_t kMotorPorts = 4;
// PWM compare range of the real board: 0..399 at 25 kHz (399 = 99.75 % duty).
inline constexpr std::int16_t kMaxDutyCounts = 399;
inline constexpr std::uint16_t kAdcFullScaleCounts = 4095;  // 12-bit ADC against 3.3 V
// Sensor ports of the board: analog 0..7 (12-bit), digital 0..15.
inline constexpr std::uint8_t kAnalogPorts = 8;
inline constexpr std::uint8_t kDigitalPorts = 16;
// The battery reaches its ADC channel through a 1:4 divider (the plant's default
// battery.adc_divider), so full scale is 13.2 V. The divider is a board property: the firmware
// converts with this number, a plant configured with another divider reads wrong, as a
// mis-built board would.
inline constexpr std::uint32_t kBatteryAdcFullScaleMillivolts = 13200;

// State of one H-bridge, as set by the direction pins D0/D1 and the PWM compare value.
enum class BridgeState : std::uint8_t {
  kCoast,       // D0/D1 LOW/LOW: terminals floating, the motor's back-EMF is measurable
  kDrive,       // one pin HIGH: PWM at |duty_counts|, direction from the sign of duty_counts
  kShortBrake,  // HIGH/HIGH: terminals shorted, back-EMF current brakes the motor
};

// Both motor terminal voltages as the ADC sees them, 0..kAdcFullScaleCounts each.
struct TerminalSample {
  std::uint16_t high_counts = 0;
  std::uint16_t low_counts = 0;
};

// One reading of the IMU after its on-chip fusion, already in the board frame (the mounting
// sign matrix is part of the sensor model). Heading is what the MPU's fusion reports:
// degrees in [0, 360), clockwise-positive, drifting because there is no magnetometer.
struct ImuSample {
  float gyro_dps[3] = {};      // angular rate about board x, y, z, deg/s
  float accel_m_s2[3] = {};    // specific force along board x, y, z
  float heading_cw_deg = 0.0F;
};

class Hardware {
 public:
  virtual ~Hardware() = default;

  // Free-running 1 MHz counter; wraps after about 71.6 minutes, so compare with unsigned
  // subtraction only.
  virtual std::uint32_t micros() const = 0;

  // signed duty in -kMaxDutyCounts..kMaxDutyCounts; positive duty must produce positive BEMF.
  virtual void set_bridge(std::uint8_t port, BridgeState state, std::int16_t duty_counts) = 0;
  virtual TerminalSample read_terminals(std::uint8_t port) = 0;
  virtual std::uint16_t read_battery_adc() = 0;
  virtual ImuSample read_imu() = 0;
  virtual std::uint16_t read_analog(std::uint8_t channel) = 0;  // 0..kAdcFullScaleCounts
  virtual bool read_digital(std::uint8_t channel) = 0;

  // Link bytes (serial link) and frames (CAN link). Reads return what is available now
  // and never block; writes return false when the peripheral cannot take the data now.
  virtual std::size_t serial_read(std::uint8_t* buffer, std::size_t capacity) = 0;
  virtual bool serial_write(const std::uint8_t* data, std::size_t size) = 0;
  virtual bool can_receive(hil::protocol::CanFrame& frame) = 0;
  virtual bool can_send(const hil::protocol::CanFrame& frame) = 0;
};

}  // namespace hil::emulator::firmware
