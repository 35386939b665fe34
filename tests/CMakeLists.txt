find_package(GTest REQUIRED)
include(GoogleTest)

# What the sanitizer stage (ci/asan) builds: every test executable with a `unit` or `conformance`
# test and what those need, nothing else. hil_add_gtest adds to it by label, so a new unit test
# joins the stage without a list to update here.
add_custom_target(hil_asan_tests)

# HIL_SOURCE_DIR, HIL_BINARY_DIR and the paths of the executables the tests start, for every
# test, compiled into one object: no other test object names the clone, so ccache shares them
# with a clone in another folder (tests/support/build_paths.hpp).
add_library(hil_test_build_paths STATIC support/build_paths.cpp)
target_compile_definitions(hil_test_build_paths PRIVATE
  HIL_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HIL_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}"
  HIL_TEST_HILBENCH_EXE="$<TARGET_FILE:hilbench>" HIL_TEST_HILEMU_EXE="$<TARGET_FILE:hilemu>")
target_compile_options(hil_test_build_paths INTERFACE
  -include ${CMAKE_CURRENT_SOURCE_DIR}/support/build_paths.hpp)
target_compile_definitions(hil_test_build_paths INTERFACE
  "HIL_SOURCE_DIR=::hil::test::source_dir()" "HIL_BINARY_DIR=::hil::test::binary_dir()")
hil_target_options(hil_test_build_paths)

# A test executable of several sources compiles them in batches of eight, one compiler run each
# (CMake's unity build): gtest, gmock and the bench headers are parsed once per batch instead of
# once per file. The tests are the bulk of every tree's compile time; hil_bench_report_tests
# compiled in a third less time at -O3, 40% less in the ASan tree. The sources of one batch share
# their anonymous namespaces, so a name defined in two of them fails to compile: rename one, or
# turn UNITY_BUILD off for that executable with the reason beside it. OFF checks that every file
# compiles alone.
option(HIL_UNITY_TESTS "Compile the sources of each test executable in unity batches" ON)

# hil_add_gtest(<name> LABELS <label>... SOURCES <file>... LIBS <target>... [RUNS <executable>...])
# One executable per test area; every TEST becomes its own CTest test carrying the labels, so
# `ctest -L unit` or `ctest -L conformance` picks a layer and `ctest -j` spreads the cases.
# RUNS: the executables the tests start (hilbench, hilemu), built first and passed as
# HILBENCH_EXE, HILEMU_EXE (calls of hil::test::hilbench_exe() and hilemu_exe()).
function(hil_add_gtest name)
  cmake_parse_arguments(ARG "" "" "LABELS;SOURCES;LIBS;RUNS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} hil_test_build_paths GTest::gmock
    GTest::gtest_main)
  hil_target_options(${name})
  foreach(executable IN LISTS ARG_RUNS)
    string(TOUPPER ${executable} upper)
    target_compile_definitions(${name} PRIVATE "${upper}_EXE=::hil::test::${executable}_exe()")
    add_dependencies(${name} ${executable})
  endforeach()
  list(LENGTH ARG_SOURCES source_count)
  if(HIL_UNITY_TESTS AND source_count GREATER 1)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON)
  endif()
  # gtest_discover_tests flattens a list given as LABELS, so the labels are set by a script that
  # CTest runs after discovery, on the discovered test list (TEST_INCLUDE_FILES keeps the order).
  gtest_discover_tests(${name} TEST_LIST ${name}_TESTS DISCOVERY_TIMEOUT 60)
  if("unit" IN_LIST ARG_LABELS OR "conformance" IN_LIST ARG_LABELS)
    add_dependencies(hil_asan_tests ${name})
  endif()
  # Every vcan test shares the one bus vcan0: a hilemu floods it with telemetry as board node 1
  # and the transport tests read every frame, so two at once would see each other's traffic.
  set(serial "")
  if("vcan" IN_LIST ARG_LABELS)
    set(serial " RUN_SERIAL TRUE")
  endif()
  # An executable that was not built (a tree that built only some targets) stands in CTest as the
  # one test ${name}_NOT_BUILT, which is "Not Run" and fails; it carries the labels too, so
  # `ctest -L unit` fails on it instead of leaving the executable's tests out without a word.
  set(label_script ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
  file(WRITE ${label_script} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\"${serial})\nelse()\n  set_tests_properties(${name}_NOT_BUILT PROPERTIES LABELS \"${ARG_LABELS}\"${serial})\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${label_script})
endfunction()

add_subdirectory(support)
add_subdirectory(unit/protocol)
add_subdirectory(unit/config)
add_subdirectory(unit/stack)
add_subdirectory(unit/emulator)
add_subdirectory(unit/transport)
add_subdirectory(unit/cli)
add_subdirectory(unit/bench)
add_subdirectory(unit/bench/platform)
add_subdirectory(unit/bench/faults)
add_subdirectory(unit/bench/report)
add_subdirectory(unit/bench/scenario)
add_subdirectory(unit/bench/perf)
add_subdirectory(unit/repo)
add_subdirectory(conformance)
add_subdirectory(meta)
add_subdirectory(integration/transport)
add_subdirectory(integration/hilemu)
add_subdirectory(integration/bench_conform)
add_subdirectory(integration/bench_links)
add_subdirectory(install)
include(${CMAKE_CURRENT_SOURCE_DIR}/scenarios.cmake)
if(HIL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(HIL_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()

# libFuzzer targets and their corpus replay (label fuzz): clang only, built by ci/fuzz.
option(HIL_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; ci/fuzz)" OFF)
if(HIL_FUZZ)
  add_subdirectory(fuzz)
endif()
