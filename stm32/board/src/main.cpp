// The board image: clocks, peripherals, then the firmware core, serviced at each of its timer
// events and whenever the host link has input, sleeping in between.
#include "board_hardware.hpp"
#include "hil/emulator/firmware/firmware_core.hpp"
#include "hil/emulator/firmware/timing.hpp"
#include "hil/stm32/board/board.hpp"
#include "hil/stm32/chip/clock.hpp"
#include "hil/stm32/chip/cpu.hpp"
#include "hil/stm32/chip/registers.hpp"
#include "hil/stm32/drivers/adc.hpp"
#include "hil/stm32/drivers/bxcan.hpp"
#include "hil/stm32/drivers/gpio.hpp"
#include "hil/stm32/drivers/hbridge.hpp"
#include "hil/stm32/drivers/micros_timer.hpp"
#include "hil/stm32/drivers/mpu9250.hpp"

namespace {

namespace board = hil::stm32::board;
namespace chip = hil::stm32::chip;
namespace drivers = hil::stm32::drivers;
namespace fw = hil::emulator::firmware;

drivers::Usart g_usart{chip::usart::kUsart1};

[[noreturn]] void halt() {
  for (;;) {
    chip::disable_interrupts();
    chip::wait_for_interrupt();
  }
}

fw::LinkKind select_link() {
  drivers::gpio::input(board::kLinkSelectStrap, drivers::gpio::Pull::kUp);
  return drivers::gpio::read(board::kLinkSelectStrap) ? fw::LinkKind::kSerial : fw::LinkKind::kCan;
}

void start_peripherals(fw::LinkKind link) {
  drivers::gpio::enable_ports();
  drivers::hbridge::start(board::kClock.apb2_timer_hz());
  drivers::micros_timer::start(board::kClock.apb1_timer_hz());
  drivers::adc::start();
  for (std::uint8_t pin = 0; pin < fw::kDigitalPorts; ++pin) {
    drivers::gpio::input({board::kDigitalPort, pin}, drivers::gpio::Pull::kUp);
  }
  drivers::mpu9250::start(drivers::micros_timer::now_us());
  if (link == fw::LinkKind::kCan) {
    if (!drivers::bxcan::start(board::kClock.apb1_hz(), board::kCanBitrate)) {
      halt();  // no link, no commands: the bridges stay coasting
    }
    return;
  }
  drivers::gpio::alternate(board::kUsartTx, board::kUsartAlternateFunction);
  drivers::gpio::alternate(board::kUsartRx, board::kUsartAlternateFunction);
  g_usart.start(board::kClock.apb2_hz(), board::kSerialBaud);
  chip::enable_irq(chip::irq::kUsart1);
}

}  // namespace

extern "C" void USART1_IRQHandler() { g_usart.on_interrupt(); }
extern "C" void CAN1_RX0_IRQHandler() { drivers::bxcan::on_interrupt(); }
extern "C" void TIM2_IRQHandler() { drivers::micros_timer::on_interrupt(); }
// A fault: the bridges coast before anything else, then the MCU stops.
extern "C" void hil_fault_handler() {
  drivers::hbridge::coast_all();
  halt();
}

extern "C" [[noreturn]] void firmware_main() {
  drivers::gpio::enable_ports();
  if (!chip::start_system_clock(board::kClock)) {
    halt();  // every rate below assumes the plan
  }
  fw::FirmwareConfig config;
  config.link = select_link();
  start_peripherals(config.link);
  static board::BoardHardware hardware(g_usart);
  static fw::FirmwareCore core(hardware, config);
  for (;;) {
    chip::disable_interrupts();
    const std::uint32_t next_us = core.next_event_us();
    drivers::micros_timer::wake_at(next_us);
    const bool due = fw::time_reached(drivers::micros_timer::now_us(), next_us) ||
                     g_usart.input_pending() || drivers::bxcan::input_pending();
    if (!due) {
      chip::wait_for_interrupt();
    }
    chip::enable_interrupts();
    core.service();
  }
}
