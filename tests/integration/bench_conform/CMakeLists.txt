# The bench starting hilemu as a process (HilemuProcess), and `hilbench conform` run as users run
# it: the executable, over a pty it spawns hilemu on (label integration) and over vcan (label
# vcan, run through ci/vcan-uml).
hil_add_gtest(hil_bench_hilemu_process_tests LABELS integration
  SOURCES hilemu_process_test.cpp
  LIBS hil::bench_hilemu_client hil::transport
  RUNS hilemu)

hil_add_gtest(hil_bench_conform_cli_tests LABELS integration
  SOURCES conform_pty_test.cpp
  RUNS hilbench hilemu)

# Need vcan0 up, so only the `vcan` label (ci/vcan-uml); like every vcan test they run alone.
hil_add_gtest(hil_bench_vcan_tests LABELS vcan
  SOURCES conform_vcan_test.cpp canplayer_hilemu_test.cpp
  LIBS hil::bench_hilemu_client hil::bench_trace hil::protocol
  RUNS hilbench hilemu)
