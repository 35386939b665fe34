// The until= conditions of stack/include/hil/stack/condition.hpp, combinable as in C++:
// any_of / all_of / then, and `a | b`, `a & b` for any_of([a, b]) and all_of([a, b]).
// `custom` is left out: a Python predicate would need the GIL on every control tick, which the
// bench releases while a mission runs.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "hil/stack/condition.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace hil::python {

void bind_conditions(py::module_& m) {
  namespace dsl = stack::dsl;
  py::class_<stack::Condition>(m, "Condition",
                               "A stop condition for until= and wait_until(). Combine with "
                               "any_of/all_of/then, or a | b and a & b.")
      .def("__repr__", &stack::Condition::describe)
      .def("__or__", [](const stack::Condition& a, const stack::Condition& b) {
        return dsl::any({a, b});
      })
      .def("__and__", [](const stack::Condition& a, const stack::Condition& b) {
        return dsl::all({a, b});
      });

  m.def("after_seconds", &dsl::after_seconds, "seconds"_a,
        "Holds once `seconds` (s, > 0) have passed since the step started.");
  m.def("after_cm", &dsl::after_cm, "cm"_a,
        "Holds once the robot travelled `cm` (cm of path, wheel odometry, > 0) since the step "
        "started. Needs wheel feedback, so Speed Mode rejects it.");
  m.def("after_degrees", &dsl::after_degrees, "degrees"_a,
        "Holds once the robot rotated `degrees` (absolute, IMU, > 0) since the step started.");
  m.def("stall_detected", &dsl::stall_detected, "port"_a, "threshold_rad_s"_a, "duration_s"_a,
        "Holds when the wheel on motor `port` is commanded faster than `threshold_rad_s` (rad/s) "
        "but measured slower, for `duration_s` (s).");
  m.def("digital_is", &dsl::digital_is, "port"_a, "level"_a,
        "Holds while digital input `port` (0..15) reads `level` (True: high).");
  m.def("analog_above", &dsl::analog_above, "port"_a, "counts"_a,
        "Holds while analog input `port` (0..15) reads above `counts` (0..4095).");
  m.def("analog_below", &dsl::analog_below, "port"_a, "counts"_a,
        "Holds while analog input `port` (0..15) reads below `counts` (0..4095).");
  m.def("any_of", &dsl::any, "conditions"_a, "Holds when any of the conditions holds.");
  m.def("all_of", &dsl::all, "conditions"_a, "Holds when all of the conditions hold at once.");
  m.def("then", &dsl::then, "first"_a, "second"_a,
        "`first` must hold once; from then on `second`, started at that moment, decides.");
}

}  // namespace hil::python
