# The bench's platform over the protocol, the in-process session and the conformance suite.
hil_add_gtest(hil_bench_platform_tests LABELS unit
  SOURCES
    command_audit_test.cpp
    command_mapping_test.cpp
    inproc_session_test.cpp
    message_link_test.cpp
    protocol_platform_test.cpp
    tick_lateness_test.cpp
  LIBS hil::bench_session hil::stack_config)
# hilemu's control channel records, the real-time session's pacing and the real-time clock's
# waits (under a second).
find_package(nlohmann_json REQUIRED)
hil_add_gtest(hil_bench_platform_control_tests LABELS unit
  SOURCES hilemu_control_test.cpp realtime_session_test.cpp steady_clock_test.cpp
  LIBS hil::bench_hilemu_client hil::bench_session hil::stack_config nlohmann_json::nlohmann_json)
hil_add_gtest(hil_bench_platform_conformance_tests LABELS unit
  SOURCES conformance_test.cpp
  LIBS hil::bench_conformance hil::bench_session hil::emulator)

# Real time against hilemu as its own process over a pty (a few seconds of wall clock).
hil_add_gtest(hil_bench_platform_pty_tests LABELS integration
  SOURCES conformance_pty_test.cpp
  LIBS hil::bench_conformance hil::transport
  RUNS hilemu)
