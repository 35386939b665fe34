# Header-only helpers more than one part uses (overloaded.hpp: the visitor for std::visit).
add_library(hil_bench_common INTERFACE)
add_library(hil::bench_common ALIAS hil_bench_common)
target_include_directories(hil_bench_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
