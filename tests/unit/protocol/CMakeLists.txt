hil_add_gtest(hil_protocol_tests LABELS unit
  SOURCES
    budget_test.cpp
    can_test.cpp
    cobs_test.cpp
    framing_test.cpp
    range_test.cpp
    round_trip_test.cpp
    units_test.cpp
  LIBS hil::protocol)

# The host-side text forms beside the codec (hil::protocol_text): the candump -L codec.
hil_add_gtest(hil_protocol_text_tests LABELS unit
  SOURCES candump_test.cpp
  LIBS hil::protocol_text)
