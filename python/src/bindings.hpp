#pragma once
// The parts of the `_hilbench` extension module, each binding one area onto the module.
#include <pybind11/pybind11.h>

#include <string>

#include "hil/config/value.hpp"

namespace hil::python {

// Where the Python code that called into the extension stands, as "file:line" (the innermost
// Python frame), for messages that point at the user's mission code.
struct CallerLocation {
  std::string file;
  int line = 0;
  [[nodiscard]] std::string text() const { return file + ":" + std::to_string(line); }
};
[[nodiscard]] CallerLocation caller_location();

// A Python value made of dicts, lists, str, int, float, bool and None as a document the scenario
// file's readers check with their own rules and words. Anything else raises TypeError naming
// `where`.
[[nodiscard]] config::Value to_value(const pybind11::handle& value, const std::string& where);

void bind_conditions(pybind11::module_& module);
void bind_steps(pybind11::module_& module);
void bind_results(pybind11::module_& module);
void bind_bench(pybind11::module_& module);

}  // namespace hil::python
