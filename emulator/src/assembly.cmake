# The emulator assembly (plant + firmware core + simulated clock + link queues), appended to the
# plant helper's hil_emulator target, which include()s this file.
target_sources(hil_emulator PRIVATE ${PROJECT_SOURCE_DIR}/emulator/src/emulator.cpp)

# The no-op Box2D profiling timer: nothing references it, so as a member of the static library
# the linker would never pull it in. As an object on the link line of every executable that
# links hil_emulator (hilemu, hilbench, the tests), it replaces libbox2d's timer in all of them.
add_library(hil_box2d_profile_timer OBJECT ${PROJECT_SOURCE_DIR}/emulator/src/box2d_profile_timer.cpp)
target_link_libraries(hil_box2d_profile_timer PRIVATE box2d::box2d)
hil_target_options(hil_box2d_profile_timer)
target_link_libraries(hil_emulator INTERFACE $<TARGET_OBJECTS:hil_box2d_profile_timer>)
