#pragma once
// hilemu --pil-channel DIR: instead of serving a link, hilemu serves its plant to the firmware
// core running on the STM32 image in QEMU (stm32/pil). It creates the FIFOs DIR/to_plant and
// DIR/to_firmware, answers each request of the image, and paces simulated time to the wall
// clock: an advance to a time the wall clock has not reached is answered "wait" (the image
// sleeps with QEMU free to receive on USART1), or held back inside the exchange when it is
// less than kHoldInExchangeUs away. A machine too slow for real time makes it slip, saying so,
// as hilemu does. The control channel works as with a link.
#include <cstdint>
#include <string>

#include "control_channel.hpp"
#include "hil/emulator/firmware/firmware_config.hpp"
#include "hil/emulator/plant.hpp"

namespace hil::emulator::app {

struct PilOptions {
  std::string directory;
  std::uint64_t seed = 0;
  firmware::FirmwareConfig firmware;
};

// Serves until a stop is requested (`stop_requested` becomes non-zero), the image closes the
// channel, or the controller closes the control channel. Returns hilemu's exit status.
int serve_pil(const PilOptions& options, const PlantConfig& plant, ControlChannel* control,
              const volatile int& stop_requested);

}  // namespace hil::emulator::app
