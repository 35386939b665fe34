# cmake -DCXX=<compiler> -DINCLUDE=<stack/include> -DSOURCE=<wheel_ids_misuse.cpp> [-DCASE=<CASE>]
#       -P check_compile.cmake
# Without CASE: the source must compile. With CASE: compiling with -DHIL_CASE_<CASE> must fail, and
# the compiler must name the line marked "refused: <CASE>", so an unrelated error (a typo, a
# missing header) does not pass for the refusal the test is about.
foreach(var CXX INCLUDE SOURCE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_compile.cmake: -D${var}=... is required")
  endif()
endforeach()

set(define "")
if(DEFINED CASE)
  set(define "-DHIL_CASE_${CASE}")
endif()
execute_process(
  COMMAND ${CXX} -std=c++20 -fsyntax-only -I${INCLUDE} ${define} ${SOURCE}
  RESULT_VARIABLE result
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output)

if(NOT DEFINED CASE)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "the control (correct use of the wheel types) does not compile:\n${output}")
  endif()
  return()
endif()

file(STRINGS ${SOURCE} lines)
set(number 0)
set(marked "")
foreach(line IN LISTS lines)
  math(EXPR number "${number} + 1")
  if(line MATCHES "// refused: ${CASE}$")
    set(marked ${number})
  endif()
endforeach()
if(marked STREQUAL "")
  message(FATAL_ERROR "${SOURCE} has no line marked 'refused: ${CASE}'")
endif()
if(result EQUAL 0)
  message(FATAL_ERROR "case ${CASE} compiled: the wheel types let line ${marked} of ${SOURCE} through")
endif()
get_filename_component(name ${SOURCE} NAME)
if(NOT output MATCHES "${name}:${marked}:")
  message(FATAL_ERROR "case ${CASE} failed to compile, but not at line ${marked}:\n${output}")
endif()
message(STATUS "case ${CASE}: refused at ${name}:${marked}, as it must be")
