#pragma once
// The guest's end of the plant channel (hil/emulator/firmware/plant_exchange.hpp): two host
// FIFOs named by QEMU's semihosting command line, DIR/to_plant and DIR/to_firmware, which the
// host's plant process (hilemu --pil-channel DIR) created. Each exchange writes one request and
// reads its reply while QEMU is frozen, so the guest's view of the plant is always current.
#include "hil/emulator/firmware/plant_exchange.hpp"

namespace hil::stm32::pil {

class PlantLink {
 public:
  // Opens both FIFOs and says hello; false with a message on QEMU's console when it cannot.
  bool open();
  // One request and its reply. A plant that went away ends the run: QEMU exits with status 0,
  // as the plant process stopping is how every run ends.
  emulator::firmware::exchange::Reply exchange(const emulator::firmware::exchange::Request& request);

 private:
  int to_plant_ = -1;
  int to_firmware_ = -1;
};

}  // namespace hil::stm32::pil
