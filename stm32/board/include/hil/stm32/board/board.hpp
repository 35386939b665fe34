#pragma once
// The motor board this port targets, as data: its clock, and for every signal the pin, the
// peripheral channel and the alternate function. Everything board-specific is in this one file;
// another board with an STM32F405/F407 (or an F427 in the same package) changes the numbers
// here and nothing else. Wiring and connector view: docs/firmware-board.md.
//
// The board: STM32F405ZG (LQFP144) at 168 MHz from an 8 MHz crystal; four H-bridges with
// PWM on the enable input and two direction pins each (D0/D1: LOW/LOW coast, one HIGH drive,
// HIGH/HIGH short brake, hardware.hpp); both terminals of each motor to the ADC through the
// divider the plant file's sensing section describes; the battery through a 1:4 divider; eight
// analog and sixteen digital sensor ports; an MPU-9250 on SPI; the host on USART1 or CAN1.
#include <array>
#include <cstdint>

#include "hil/emulator/firmware/hardware.hpp"
#include "hil/stm32/chip/clock.hpp"
#include "hil/stm32/chip/pin.hpp"

namespace hil::stm32::board {

using chip::Pin;
using chip::Port;

// 8 MHz / 8 * 336 / 2 = 168 MHz core; VCO / 7 = 48 MHz; 5 flash wait states at 3.3 V.
inline constexpr chip::ClockPlan kClock{.hse_hz = 8'000'000, .pll_m = 8, .pll_n = 336, .pll_p = 2,
                                        .pll_q = 7, .flash_wait_states = 5};
static_assert(kClock.sysclk_hz() == 168'000'000);

// The host link. Serial at 1 Mbit/s: the protocol's default telemetry needs at least 460800
// baud (protocol/SPEC.md, link budget). CAN at 1 Mbit/s. The link-select strap chooses at boot:
// open (pulled up) serial, tied to ground CAN.
inline constexpr std::uint32_t kSerialBaud = 1'000'000;
inline constexpr Pin kUsartTx{Port::A, 9};
inline constexpr Pin kUsartRx{Port::A, 10};
inline constexpr std::uint8_t kUsartAlternateFunction = 7;
inline constexpr std::uint32_t kCanBitrate = 1'000'000;
inline constexpr Pin kCanRx{Port::B, 8};
inline constexpr Pin kCanTx{Port::B, 9};
inline constexpr std::uint8_t kCanAlternateFunction = 9;
inline constexpr Pin kLinkSelectStrap{Port::C, 13};

// H-bridges: TIM1 channels 1..4 (on APB2, 168 MHz timer clock) at 25 kHz, PWM on the enable
// input, then the direction pins.
inline constexpr std::uint32_t kPwmHz = 25'000;
inline constexpr std::uint8_t kPwmAlternateFunction = 1;
struct Bridge {
  Pin pwm;               // TIM1 channel `pwm_channel`
  std::uint8_t pwm_channel;  // 1..4
  Pin d0;
  Pin d1;
};
inline constexpr std::array<Bridge, emulator::firmware::kMotorPorts> kBridges{{
    {{Port::E, 9}, 1, {Port::D, 8}, {Port::D, 9}},
    {{Port::E, 11}, 2, {Port::D, 10}, {Port::D, 11}},
    {{Port::E, 13}, 3, {Port::D, 12}, {Port::D, 13}},
    {{Port::E, 14}, 4, {Port::D, 14}, {Port::D, 15}},
}};

// ADC1: both terminals of every motor and the battery (ADC123_IN0..IN8 on PA0..PA7, PB0).
struct Terminals {
  std::uint8_t high_channel;
  std::uint8_t low_channel;
};
inline constexpr std::array<Terminals, emulator::firmware::kMotorPorts> kMotorTerminals{{
    {0, 1}, {2, 3}, {4, 5}, {6, 7}}};
inline constexpr std::uint8_t kBatteryChannel = 8;
inline constexpr std::array<Pin, 9> kAdc1Pins{{{Port::A, 0}, {Port::A, 1}, {Port::A, 2},
                                               {Port::A, 3}, {Port::A, 4}, {Port::A, 5},
                                               {Port::A, 6}, {Port::A, 7}, {Port::B, 0}}};

// ADC3: the analog sensor ports 0..7 (PF3..PF10).
inline constexpr std::array<std::uint8_t, emulator::firmware::kAnalogPorts> kAnalogChannels{
    {9, 14, 15, 4, 5, 6, 7, 8}};
inline constexpr std::array<Pin, emulator::firmware::kAnalogPorts> kAnalogPins{
    {{Port::F, 3}, {Port::F, 4}, {Port::F, 5}, {Port::F, 6}, {Port::F, 7}, {Port::F, 8},
     {Port::F, 9}, {Port::F, 10}}};

// Digital sensor ports 0..15: PG0..PG15, inputs with pull-ups (a closed switch reads true).
inline constexpr Port kDigitalPort = Port::G;

// MPU-9250 on SPI2 (APB1, 42 MHz): mode 3 at 42 MHz / 64 = 656 kHz, below its 1 MHz limit for
// register writes. Chip select by GPIO.
inline constexpr Pin kImuSck{Port::B, 13};
inline constexpr Pin kImuMiso{Port::B, 14};
inline constexpr Pin kImuMosi{Port::B, 15};
inline constexpr Pin kImuChipSelect{Port::B, 12};
inline constexpr std::uint8_t kSpiAlternateFunction = 5;

// micros(): TIM2, 32 bits, at 1 MHz from the 84 MHz APB1 timer clock.
inline constexpr std::uint32_t kMicrosHz = 1'000'000;

}  // namespace hil::stm32::board
