# Seeded fault injection: the fault spec and timeline, the scheduler and engine, the serial and
# CAN fault channels and the faulty endpoint, and the appliers that put plant and firmware faults
# on the in-process emulator.
add_library(hil_bench_faults STATIC
  src/active_link_faults.cpp
  src/can_fault_channel.cpp
  src/can_wire.cpp
  src/emulator_applier.cpp
  src/engine.cpp
  src/fault_spec.cpp
  src/faulty_endpoint.cpp
  src/inproc_link_faults.cpp
  src/plant_knobs.cpp
  src/rng.cpp
  src/scheduler.cpp
  src/serial_fault_channel.cpp
)
add_library(hil::bench_faults ALIAS hil_bench_faults)
hil_bench_part(hil_bench_faults
  PUBLIC hil::emulator hil::transport hil::protocol
  PRIVATE hil::bench_common hil::stack)
