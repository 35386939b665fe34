# Helpers shared by test areas: running a command with stdout and stderr apart, and tshark with the
# generated Wireshark dissector compared field by field with the bench's decoder.
add_library(hil_test_support STATIC command_run.cpp tshark.cpp)
target_include_directories(hil_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hil_test_support PUBLIC hil::protocol_text)
target_compile_definitions(hil_test_support PRIVATE HIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hil_target_options(hil_test_support)
