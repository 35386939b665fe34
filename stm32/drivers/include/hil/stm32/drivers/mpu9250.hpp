#pragma once
// The board's IMU, an MPU-9250 on SPI2: gyro at +-500 deg/s and accelerometer at +-4 g behind
// the chip's 41 Hz low-pass, read in one 14-byte burst. The real firmware reads a heading from
// the chip's motion processor; that needs InvenSense's proprietary DMP image, which this port
// does not carry, so the heading here integrates the gyro's z rate between reads, clockwise
// positive in [0, 360) as the core expects, and drifts with the gyro bias as the DMP's
// magnetometer-free heading does.
#include <cstdint>

#include "hil/emulator/firmware/hardware.hpp"

namespace hil::stm32::drivers::mpu9250 {

// False when WHO_AM_I does not answer 0x71 (no IMU, or not an MPU-9250): read() then reports
// zeros, and the core's heading stays still.
bool start(std::uint32_t now_us);
emulator::firmware::ImuSample read(std::uint32_t now_us);

}  // namespace hil::stm32::drivers::mpu9250
