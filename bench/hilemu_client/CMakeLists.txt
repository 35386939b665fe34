# The bench's side of a spawned hilemu: starting and stopping the process, and its control
# channel (ground truth in, plant and firmware faults out).
add_library(hil_bench_hilemu_client STATIC
  src/hilemu_control.cpp
  src/hilemu_process.cpp
)
add_library(hil::bench_hilemu_client ALIAS hil_bench_hilemu_client)
hil_bench_part(hil_bench_hilemu_client
  PUBLIC hil::bench_faults hil::emulator hil::transport
  PRIVATE nlohmann_json::nlohmann_json)
