# CLI tests of the hilbench executable: they run the built binary.
hil_add_gtest(hilbench_cli_tests LABELS unit
  SOURCES cli_test.cpp
  LIBS hil::protocol_text
  RUNS hilbench)
