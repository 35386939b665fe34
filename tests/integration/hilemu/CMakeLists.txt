# hilemu as a real process over a pty: handshake, telemetry rates, watchdog, errors.
hil_add_gtest(hil_hilemu_integration_tests LABELS integration
  SOURCES hilemu_pty_test.cpp
  LIBS hil::protocol
  RUNS hilemu)

# hilemu over SocketCAN: needs vcan0 up, so only the `vcan` label (run through ci/vcan-uml);
# without CAN these tests fail saying so, they are never skipped. Like every vcan test they run
# alone (hil_add_gtest).
hil_add_gtest(hil_hilemu_vcan_tests LABELS vcan
  SOURCES hilemu_vcan_test.cpp
  LIBS hil::protocol hil::transport
  RUNS hilemu)
