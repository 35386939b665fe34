# Installs this build into a scratch prefix and builds a tiny outside project against it with
# find_package(hilbench): proves the exported package is complete (headers, libraries, Eigen, the
# Wireshark dissector), that bin/hilbench and bin/hilemu run, and that the Python package imports
# from the prefix.
add_test(NAME install.consumer_builds_against_installed_tree
  COMMAND ${CMAKE_COMMAND}
    -DHIL_BINARY_DIR=${PROJECT_BINARY_DIR}
    -DHIL_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer-check
    "-DPYTHON_EXECUTABLE=$<$<BOOL:${HIL_BUILD_PYTHON}>:${Python3_EXECUTABLE}>"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/check_consumer.cmake)
set_tests_properties(install.consumer_builds_against_installed_tree PROPERTIES
  LABELS integration TIMEOUT 300)
