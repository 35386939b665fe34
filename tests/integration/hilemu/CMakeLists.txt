# hilemu as a real process over a pty: handshake, telemetry rates, watchdog, errors, its --pcap
# capture decoded by tshark.
hil_add_gtest(hil_hilemu_integration_tests LABELS integration
  SOURCES hilemu_pty_test.cpp
  LIBS hil::protocol hil_test_support
  RUNS hilemu)

# hilemu over SocketCAN, and a live tshark capture of it decoded with the generated dissector:
# needs vcan0 up, so only the `vcan` label (run through ci/vcan-uml);
# without CAN these tests fail saying so, they are never skipped. Like every vcan test they run
# alone (hil_add_gtest).
hil_add_gtest(hil_hilemu_vcan_tests LABELS vcan
  SOURCES hilemu_vcan_test.cpp hilemu_tshark_vcan_test.cpp
  LIBS hil::protocol hil::transport hil_test_support
  RUNS hilemu)

# The STM32 image in qemu-system-arm with hilemu serving its plant (label qemu, its own ci/test
# stage after ci/firmware-images has built the image).
set(HIL_STM32_PIL_IMAGE "${PROJECT_SOURCE_DIR}/build/cortex-m4/stm32/hil_stm32_pil.elf"
  CACHE FILEPATH "the processor-in-the-loop firmware image the qemu tests run")
hil_add_gtest(hil_hilemu_pil_tests LABELS qemu
  SOURCES hilemu_pil_test.cpp
  LIBS hil::protocol
  RUNS hilemu)
target_compile_definitions(hil_hilemu_pil_tests PRIVATE HIL_STM32_PIL_IMAGE="${HIL_STM32_PIL_IMAGE}")
