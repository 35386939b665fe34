#include "hil/stm32/drivers/mpu9250.hpp"

#include <array>

#include "hil/stm32/board/board.hpp"
#include "hil/stm32/chip/registers.hpp"
#include "hil/stm32/drivers/gpio.hpp"
#include "hil/stm32/drivers/micros_timer.hpp"

namespace hil::stm32::drivers::mpu9250 {
namespace {

namespace r = chip::spi;

constexpr std::uint8_t kRead = 0x80;
constexpr std::uint8_t kConfig = 0x1A;
constexpr std::uint8_t kGyroConfig = 0x1B;
constexpr std::uint8_t kAccelConfig = 0x1C;
constexpr std::uint8_t kAccelXoutH = 0x3B;
constexpr std::uint8_t kUserCtrl = 0x6A;
constexpr std::uint8_t kPwrMgmt1 = 0x6B;
constexpr std::uint8_t kWhoAmI = 0x75;
constexpr std::uint8_t kMpu9250Id = 0x71;
constexpr float kGyroDpsPerCount = 500.0F / 32768.0F;
constexpr float kAccelMs2PerCount = 4.0F * 9.80665F / 32768.0F;
// One byte at 656 kHz is 12 us; this bounds a transfer the peripheral never finishes.
constexpr std::uint32_t kTransferPolls = 5000;
constexpr std::uint32_t kResetSettleUs = 100'000;

bool g_present = false;
float g_heading_cw_deg = 0.0F;
std::uint32_t g_last_read_us = 0;

std::uint8_t transfer(std::uint8_t out) {
  const std::uintptr_t spi = r::kSpi2;
  for (std::uint32_t poll = 0; poll < kTransferPolls && (chip::reg(spi + r::kSr) & r::kSrTxEmpty) == 0U; ++poll) {
  }
  chip::reg(spi + r::kDr) = out;
  for (std::uint32_t poll = 0; poll < kTransferPolls; ++poll) {
    if ((chip::reg(spi + r::kSr) & r::kSrRxNotEmpty) != 0U) {
      return static_cast<std::uint8_t>(chip::reg(spi + r::kDr));
    }
  }
  return 0;
}

void write_register(std::uint8_t address, std::uint8_t value) {
  gpio::set(board::kImuChipSelect, false);
  transfer(address);
  transfer(value);
  gpio::set(board::kImuChipSelect, true);
}

template <std::size_t N>
void read_registers(std::uint8_t first, std::array<std::uint8_t, N>& out) {
  gpio::set(board::kImuChipSelect, false);
  transfer(static_cast<std::uint8_t>(first | kRead));
  for (std::uint8_t& byte : out) {
    byte = transfer(0);
  }
  gpio::set(board::kImuChipSelect, true);
}

float axis(const std::array<std::uint8_t, 14>& raw, std::size_t first, float scale) {
  const auto counts = static_cast<std::int16_t>((raw[first] << 8U) | raw[first + 1]);
  return static_cast<float>(counts) * scale;
}

}  // namespace

bool start(std::uint32_t now_us) {
  chip::reg(chip::rcc::kApb1enr) |= chip::rcc::kApb1Spi2;
  gpio::output(board::kImuChipSelect);
  gpio::set(board::kImuChipSelect, true);
  gpio::alternate(board::kImuSck, board::kSpiAlternateFunction);
  gpio::alternate(board::kImuMiso, board::kSpiAlternateFunction);
  gpio::alternate(board::kImuMosi, board::kSpiAlternateFunction);
  // Master, mode 3 (CPOL = CPHA = 1), APB1 / 64, software chip select, enabled.
  chip::reg(r::kSpi2 + r::kCr1) = (1U << 0U) | (1U << 1U) | (1U << 2U) | (5U << 3U) |
                                  (1U << 6U) | (1U << 8U) | (1U << 9U);
  write_register(kPwrMgmt1, 0x80);  // device reset
  while (micros_timer::now_us() - now_us < kResetSettleUs) {
  }
  write_register(kPwrMgmt1, 0x01);  // clock from the gyro's PLL
  write_register(kUserCtrl, 0x10);  // SPI only: the I2C interface off
  write_register(kConfig, 0x03);    // 41 Hz low-pass
  write_register(kGyroConfig, 0x08);
  write_register(kAccelConfig, 0x08);
  std::array<std::uint8_t, 1> id{};
  read_registers(kWhoAmI, id);
  g_present = id[0] == kMpu9250Id;
  g_last_read_us = micros_timer::now_us();
  return g_present;
}

emulator::firmware::ImuSample read(std::uint32_t now_us) {
  emulator::firmware::ImuSample sample;
  if (!g_present) {
    return sample;
  }
  std::array<std::uint8_t, 14> raw{};
  read_registers(kAccelXoutH, raw);
  for (std::size_t i = 0; i < 3; ++i) {
    sample.accel_m_s2[i] = axis(raw, 2 * i, kAccelMs2PerCount);
    sample.gyro_dps[i] = axis(raw, 8 + 2 * i, kGyroDpsPerCount);
  }
  const float dt_s = static_cast<float>(now_us - g_last_read_us) * 1e-6F;
  g_last_read_us = now_us;
  g_heading_cw_deg -= sample.gyro_dps[2] * dt_s;  // z up: a counter-clockwise rate is positive
  while (g_heading_cw_deg >= 360.0F) g_heading_cw_deg -= 360.0F;
  while (g_heading_cw_deg < 0.0F) g_heading_cw_deg += 360.0F;
  sample.heading_cw_deg = g_heading_cw_deg;
  return sample;
}

}  // namespace hil::stm32::drivers::mpu9250
