# Cross toolchain for an STM32-class Cortex-M4F (Debian gcc-arm-none-eabi,
# libstdc++-arm-none-eabi-newlib): the protocol codec, the firmware core and the STM32 images.
# Used by the `cortex-m4` preset with HIL_BUILD_HOST=OFF.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
# No OS to run test executables on: compiler checks build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

set(HIL_CORTEX_M4_FLAGS "-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16")
# Every object records its stack frames and calls (-fstack-usage, -fcallgraph-info=su) for the
# worst-case stack of the images (ci/firmware-images).
set(HIL_CORTEX_M4_STACK_FLAGS "-fstack-usage -fcallgraph-info=su")
set(CMAKE_C_FLAGS_INIT "${HIL_CORTEX_M4_FLAGS} ${HIL_CORTEX_M4_STACK_FLAGS} -ffunction-sections -fdata-sections")
# -Wno-psabi: GCC notes a std::span ABI change of GCC 7.1 that cannot affect code built by one compiler.
# -fno-threadsafe-statics: one thread, so function-local statics need no guard calls.
set(CMAKE_CXX_FLAGS_INIT
    "${HIL_CORTEX_M4_FLAGS} ${HIL_CORTEX_M4_STACK_FLAGS} -ffunction-sections -fdata-sections -fno-exceptions -fno-rtti -fno-threadsafe-statics -Wno-psabi")
# newlib-nano with stubbed system calls: enough to link the size probe, which never runs. The
# images bring their own start-up (-nostartfiles) and check that no allocator is linked.
set(CMAKE_EXE_LINKER_FLAGS_INIT "--specs=nano.specs --specs=nosys.specs -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)
