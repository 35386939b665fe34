hil_add_gtest(hil_bench_faults_tests LABELS unit
  SOURCES
    can_channel_test.cpp
    docs_test.cpp
    engine_test.cpp
    fault_spec_test.cpp
    faulty_endpoint_test.cpp
    rng_test.cpp
    scheduler_test.cpp
    serial_channel_test.cpp
  LIBS hil::bench_faults)

# Real-time use over a pty pair (wall clock, operating-system resources).
hil_add_gtest(hil_bench_faults_realtime_tests LABELS integration
  SOURCES realtime_endpoint_test.cpp
  LIBS hil::bench_faults hil::transport)
