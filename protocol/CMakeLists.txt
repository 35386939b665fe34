# The wire codec. One list of sources serves the host library, the freestanding proof and the
# cross build, so what is tested is what runs on the microcontroller.
set(HIL_PROTOCOL_SOURCES
  src/budget.cpp
  src/can.cpp
  src/cobs.cpp
  src/crc32c.cpp
  src/dynamic.cpp
  src/error.cpp
  src/serial.cpp
  src/units.cpp)
list(TRANSFORM HIL_PROTOCOL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)

# Firmware rules: no exceptions, no RTTI anywhere in the codec.
set(HIL_PROTOCOL_EMBEDDED_FLAGS -fno-exceptions -fno-rtti)

add_library(hil_protocol STATIC ${HIL_PROTOCOL_SOURCES})
add_library(hil::protocol ALIAS hil_protocol)
target_include_directories(hil_protocol PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_features(hil_protocol PUBLIC cxx_std_20)
target_compile_options(hil_protocol PRIVATE ${HIL_PROTOCOL_EMBEDDED_FLAGS})
set_target_properties(hil_protocol PROPERTIES EXPORT_NAME protocol)
hil_target_options(hil_protocol)

# Built in every configuration so CI always proves the codec compiles freestanding.
add_library(hil_protocol_freestanding OBJECT ${HIL_PROTOCOL_SOURCES})
target_include_directories(hil_protocol_freestanding PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(hil_protocol_freestanding PRIVATE -ffreestanding ${HIL_PROTOCOL_EMBEDDED_FLAGS})
hil_target_options(hil_protocol_freestanding)

if(CMAKE_CROSSCOMPILING)
  # References every encode and decode path so arm-none-eabi-size reports the whole codec.
  add_executable(hil_protocol_size_probe tools/size_probe.cpp)
  target_link_libraries(hil_protocol_size_probe PRIVATE hil_protocol)
  target_compile_options(hil_protocol_size_probe PRIVATE ${HIL_PROTOCOL_EMBEDDED_FLAGS})
  hil_target_options(hil_protocol_size_probe)
endif()

if(HIL_BUILD_HOST)
  # Host-only text forms (logical values, hex, candump lines, golden-vector files): these use
  # std::string and files, so they live beside the codec, never inside it.
  add_library(hil_protocol_text STATIC
    text/src/candump.cpp
    text/src/text_format.cpp
    text/src/golden.cpp
    text/src/spec_tables.cpp
    text/src/wireshark_dissector.cpp)
  add_library(hil::protocol_text ALIAS hil_protocol_text)
  target_include_directories(hil_protocol_text PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/text/include> $<INSTALL_INTERFACE:include>)
  target_link_libraries(hil_protocol_text PUBLIC hil_protocol)
  set_target_properties(hil_protocol_text PROPERTIES EXPORT_NAME protocol_text)
  hil_target_options(hil_protocol_text)

  # Writes the SPEC.md message tables, the golden vectors and the Wireshark dissector from the
  # message table.
  add_executable(hil_protocol_gen tools/generator.cpp)
  target_link_libraries(hil_protocol_gen PRIVATE hil_protocol_text)
  hil_target_options(hil_protocol_gen)
endif()
