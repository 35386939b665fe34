# The bench layer: the stack's platform over the protocol and the in-process session
# (src/platform), seeded fault injection (src/faults), traces, recordings and reports
# (src/report), scenario files, the runner and expectations (src/scenario); and the hilbench
# executable, whose subcommands each live in their own file under app/.
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(yaml-cpp REQUIRED)

add_library(hil_bench STATIC
  src/platform/clock.cpp
  src/platform/command_mapping.cpp
  src/platform/conformance.cpp
  src/platform/conformance_helpers.cpp
  src/platform/conformance_link_checks.cpp
  src/platform/conformance_mode_checks.cpp
  src/platform/conformance_probe.cpp
  src/platform/conformance_refusal_checks.cpp
  src/platform/emulator_endpoint.cpp
  src/platform/hilemu_control.cpp
  src/platform/hilemu_process.cpp
  src/platform/inproc_run_session.cpp
  src/platform/inproc_session.cpp
  src/platform/message_link.cpp
  src/platform/protocol_platform.cpp
  src/perf/clocks.cpp
  src/perf/codec_rate.cpp
  src/perf/lockstep_rate.cpp
  src/perf/realtime_figures.cpp
  src/perf/spread.cpp
  src/platform/realtime_session.cpp
  src/platform/session_factory.cpp
  src/platform/wire_tap.cpp
  src/faults/active_link_faults.cpp
  src/faults/can_fault_channel.cpp
  src/faults/can_wire.cpp
  src/faults/engine.cpp
  src/faults/plant_knobs.cpp
  src/faults/fault_spec.cpp
  src/faults/faulty_endpoint.cpp
  src/faults/rng.cpp
  src/faults/scheduler.cpp
  src/faults/serial_fault_channel.cpp
  src/report/candump_wire_log.cpp
  src/report/console.cpp
  src/report/file_io.cpp
  src/report/html_report.cpp
  src/report/html_style.cpp
  src/report/junit.cpp
  src/report/markup.cpp
  src/report/number_text.cpp
  src/report/fixture_recording.cpp
  src/report/recording.cpp
  src/report/recording_check.cpp
  src/report/replay.cpp
  src/report/run_json.cpp
  src/report/run_record.cpp
  src/report/sample_columns.cpp
  src/report/samples_csv.cpp
  src/report/serial_wire_log.cpp
  src/report/svg_chart.cpp
  src/report/text_lines.cpp
  src/report/trace.cpp
  src/report/trace_files.cpp
  src/report/trace_hash.cpp
  src/report/validate.cpp
  src/scenario/candump_codec.cpp
  src/scenario/diagnosis.cpp
  src/scenario/emulator_applier.cpp
  src/scenario/expect_parse.cpp
  src/scenario/expectations.cpp
  src/scenario/fault_parse.cpp
  src/scenario/firmware_flags.cpp
  src/scenario/inproc_link_faults.cpp
  src/scenario/link_recovery.cpp
  src/scenario/mission_parse.cpp
  src/scenario/recorder.cpp
  src/scenario/run_scenario.cpp
  src/scenario/scenario_file.cpp
  src/scenario/suite.cpp
  src/scenario/wheel_pattern.cpp
  src/scenario/wiring_parse.cpp
  src/scenario/yaml_fields.cpp
)
add_library(hil::bench ALIAS hil_bench)
target_include_directories(hil_bench
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/platform ${CMAKE_CURRENT_SOURCE_DIR}/src/faults ${CMAKE_CURRENT_SOURCE_DIR}/src/report ${CMAKE_CURRENT_SOURCE_DIR}/src/scenario)
target_link_libraries(hil_bench
  PUBLIC hil::stack hil::stack_config hil::protocol hil::transport hil::emulator hil::firmware
  PRIVATE nlohmann_json::nlohmann_json yaml-cpp)
hil_target_options(hil_bench)
# GCC 12 reports `"literal" + std::string` as overlapping memcpy at -O2 (GCC bug 105651, a false
# positive inside libstdc++); report and scenario messages are built that way.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hil_bench PRIVATE -Wno-restrict)
endif()

add_executable(hilbench
  app/main.cpp
  app/frame_command.cpp
  app/frame_budget.cpp
  app/conform_command.cpp
  app/run_command.cpp
  app/record_command.cpp
  app/replay_command.cpp
  app/perf_command.cpp
  app/perf_report.cpp)
target_link_libraries(hilbench PRIVATE hil::bench hil::protocol_text CLI11::CLI11
  nlohmann_json::nlohmann_json)
hil_target_options(hilbench)
# `hilbench record` writes the bench version and the commit the build was configured from into
# each recording's recording.json (re-run CMake to refresh the commit; empty outside a checkout).
find_package(Git QUIET)
set(hil_bench_commit "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE hil_bench_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
set_property(SOURCE app/record_command.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             HIL_BENCH_VERSION="${PROJECT_VERSION}" HIL_BENCH_COMMIT="${hil_bench_commit}")
