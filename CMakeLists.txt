cmake_minimum_required(VERSION 3.25)
project(hilbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# A cross build for a microcontroller builds the protocol codec, the firmware core and the STM32
# images (stm32/): everything else needs an OS.
option(HIL_BUILD_HOST "Build the host layers (stack, emulator, bench) and their tests" ON)
option(HIL_BUILD_TESTS "Build the test suite" ${HIL_BUILD_HOST})
option(HIL_BUILD_BENCHMARKS "Build the Google Benchmark targets (not part of the test run)" ${HIL_BUILD_HOST})
set(HIL_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined")
# The Python package (python/). A sanitized extension cannot load into an uninstrumented Python,
# so sanitizer builds leave it out.
if(HIL_SANITIZE)
  set(hil_python_default OFF)
else()
  set(hil_python_default ${HIL_BUILD_HOST})
endif()
option(HIL_BUILD_PYTHON "Build the Python package hilbench (pybind11)" ${hil_python_default})

include(cmake/HilTargetOptions.cmake)
include(cmake/HilCompilerCache.cmake)

# Sanitizers instrument every target alike: a half-instrumented binary reports false positives.
if(HIL_SANITIZE)
  # vptr checks need RTTI, which the portable firmware core and codec are built without.
  add_compile_options(-fsanitize=${HIL_SANITIZE} -fno-sanitize=vptr -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${HIL_SANITIZE})
endif()

add_subdirectory(protocol)
if(HIL_BUILD_HOST)
  add_subdirectory(config)
  add_subdirectory(stack)
  add_subdirectory(transport)
  add_subdirectory(cli)
  add_subdirectory(emulator)
  add_subdirectory(bench)
  # The two executables a user runs sit where an installed tree has them (bin/), at the same
  # path in every build tree: build/release/bin/hilbench and build/release/bin/hilemu. hilbench
  # finds the hilemu it spawns next to itself, in both.
  set_target_properties(hilbench hilemu PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  if(HIL_BUILD_PYTHON)
    add_subdirectory(python)
  endif()
elseif(CMAKE_CROSSCOMPILING)
  # The firmware images: the core from its own CMakeLists (one list of core sources for hilemu
  # and the chip), and the STM32 port around it.
  add_subdirectory(emulator/firmware)
  add_subdirectory(stm32)
endif()

if(HIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HIL_BUILD_HOST)
  include(cmake/HilInstall.cmake)
endif()

# The Python extension links the static libraries into a shared object, so every static library
# is built position independent (executables keep the compiler's default).
function(hil_static_libraries_position_independent directory)
  get_property(targets DIRECTORY ${directory} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(target IN LISTS targets)
    get_target_property(type ${target} TYPE)
    if(type STREQUAL "STATIC_LIBRARY")
      set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
    endif()
  endforeach()
  get_property(subdirectories DIRECTORY ${directory} PROPERTY SUBDIRECTORIES)
  foreach(subdirectory IN LISTS subdirectories)
    hil_static_libraries_position_independent(${subdirectory})
  endforeach()
endfunction()
if(HIL_BUILD_PYTHON)
  hil_static_libraries_position_independent(${PROJECT_SOURCE_DIR})
endif()
