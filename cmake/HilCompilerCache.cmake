# Every compile of the host trees (release, asan, fuzz) goes through ccache,
# so a rebuild, a second tree with the same flags, or a clone in another folder reuses what was
# compiled before. base_dir is this clone's root: ccache rewrites the paths under it relative to
# the build directory before hashing, so /tmp/a/stack/src/x.cpp and /tmp/b/stack/src/x.cpp share
# one entry. It is set in the launcher, not the environment, so `cmake --build` run by hand uses
# the same keys as the ci/ scripts. The cache directory is ccache's own (CCACHE_DIR, else
# cache_dir of ccache.conf, else ~/.cache/ccache).
#
# The compiler sees the rewritten paths: __FILE__ (a gtest failure line) reads
# ../../../tests/unit/protocol/cobs_test.cpp, relative to the target's build directory, or
# ./tests/unit/protocol/cobs_test.cpp in a unity source, which includes files by absolute path.
option(HIL_CCACHE "Compile through ccache (Debian package ccache) with base_dir at the source tree" ON)
# Not the Cortex-M4 tree: its objects also write stack records (-fstack-usage,
# -fcallgraph-info=su; cmake/arm-none-eabi-cortex-m4.cmake) that the worst-case stack check
# reads, and a cache hit restores the object without them. The tree is 35 objects.
if(HIL_CCACHE AND HIL_CORTEX_M4_STACK_FLAGS)
  message(STATUS "Not compiling through ccache: this tree writes stack records a cache hit would not restore")
elseif(HIL_CCACHE)
  find_program(HIL_CCACHE_PROGRAM ccache)
  if(NOT HIL_CCACHE_PROGRAM)
    message(FATAL_ERROR "HIL_CCACHE is ON but ccache is not on PATH. Install it "
      "(apt-get install ccache; the ci/ scripts install it), or configure with -DHIL_CCACHE=OFF "
      "to compile without a cache.")
  endif()
  # C as well: a tree that enables it (firmware start-up code) gets the same cache.
  foreach(language C CXX)
    set(CMAKE_${language}_COMPILER_LAUNCHER env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      ${HIL_CCACHE_PROGRAM})
  endforeach()
  # The clone's root written as "." wherever the compiler would write it into an object: in the
  # debug information (with -g ccache hashes the build directory, unless it is mapped like this)
  # and in __FILE__ of a source included by absolute path (CMake's unity sources). So a clone
  # elsewhere hits the sanitizer, fuzz and unity objects too, and stack traces read ./tests/...
  add_compile_options(-ffile-prefix-map=${PROJECT_SOURCE_DIR}=.)
  message(STATUS "Compiling through ${HIL_CCACHE_PROGRAM} with base_dir ${PROJECT_SOURCE_DIR}")
endif()
