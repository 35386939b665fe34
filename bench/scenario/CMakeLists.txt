# Scenario files and their loader, the runner and its recorder, expectations and diagnosis,
# suites, wheel patterns, replays of recordings and the recording comparison (`compare:`).
add_library(hil_bench_scenario STATIC
  src/diagnosis.cpp
  src/expect_parse.cpp
  src/expectations.cpp
  src/fault_parse.cpp
  src/firmware_flags.cpp
  src/link_recovery.cpp
  src/mission_parse.cpp
  src/plant_wheels.cpp
  src/recorder.cpp
  src/recording_check.cpp
  src/replay.cpp
  src/run_scenario.cpp
  src/scenario_file.cpp
  src/suite.cpp
  src/wheel_pattern.cpp
  src/wiring_parse.cpp
)
add_library(hil::bench_scenario ALIAS hil_bench_scenario)
hil_bench_part(hil_bench_scenario
  PUBLIC hil::bench_trace hil::bench_faults hil::stack hil::emulator hil::config
  PRIVATE hil::bench_session hil::stack_config hil::transport hil::protocol)
