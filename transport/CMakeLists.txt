# The transports: byte-stream and CAN-frame endpoints (serial, pty, SocketCAN, in-process) and the
# pcapng capture format. Links hil::protocol for its CanFrame and capture constants.
find_package(Boost REQUIRED)

add_library(hil_transport
  src/baud_rate.cpp
  src/can_endpoint.cpp
  src/endpoint.cpp
  src/fd_byte_endpoint.cpp
  src/fd_wait.cpp
  src/inproc.cpp
  src/link_spec.cpp
  src/lock_holder.cpp
  src/open_link.cpp
  src/pcapng_writer.cpp
  src/pty_pair.cpp
  src/raw_tty.cpp
  src/tty_endpoint.cpp
)
add_library(hil::transport ALIAS hil_transport)
target_include_directories(hil_transport PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE src)
target_link_libraries(hil_transport PUBLIC hil::protocol PRIVATE Boost::headers)
hil_target_options(hil_transport)
# GCC 12 flags a null dereference inside Asio's own scheduler once it is inlined here (a false
# positive in /usr/include code); the rest of the layer keeps the warning.
set_source_files_properties(src/can_endpoint.cpp PROPERTIES COMPILE_OPTIONS -Wno-null-dereference)
