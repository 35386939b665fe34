// Where a test finds the source tree (fixtures, docs), the build tree, and the executables it
// starts. hil_add_gtest (tests/CMakeLists.txt) force-includes this header and defines
// HIL_SOURCE_DIR and HIL_BINARY_DIR (and HILBENCH_EXE, HILEMU_EXE for a test that RUNS them) as
// calls of these functions, so the tests write std::string(HIL_SOURCE_DIR) + "/fixtures/...".
// The paths are compiled into build_paths.cpp alone: no other test object names the clone it
// was built in, and ccache shares them between clones in different folders.
#pragma once

namespace hil::test {

[[nodiscard]] const char* source_dir();
[[nodiscard]] const char* binary_dir();
[[nodiscard]] const char* hilbench_exe();
[[nodiscard]] const char* hilemu_exe();

}  // namespace hil::test
