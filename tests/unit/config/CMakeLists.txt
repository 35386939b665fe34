# The shared file reader: the quantity parser (exact decimal scaling, checked over every value the
# fixtures write), the strict field reader's messages, and docs/units.md against the unit table.
hil_add_gtest(hil_config_tests
  LABELS unit
  SOURCES quantity_test.cpp fields_test.cpp units_doc_test.cpp
  LIBS hil::config)
