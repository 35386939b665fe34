# hilbench: one file per subcommand under src/ (run, record, replay, perf, conform, frame).
add_executable(hilbench
  src/main.cpp
  src/frame_command.cpp
  src/frame_budget.cpp
  src/conform_command.cpp
  src/link_option.cpp
  src/run_command.cpp
  src/record_command.cpp
  src/replay_command.cpp
  src/perf_command.cpp
  src/perf_report.cpp)
target_link_libraries(hilbench PRIVATE hil::bench_job hil::bench_perf hil::bench_report hil::bench_conformance
  hil::bench_scenario hil::bench_session hil::bench_hilemu_client hil::bench_trace
  hil::protocol_text hil::emulator hil::transport hil::cli CLI11::CLI11 nlohmann_json::nlohmann_json)
hil_target_options(hilbench)
# `hilbench record` writes the bench version and the commit the build was configured from into
# each recording's recording.json (re-run CMake to refresh the commit; empty outside a checkout).
find_package(Git QUIET)
set(hil_bench_commit "")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse HEAD WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE hil_bench_commit OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
endif()
set_property(SOURCE src/record_command.cpp APPEND PROPERTY COMPILE_DEFINITIONS
             HIL_BENCH_VERSION="${PROJECT_VERSION}" HIL_BENCH_COMMIT="${hil_bench_commit}")
