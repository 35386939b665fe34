#include "build_paths.hpp"

namespace hil::test {

const char* source_dir() { return HIL_TEST_SOURCE_DIR; }
const char* binary_dir() { return HIL_TEST_BINARY_DIR; }
const char* hilbench_exe() { return HIL_TEST_HILBENCH_EXE; }
const char* hilemu_exe() { return HIL_TEST_HILEMU_EXE; }

}  // namespace hil::test
