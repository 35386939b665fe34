# Install rules and the exported package: another project does
#   find_package(hilbench REQUIRED)
#   target_link_libraries(app PRIVATE hil::protocol hil::stack)
# and gets the hilbench and hilemu executables and the Wireshark dissector from the same prefix.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set_target_properties(hil_protocol PROPERTIES EXPORT_NAME protocol)
set_target_properties(hil_stack PROPERTIES EXPORT_NAME stack)

install(TARGETS hil_protocol hil_stack EXPORT hilbenchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The robot-file loader's header names the files' error type, hil/config/file_error.hpp.
install(DIRECTORY protocol/include/hil stack/include/hil config/include/hil DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS hilbench hilemu RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The Wireshark dissector generated from the message table (docs/wireshark.md).
install(FILES protocol/wireshark/hilbench.lua DESTINATION ${CMAKE_INSTALL_DATADIR}/hilbench/wireshark)

set(HIL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hilbench)
install(EXPORT hilbenchTargets NAMESPACE hil:: DESTINATION ${HIL_CMAKE_DIR})
configure_package_config_file(cmake/hilbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hilbenchConfig.cmake INSTALL_DESTINATION ${HIL_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hilbenchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hilbenchConfig.cmake
  ${PROJECT_BINARY_DIR}/hilbenchConfigVersion.cmake DESTINATION ${HIL_CMAKE_DIR})
