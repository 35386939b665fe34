# hilemu: the emulator as a standalone real-time process serving one link (pty, serial, CAN)
# through hil::transport.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(hilemu
  src/control_channel.cpp
  src/link_pump.cpp
  src/main.cpp
  src/pil_plant.cpp
  src/pil_server.cpp
  src/plant_overrides.cpp
  src/pty_symlink.cpp
  src/served_link.cpp
  src/wire_capture.cpp
)
target_link_libraries(hilemu PRIVATE hil::emulator hil::transport hil::cli CLI11::CLI11
  nlohmann_json::nlohmann_json)
hil_target_options(hilemu)
