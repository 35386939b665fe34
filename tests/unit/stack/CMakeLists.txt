# Unit tests of the control stack; the closed-loop ones run against a kinematic platform double.
add_library(hil_stack_test_support STATIC support/kinematic_platform.cpp)
target_include_directories(hil_stack_test_support PUBLIC support)
target_link_libraries(hil_stack_test_support PUBLIC hil::stack hil::stack_config)
target_compile_definitions(hil_stack_test_support PRIVATE HIL_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../..")
hil_target_options(hil_stack_test_support)

hil_add_gtest(hil_stack_tests
  LABELS unit
  SOURCES
    kinematics_test.cpp
    trapezoid_test.cpp
    motor_adapter_test.cpp
    frames_odometry_test.cpp
    velocity_observer_test.cpp
    pid_drive_test.cpp
    motion_closed_loop_test.cpp
    steps_conditions_test.cpp
    speed_mode_test.cpp
    robot_file_test.cpp
  LIBS hil_stack_test_support)
