# The STM32F4 port of the firmware core (stm32/README.md), built by the cross build only (preset
# cortex-m4). Both images link hil_firmware, which the cross build makes from
# emulator/firmware/CMakeLists.txt: the one list of core sources, the same as hilemu's.
#   hil_stm32_chip     (header only) the chip's registers, the Cortex-M4 helpers, the board's data
#   hil_stm32_startup  (objects)     reset, vector table, clock set-up, C++ runtime hooks
#   hil_stm32_drivers                USART, bxCAN, H-bridge PWM, ADC, micros timer, MPU-9250
#   hil_stm32_board.elf              the image for the real board
#   hil_stm32_pil.elf                the processor-in-the-loop image for QEMU's netduinoplus2
set(HIL_STM32_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/chip/stm32f405.ld)

add_library(hil_stm32_chip INTERFACE)
target_include_directories(hil_stm32_chip INTERFACE
  ${CMAKE_CURRENT_SOURCE_DIR}/chip/include ${CMAKE_CURRENT_SOURCE_DIR}/board/include)
target_link_libraries(hil_stm32_chip INTERFACE hil::firmware_hardware)

# Objects, not an archive: nothing references the vector table or Reset_Handler, so as archive
# members the linker would leave them out.
add_library(hil_stm32_startup OBJECT
  chip/src/clock.cpp
  chip/src/startup.cpp
  chip/src/vectors.cpp)
target_link_libraries(hil_stm32_startup PRIVATE hil_stm32_chip)
hil_target_options(hil_stm32_startup)

add_library(hil_stm32_drivers STATIC
  drivers/src/adc.cpp
  drivers/src/bxcan.cpp
  drivers/src/gpio.cpp
  drivers/src/hbridge.cpp
  drivers/src/micros_timer.cpp
  drivers/src/mpu9250.cpp
  drivers/src/usart.cpp)
target_include_directories(hil_stm32_drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/drivers/include)
target_link_libraries(hil_stm32_drivers PUBLIC hil_stm32_chip)
hil_target_options(hil_stm32_drivers)

# The settings both images share, on an image target defined with add_executable.
function(hil_stm32_image name)
  set_target_properties(${name} PROPERTIES SUFFIX .elf LINK_DEPENDS ${HIL_STM32_LINKER_SCRIPT})
  target_link_libraries(${name} PRIVATE hil_stm32_startup hil_stm32_drivers hil::firmware)
  target_link_options(${name} PRIVATE -nostartfiles -T${HIL_STM32_LINKER_SCRIPT}
    -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
  hil_target_options(${name})
endfunction()

add_executable(hil_stm32_board
  board/src/board_hardware.cpp
  board/src/main.cpp)
hil_stm32_image(hil_stm32_board)

add_executable(hil_stm32_pil
  pil/src/idle.cpp
  pil/src/instruction_counter.cpp
  pil/src/main.cpp
  pil/src/pil_hardware.cpp
  pil/src/plant_link.cpp
  pil/src/semihosting.cpp)
hil_stm32_image(hil_stm32_pil)
