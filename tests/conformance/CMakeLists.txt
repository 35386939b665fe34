hil_add_gtest(hil_protocol_conformance_tests LABELS conformance
  SOURCES golden_vectors_test.cpp
  LIBS hil::protocol_text)

# Debian's tshark with the generated dissector against the bench's decoder, over every golden
# vector written as pcapng by the transport's writer; it fails (never skips) without tshark.
hil_add_gtest(hil_wireshark_conformance_tests LABELS conformance
  SOURCES wireshark_dissector_test.cpp
  LIBS hil_test_support hil::transport)
