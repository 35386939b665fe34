# libFuzzer targets, one executable per input surface, built only with HIL_FUZZ=ON in a clang
# tree (ci/fuzz: build/fuzz). The corpus under corpus/<name>/ holds the seeds and every crash
# found so far; the `fuzz`-labelled CTest tests replay it, so a fixed crash stays fixed.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HIL_FUZZ=ON needs clang for libFuzzer, but the compiler is "
    "${CMAKE_CXX_COMPILER_ID}. Configure a separate tree with -DCMAKE_CXX_COMPILER=clang++-14 "
    "(ci/fuzz does that in build/fuzz).")
endif()
# Without coverage instrumentation in the libraries the fuzzer would mutate blind.
if(NOT HIL_SANITIZE MATCHES "fuzzer-no-link")
  message(FATAL_ERROR "HIL_FUZZ=ON needs the libraries instrumented for coverage, but "
    "HIL_SANITIZE is '${HIL_SANITIZE}'. Configure with -DHIL_SANITIZE=address,undefined,fuzzer-no-link.")
endif()

add_custom_target(hil_fuzzers)

# hil_add_fuzzer(<name> SOURCES <file>... LIBS <target>...) builds fuzz_<name> and a CTest test
# fuzz.<name>.corpus that runs every input of corpus/<name>/ once (-runs=0: no mutation).
function(hil_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/)
  add_executable(fuzz_${name} ${ARG_SOURCES})
  target_link_libraries(fuzz_${name} PRIVATE ${ARG_LIBS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  hil_target_options(fuzz_${name})
  add_dependencies(hil_fuzzers fuzz_${name})
  # The input that fails is already in the corpus: its copy goes to the build tree.
  add_test(NAME fuzz.${name}.corpus
    COMMAND fuzz_${name} -runs=0 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/replay-${name}-
            ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/corpus/${name})
  # The replay is a few dozen small inputs: seconds even under ASan on a loaded machine.
  set_tests_properties(fuzz.${name}.corpus PROPERTIES LABELS fuzz TIMEOUT 120)
endfunction()

hil_add_fuzzer(deframer SOURCES deframer_fuzz.cpp LIBS hil::protocol)
hil_add_fuzzer(can_decoder SOURCES can_decoder_fuzz.cpp LIBS hil::protocol)
hil_add_fuzzer(robot_loader SOURCES robot_loader_fuzz.cpp LIBS hil::stack_config)
hil_add_fuzzer(plant_loader SOURCES plant_loader_fuzz.cpp LIBS hil::plant hil::config)
# The plant fuzzer links the fixture maps next to its temporary plant file.
target_link_libraries(fuzz_plant_loader PRIVATE hil_test_build_paths)
hil_add_fuzzer(candump_reader SOURCES candump_reader_fuzz.cpp LIBS hil::protocol_text)
hil_add_fuzzer(scenario_loader SOURCES scenario_loader_fuzz.cpp LIBS hil::bench_scenario)
target_link_libraries(fuzz_scenario_loader PRIVATE hil_test_build_paths)
