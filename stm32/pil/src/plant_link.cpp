#include "plant_link.hpp"

#include <array>
#include <cstring>

#include "semihosting.hpp"

namespace hil::stm32::pil {

namespace ex = emulator::firmware::exchange;

bool PlantLink::open() {
  std::array<char, 200> directory{};
  if (!semihosting::command_line(directory.data(), directory.size() - 16)) {
    semihosting::report("hil_stm32_pil: no plant channel: start QEMU with "
                        "-semihosting-config enable=on,target=native,arg=DIR\n");
    return false;
  }
  std::array<char, 216> path{};
  const std::size_t length = std::strlen(directory.data());
  std::memcpy(path.data(), directory.data(), length);
  std::memcpy(path.data() + length, "/to_plant", 10);
  to_plant_ = semihosting::open(path.data(), true);
  std::memcpy(path.data() + length, "/to_firmware", 13);
  to_firmware_ = semihosting::open(path.data(), false);
  if (to_plant_ < 0 || to_firmware_ < 0) {
    semihosting::report("hil_stm32_pil: cannot open the plant channel's FIFOs in the directory "
                        "named by the semihosting command line\n");
    return false;
  }
  return true;
}

ex::Reply PlantLink::exchange(const ex::Request& request) {
  const ex::RequestBytes out = ex::encode(request);
  ex::ReplyBytes in{};
  ex::Reply reply;
  if (!semihosting::write(to_plant_, out.data(), out.size()) ||
      !semihosting::read(to_firmware_, in.data(), in.size())) {
    semihosting::exit(0);
  }
  if (!ex::decode(in, reply)) {
    semihosting::report("hil_stm32_pil: the plant sent a record that is not a reply; stopping\n");
    semihosting::exit(1);
  }
  return reply;
}

}  // namespace hil::stm32::pil
