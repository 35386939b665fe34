# Real-time run sessions against hilemu as its own process over a pty: spawned with its control
# channel (ground truth, plant faults) and connected to as a link the bench did not spawn.
hil_add_gtest(hil_bench_links_tests LABELS integration
  SOURCES realtime_session_test.cpp
  LIBS hil::bench_scenario hil::bench_session
  RUNS hilemu)
