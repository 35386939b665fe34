hil_add_gtest(hil_transport_pty_tests LABELS integration
  SOURCES tty_endpoint_test.cpp
  LIBS hil::transport)

# Needs a CAN-capable kernel with vcan0 up and can-utils; run through ci/vcan-uml. Outside such a
# kernel these tests fail, saying so: they are never skipped. Only the `vcan` label: the normal
# run (`ctest -LE vcan`) must not pick them up through `integration` either, and hil_add_gtest
# keeps only the first of several labels (gtest_discover_tests flattens the PROPERTIES list).
hil_add_gtest(hil_transport_vcan_tests LABELS vcan
  SOURCES vcan_test.cpp
  LIBS hil::transport hil::protocol_text)
