# The shared command-line vocabulary (hil::cli), parsed in process.
hil_add_gtest(hil_cli_tests LABELS unit
  SOURCES whole_number_test.cpp retired_flag_test.cpp
  LIBS hil::cli)
