# The protocol conformance suite (protocol/SPEC.md), in simulated or real time over any link.
add_library(hil_bench_conformance STATIC
  src/conformance.cpp
  src/conformance_helpers.cpp
  src/conformance_link_checks.cpp
  src/conformance_mode_checks.cpp
  src/conformance_probe.cpp
  src/conformance_refusal_checks.cpp
  src/conformance_session_checks.cpp
)
add_library(hil::bench_conformance ALIAS hil_bench_conformance)
hil_bench_part(hil_bench_conformance
  PUBLIC hil::bench_session hil::emulator hil::transport
  PRIVATE hil::protocol)
