# The scenario loader, runner, expectations, suite selection and the `hilbench run` command
# (compiled in from bench/app/src, which has no library of its own).
find_package(CLI11 REQUIRED)
hil_add_gtest(hil_bench_scenario_tests
  LABELS unit
  SOURCES
    doc_keys_test.cpp
    polarity_test.cpp
    run_command_test.cpp
    link_faults_runner_test.cpp
    runner_test.cpp
    scenario_file_test.cpp
    suite_test.cpp
    wheel_pattern_test.cpp
    ${PROJECT_SOURCE_DIR}/bench/app/src/link_option.cpp
    ${PROJECT_SOURCE_DIR}/bench/app/src/run_command.cpp
  LIBS hil::bench_job hil::bench_scenario hil::bench_session hil::bench_report hil::bench_trace hil::protocol hil::cli
    CLI11::CLI11)
target_include_directories(hil_bench_scenario_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench/app/src)
