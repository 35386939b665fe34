# hil_firmware: the portable firmware core. It links the protocol codec only; no Box2D, no OS, no
# heap, no exceptions, so the same sources could be built for the STM32.
#
# hil_firmware_hardware: the core's hardware boundary alone (hardware.hpp and the protocol's CAN
# frame), for code that implements the boundary without running the core: the plant.
add_library(hil_firmware_hardware INTERFACE)
add_library(hil::firmware_hardware ALIAS hil_firmware_hardware)
target_include_directories(hil_firmware_hardware INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(hil_firmware_hardware INTERFACE hil::protocol)

add_library(hil_firmware STATIC
  src/bemf_filter.cpp
  src/velocity_pid.cpp
  src/move_to_position.cpp
  src/motor_channel.cpp
  src/motor_control.cpp
  src/link_watchdog.cpp
  src/serial_link.cpp
  src/can_link.cpp
  src/firmware_core.cpp
  src/command_handlers.cpp
  src/mcu_faults.cpp
  src/plant_exchange.cpp
  src/telemetry.cpp
)
add_library(hil::firmware ALIAS hil_firmware)
target_link_libraries(hil_firmware PUBLIC hil::firmware_hardware)
# The core must not depend on exceptions or RTTI, as on the microcontroller. Sanitizer builds keep
# RTTI: UBSan's vptr check needs the typeinfo of polymorphic classes such as Hardware.
target_compile_options(hil_firmware PRIVATE -fno-exceptions)
if(NOT HIL_SANITIZE)
  target_compile_options(hil_firmware PRIVATE -fno-rtti)
endif()
hil_target_options(hil_firmware)
