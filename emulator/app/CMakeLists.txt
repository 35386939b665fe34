# hilemu: the emulator as a standalone real-time process serving one link (pty, serial, CAN)
# through hil::transport.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
add_executable(hilemu
  ${CMAKE_CURRENT_SOURCE_DIR}/control_channel.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/link_pump.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/plant_overrides.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pty_symlink.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/served_link.cpp
)
target_link_libraries(hilemu PRIVATE hil::emulator hil::transport CLI11::CLI11
  nlohmann_json::nlohmann_json)
hil_target_options(hilemu)
