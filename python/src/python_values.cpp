// Python values as documents for the scenario file's readers, and where the calling Python code
// stands.
#include "bindings.hpp"

#include <cstdint>

namespace py = pybind11;

namespace hil::python {

CallerLocation caller_location() {
  PyFrameObject* frame = PyEval_GetFrame();  // borrowed
  if (frame == nullptr) return {"<python>", 0};
  PyCodeObject* code = PyFrame_GetCode(frame);  // new reference
  CallerLocation out{py::handle(reinterpret_cast<PyObject*>(code)).attr("co_filename").cast<std::string>(),
                     PyFrame_GetLineNumber(frame)};
  Py_DECREF(code);
  return out;
}

config::Value to_value(const py::handle& value, const std::string& where) {
  using config::Value;
  if (value.is_none()) return Value{};
  // bool before int: a Python bool is an int.
  if (py::isinstance<py::bool_>(value)) return Value{value.cast<bool>()};
  if (py::isinstance<py::int_>(value)) {
    try {
      return Value{value.cast<std::int64_t>()};
    } catch (const py::cast_error&) {
      throw py::value_error(where + ": " + py::repr(value).cast<std::string>() +
                            " is beyond a 64-bit whole number; give a smaller one");
    }
  }
  if (py::isinstance<py::float_>(value)) return Value{value.cast<double>()};
  if (py::isinstance<py::str>(value)) return Value{value.cast<std::string>()};
  if (py::isinstance<py::dict>(value)) {
    Value::Map map;
    for (const auto& [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) {
        throw py::type_error(where + ": key " + py::repr(key).cast<std::string>() +
                             " is not a str; write the keys as the scenario file does");
      }
      const std::string name = key.cast<std::string>();
      map.emplace_back(name, to_value(item, where + "." + name));
    }
    return Value{std::move(map)};
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    Value::List list;
    for (const py::handle item : value) {
      list.push_back(to_value(item, where + "[" + std::to_string(list.size()) + "]"));
    }
    return Value{std::move(list)};
  }
  throw py::type_error(where + ": " + py::repr(value).cast<std::string>() + " (" +
                       py::str(value.get_type().attr("__name__")).cast<std::string>() +
                       ") is not a value a scenario file can hold; give a dict, list, str, "
                       "number, bool or None");
}

}  // namespace hil::python
