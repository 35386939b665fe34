// The mission steps of stack/include/hil/stack/dsl.hpp with the seed's keyword arguments and
// units (cm, degrees, fractions of max speed). The C++ DSL checks every argument: its
// std::invalid_argument reaches Python as ValueError with the same words.
#include <pybind11/stl.h>

#include <optional>
#include <variant>
#include <vector>

#include "bindings.hpp"
#include "hil/bench/scenario/scenario_file.hpp"
#include "hil/stack/dsl.hpp"

namespace py = pybind11;
using namespace pybind11::literals;

namespace hil::python {
namespace {

namespace dsl = stack::dsl;
using bench::scenario::CodeStep;
using OptionalCondition = std::optional<stack::Condition>;

CodeStep code_step(stack::Step step, std::string kind) {
  return {.step = std::move(step), .kind = std::move(kind), .line = caller_location().line};
}

// The composites' children: expectations are judged per top-level mission step, as in a
// scenario file, so one on a child would never be checked; that is refused, not dropped.
std::vector<stack::Step> children(const std::vector<CodeStep>& steps, const char* composite) {
  std::vector<stack::Step> out;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!std::get<config::Value::Map>(steps[i].expect.data).empty()) {
      throw py::value_error(std::string(composite) + ": step " + std::to_string(i + 1) + " (" +
                            steps[i].step.name() +
                            ") has expectations, which are judged per mission step; call "
                            ".expect() on the " + composite + " itself, or pass the steps as a "
                            "list to Bench.run");
    }
    out.push_back(steps[i].step);
  }
  return out;
}

template <class Factory>
void def_drive(py::module_& m, const char* kind, Factory factory, const char* direction) {
  const std::string doc =
      std::string("Drive ") + direction +
      ".\n\n"
      "cm: distance along the travel direction, cm, > 0.\n"
      "speed: fraction of the robot's max speed, (0, 1].\n"
      "until: a Condition that ends the step; give cm= or until= or both (first wins).\n"
      "heading_deg: world heading to hold, degrees counter-clockwise; default: the heading at "
      "the start.\n"
      "name: the step's name in results and traces; default: generated from the arguments.";
  m.def(
      kind,
      [factory, kind](std::optional<double> cm, double speed, OptionalCondition until,
                      std::optional<double> heading_deg, std::string name) {
        return code_step(factory(dsl::DriveOptions{cm, speed, std::move(until), heading_deg,
                                                   std::move(name)}),
                         kind);
      },
      py::kw_only(), "cm"_a = py::none(), "speed"_a = 1.0, "until"_a = py::none(),
      "heading_deg"_a = py::none(), "name"_a = "", doc.c_str());
}

template <class Factory>
void def_turn(py::module_& m, const char* kind, Factory factory, const char* direction) {
  const std::string doc = std::string("Turn ") + direction +
                          " on the spot.\n\n"
                          "degrees: heading change, degrees, > 0.\n"
                          "speed: fraction of the robot's max turn rate, (0, 1].\n"
                          "until: a Condition that ends the step; give degrees= or until= or both.\n"
                          "name: the step's name in results and traces.";
  m.def(
      kind,
      [factory, kind](std::optional<double> degrees, double speed, OptionalCondition until,
                      std::string name) {
        return code_step(factory(dsl::TurnOptions{degrees, speed, std::move(until), std::move(name)}),
                         kind);
      },
      py::kw_only(), "degrees"_a = py::none(), "speed"_a = 1.0, "until"_a = py::none(),
      "name"_a = "", doc.c_str());
}

}  // namespace

void bind_steps(py::module_& m) {
  py::class_<CodeStep>(m, "Step",
                       "One mission step, built by drive_forward(), turn_left(), seq(), ...")
      .def_property_readonly("name", [](const CodeStep& s) { return s.step.name(); },
                             "The step's name in results and traces, e.g. drive_forward(cm=30).")
      .def_readonly("kind", &CodeStep::kind, "The DSL function that built the step.")
      .def(
          "expect",
          [](const CodeStep& self, const py::kwargs& keys) {
            CodeStep out = self;
            out.expect = to_value(keys, "expect");
            out.expect_source = caller_location().text() + ": " + self.step.name() + ".expect()";
            return out;
          },
          "A copy of this step with expectations, in the keys of a scenario file's "
          "mission[].expect (docs/scenario-file.md): reason, wheels, commands, duration, ... "
          "e.g. .expect(reason='distance_reached', wheels={'front_left': 'forward', ...}).")
      .def("__repr__", [](const CodeStep& s) { return "<Step " + s.step.name() + ">"; });

  def_drive(m, "drive_forward", &dsl::drive_forward, "forward");
  def_drive(m, "drive_backward", &dsl::drive_backward, "backward");
  def_drive(m, "strafe_left", &dsl::strafe_left, "sideways to the left (mecanum only)");
  def_drive(m, "strafe_right", &dsl::strafe_right, "sideways to the right (mecanum only)");
  m.def(
      "drive_angle",
      [](double angle_deg, std::optional<double> cm, double speed, OptionalCondition until,
         std::optional<double> heading_deg, std::string name) {
        return code_step(dsl::drive_angle(angle_deg, dsl::DriveOptions{cm, speed, std::move(until),
                                                                       heading_deg, std::move(name)}),
                         "drive_angle");
      },
      "angle_deg"_a, py::kw_only(), "cm"_a = py::none(), "speed"_a = 1.0, "until"_a = py::none(),
      "heading_deg"_a = py::none(), "name"_a = "",
      "Drive in a body-frame direction: angle_deg 0 forward, +90 right, -90 left, 180 backward "
      "(degrees). The other arguments as drive_forward().");
  def_turn(m, "turn_left", &dsl::turn_left, "left (counter-clockwise)");
  def_turn(m, "turn_right", &dsl::turn_right, "right (clockwise)");
  m.def(
      "wait_seconds",
      [](double seconds) { return code_step(dsl::wait_seconds(seconds), "wait"); }, "seconds"_a,
      "Stand still for `seconds` (s, > 0).");
  m.def(
      "wait_until",
      [](stack::Condition condition, std::string name) {
        return code_step(dsl::wait_until(std::move(condition), std::move(name)), "wait_until");
      },
      "condition"_a, py::kw_only(), "name"_a = "", "Stand still until `condition` holds.");
  m.def(
      "set_speed_mode",
      [](bool enabled) { return code_step(dsl::set_speed_mode(enabled), "set_speed_mode"); },
      "enabled"_a,
      "Switch the firmware's Speed Mode on or off and wait for its acknowledgement. While it is "
      "on, cm= and degrees= goals are rejected: use until=.");
  m.def(
      "seq",
      [](const std::vector<CodeStep>& steps, std::string name) {
        return code_step(dsl::seq(children(steps, "seq"), std::move(name)), "seq");
      },
      "steps"_a, py::kw_only(), "name"_a = "seq",
      "Run the steps in order; the first that does not succeed ends the sequence.");
  m.def(
      "parallel",
      [](const std::vector<CodeStep>& steps, std::string name) {
        return code_step(dsl::parallel(children(steps, "parallel"), std::move(name)), "parallel");
      },
      "steps"_a, py::kw_only(), "name"_a = "parallel",
      "Run the steps together until all have ended; at most one may drive the chassis. The "
      "first failure cancels the others.");
  m.def(
      "timeout",
      [](const CodeStep& step, double seconds) {
        CodeStep out = step;
        out.step = dsl::timeout(step.step, seconds);
        return out;
      },
      "step"_a, "seconds"_a, "End `step` with reason `timeout` if it still runs after `seconds` (s).");
}

}  // namespace hil::python
