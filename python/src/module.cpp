// The `_hilbench` extension: the mission DSL of stack/ and the bench of bench/job as Python.
// The pure-Python package `hilbench` (python/hilbench/) re-exports it with the pytest plugin.
#include "bindings.hpp"

PYBIND11_MODULE(_hilbench, module) {
  module.doc() =
      "hilbench: write missions in the seed's Python DSL and run them on the bench "
      "(in process, over a pty against hilemu, over CAN or a serial port).";
  hil::python::bind_conditions(module);
  hil::python::bind_steps(module);
  hil::python::bind_results(module);
  hil::python::bind_bench(module);
}
