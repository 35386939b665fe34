// The processor-in-the-loop image for QEMU's netduinoplus2 (STM32F405): the firmware core with
// the host link on USART1 through the board's own driver, and the plant behind the plant
// channel. Each turn asks the plant to advance to the core's next event; the plant answers with
// the present once the wall clock is there (or how long to sleep until then), together with the
// MCU faults the bench holds; then the core runs its due events. The instructions each event
// took ride along with the next request, for the plant process to report.
#include "hil/emulator/firmware/firmware_core.hpp"
#include "hil/emulator/firmware/mcu_faults.hpp"
#include "hil/emulator/firmware/plant_exchange.hpp"
#include "hil/stm32/board/board.hpp"
#include "hil/stm32/chip/cpu.hpp"
#include "hil/stm32/chip/registers.hpp"
#include "hil/stm32/drivers/gpio.hpp"
#include "hil/stm32/drivers/usart.hpp"
#include "idle.hpp"
#include "instruction_counter.hpp"
#include "pil_hardware.hpp"
#include "plant_link.hpp"
#include "semihosting.hpp"

namespace {

namespace board = hil::stm32::board;
namespace chip = hil::stm32::chip;
namespace drivers = hil::stm32::drivers;
namespace pil = hil::stm32::pil;
namespace fw = hil::emulator::firmware;
namespace ex = hil::emulator::firmware::exchange;

drivers::Usart g_usart{chip::usart::kUsart1};
// Instructions spent in the USART handler while the CPU was otherwise idle.
volatile std::uint32_t g_handler_instructions = 0;

std::uint32_t take_handler_instructions() {
  const chip::CriticalSection section;
  const std::uint32_t taken = g_handler_instructions;
  g_handler_instructions = 0;
  return taken;
}

fw::FirmwareConfig hello(pil::PlantLink& plant) {
  ex::Request request;
  request.op = ex::Op::kHello;
  request.magic = ex::kMagic;
  const ex::Reply reply = plant.exchange(request);
  fw::FirmwareConfig config;
  config.link = fw::LinkKind::kSerial;
  config.watchdog_timeout_ms = reply.watchdog_timeout_ms;
  config.speed_mode_at_boot = reply.speed_mode_at_boot;
  return config;
}

void apply_mcu_faults(std::uint8_t faults, fw::McuFaults& mcu) {
  if (mcu.set_held_in_reset((faults & ex::kHeldInReset) != 0U)) {
    g_usart.discard_input();
  }
  mcu.set_link_watchdog_tripped((faults & ex::kLinkWatchdogTripped) != 0U);
  if ((faults & ex::kResetNow) != 0U) {
    mcu.reset_firmware();
  }
  if (mcu.host_input_lost()) {
    g_usart.discard_input();
  }
}

}  // namespace

extern "C" void USART1_IRQHandler() {
  const std::uint32_t start = pil::instruction_counter::now();
  g_usart.on_interrupt();
  g_handler_instructions = g_handler_instructions + (pil::instruction_counter::now() - start);
}
extern "C" void SysTick_Handler() { pil::idle::on_systick(); }
extern "C" void hil_fault_handler() {
  pil::semihosting::report("hil_stm32_pil: fault or unexpected interrupt; stopping\n");
  pil::semihosting::exit(1);
}

extern "C" [[noreturn]] void firmware_main() {
  pil::instruction_counter::start();
  // Clocks, GPIO modes and alternate functions are not modelled by QEMU (writes are ignored);
  // they are set as on the board so the driver runs unchanged, and nothing waits on them.
  drivers::gpio::enable_ports();
  chip::reg(chip::rcc::kApb2enr) |= chip::rcc::kApb2Usart1;
  drivers::gpio::alternate(board::kUsartTx, board::kUsartAlternateFunction);
  drivers::gpio::alternate(board::kUsartRx, board::kUsartAlternateFunction);
  g_usart.start(board::kClock.apb2_hz(), board::kSerialBaud);
  chip::enable_irq(chip::irq::kUsart1);

  static pil::PlantLink plant;
  if (!plant.open()) {
    pil::semihosting::exit(1);
  }
  const fw::FirmwareConfig config = hello(plant);
  static pil::PilHardware hardware(plant, g_usart);
  static fw::FirmwareCore core(hardware, config);
  static fw::McuFaults mcu(core, hardware);
  std::uint32_t event_instructions = 0;
  for (;;) {
    ex::Request advance = hardware.request(ex::Op::kAdvance);
    advance.wake_us = mcu.next_event_us();
    advance.event_instructions = event_instructions;
    event_instructions = 0;
    const ex::Reply reply = plant.exchange(advance);
    if (reply.status == ex::Status::kWait) {
      pil::idle::sleep_for(reply.time_us);
      continue;
    }
    hardware.set_now(reply.time_us);
    apply_mcu_faults(reply.mcu_faults, mcu);
    const std::uint32_t idle_handlers = take_handler_instructions();
    const std::uint32_t start = pil::instruction_counter::now();
    mcu.service();
    event_instructions = pil::instruction_counter::now() - start + idle_handlers;
    take_handler_instructions();  // those ran inside the event and are counted in it
  }
}
