# hil_config: the one strict YAML field reader and the one quantity parser of every file the
# project reads (robot, plant, map and scenario files). yaml-cpp stays inside: its public headers
# include none.
find_package(yaml-cpp REQUIRED)

add_library(hil_config STATIC
  src/fields.cpp
  src/nearest_key.cpp
  src/quantity.cpp
  src/unit_table.cpp
  src/yaml_document.cpp
)
add_library(hil::config ALIAS hil_config)
target_include_directories(hil_config PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(hil_config PRIVATE yaml-cpp)
target_compile_features(hil_config PUBLIC cxx_std_20)
hil_target_options(hil_config)
