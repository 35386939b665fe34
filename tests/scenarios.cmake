# Every bundled scenario (fixtures/scenarios/**/*.yaml) as its own CTest test, label `scenario`,
# running `hilbench run <file>`: `ctest -L scenario -j 2` runs them in parallel and CI can shard
# them like any other test. The list is globbed at configure time because it must follow the
# fixture folder, which people extend by dropping in a file; CONFIGURE_DEPENDS re-globs on every
# build so a new scenario becomes a test without a manual re-run of CMake.
#
# Include it from tests/CMakeLists.txt after the hilbench target exists:
#   include(${PROJECT_SOURCE_DIR}/tests/scenarios.cmake)
set(HIL_SCENARIO_DIR ${PROJECT_SOURCE_DIR}/fixtures/scenarios)
file(GLOB_RECURSE hil_bundled_scenarios CONFIGURE_DEPENDS ${HIL_SCENARIO_DIR}/*.yaml)
list(SORT hil_bundled_scenarios)
foreach(scenario_file IN LISTS hil_bundled_scenarios)
  file(RELATIVE_PATH scenario_name ${HIL_SCENARIO_DIR} ${scenario_file})
  string(REGEX REPLACE "\\.yaml$" "" scenario_name "${scenario_name}")
  add_test(NAME scenario/${scenario_name}
           COMMAND hilbench run ${scenario_file})
  # A scenario runs in well under a second of wall time in process; 60 s means it hung.
  set_tests_properties(scenario/${scenario_name} PROPERTIES LABELS scenario TIMEOUT 60)
endforeach()

# The same scenarios over real links, against a hilemu that `hilbench run` spawns for each run:
#  - label `scenario-pty`: `hilbench run --link pty`, a fresh pty per run, so `ctest -j` runs them
#    in parallel (about 85 s of wall time at -j 2);
#  - label `vcan`: `hilbench run --link can:vcan0`, one at a time (every hilemu is board node 1
#    on the same bus), run inside User-Mode Linux through ci/vcan-uml where the kernel has no
#    CAN (about 3 min for the set on an otherwise idle 2-core machine).
# Left out, by rule and not by name (docs/scenario-file.md, "Links"):
#  - scenarios under link/: they are about one link medium, and say so by where they live;
#  - scenarios with a top-level `compare:` key: a recording is a lockstep in-process trace that
#    only the in-process link reproduces sample for sample;
#  - scenarios that bound link counters (`expect.link`) run only over links of their own medium
#    (`emulator.firmware_link`: serial, the default, over pty; can over vcan): the same fault
#    shows as CRC errors on a serial line and as retransmissions the host never sees on CAN.
option(HIL_VCAN_SCENARIOS "Register the bundled scenarios over vcan0 (label vcan); turn off where User-Mode Linux cannot keep real time" ON)
foreach(scenario_file IN LISTS hil_bundled_scenarios)
  file(RELATIVE_PATH scenario_name ${HIL_SCENARIO_DIR} ${scenario_file})
  file(STRINGS ${scenario_file} compare_keys REGEX "^compare:")
  if(scenario_name MATCHES "^link/" OR compare_keys)
    continue()
  endif()
  file(STRINGS ${scenario_file} link_bounds REGEX "^  link:")
  file(STRINGS ${scenario_file} can_medium REGEX "firmware_link: *can")
  string(REGEX REPLACE "\\.yaml$" "" scenario_name "${scenario_name}")
  if(NOT (link_bounds AND can_medium))
    add_test(NAME scenario-pty/${scenario_name}
             COMMAND hilbench run --link pty ${scenario_file})
    # Real time: a run lasts as long as its mission (at most its max_duration, 30 s at most in
    # the bundled files) plus hilemu's start; 90 s means it hung.
    # Exit 3: inconclusive, the machine too loaded to keep real time; skipped, not failed.
    set_tests_properties(scenario-pty/${scenario_name} PROPERTIES LABELS scenario-pty TIMEOUT 90
                         SKIP_RETURN_CODE 3)
  endif()
  if(HIL_VCAN_SCENARIOS AND (can_medium OR NOT link_bounds))
    add_test(NAME scenario-vcan/${scenario_name}
             COMMAND hilbench run --link can:vcan0 ${scenario_file})
    # Inside User-Mode Linux hilemu and the bench share one slow CPU; 120 s means it hung.
    set_tests_properties(scenario-vcan/${scenario_name} PROPERTIES LABELS vcan RUN_SERIAL TRUE
                         TIMEOUT 120 SKIP_RETURN_CODE 3)
  endif()
endforeach()
