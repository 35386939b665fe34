# The control stack (Eigen only) and, separately, its robot-file loader (on hil::config, yaml-cpp
# inside), so that consumers of hil::stack need no YAML library. The loader's header (hil/stack/robot_file.hpp)
# lives with the stack's and includes no yaml-cpp header.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_library(hil_stack
  src/frames.cpp
  src/wheels.cpp
  src/kinematics.cpp
  src/motor_adapter.cpp
  src/pid.cpp
  src/drive.cpp
  src/trapezoid.cpp
  src/profiled_pid.cpp
  src/odometry.cpp
  src/accel_calibration.cpp
  src/velocity_observer.cpp
  src/motion_guard.cpp
  src/motion.cpp
  src/step.cpp
  src/condition.cpp
  src/motion_step.cpp
  src/composite_steps.cpp
  src/speed_mode_step.cpp
  src/runner.cpp
)
add_library(hil::stack ALIAS hil_stack)
target_include_directories(hil_stack PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(hil_stack PUBLIC Eigen3::Eigen)
target_compile_features(hil_stack PUBLIC cxx_std_20)
hil_target_options(hil_stack)

# The reader and the unit parser are hil::config's, shared with the plant and scenario loaders.
add_library(hil_stack_config src/config/robot_file.cpp)
add_library(hil::stack_config ALIAS hil_stack_config)
target_link_libraries(hil_stack_config PUBLIC hil_stack hil::config)
hil_target_options(hil_stack_config)
