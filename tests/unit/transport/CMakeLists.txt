hil_add_gtest(hil_transport_unit_tests LABELS unit
  SOURCES
    can_endpoint_test.cpp
    inproc_test.cpp
    link_spec_test.cpp
    pcapng_writer_test.cpp
  LIBS hil::transport)
