#include "options.h"

#include <cmath>

#include <pybind11/numpy.h>

namespace tadell::python {

YAML::Node ToYaml(const py::handle& value, const std::string& where) {
  if (py::isinstance<py::bool_>(value)) return YAML::Node(value.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::str>(value)) return YAML::Node(value.cast<std::string>());
  if (py::isinstance<py::dict>(value)) {
    YAML::Node map(YAML::NodeType::Map);
    for (const auto& [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error(where + ": option names must be strings, got " +
                             std::string(py::repr(k)));
      const std::string key = k.cast<std::string>();
      if (v.is_none()) continue;  // None = the default
      map[key] = ToYaml(v, where + ": '" + key + "'");
    }
    return map;
  }
  if (py::isinstance<py::float_>(value) || py::isinstance<py::array>(value) ||
      py::hasattr(value, "__index__") || py::hasattr(value, "__float__")) {
    if (py::isinstance<py::array>(value) && py::cast<py::array>(value).ndim() > 0)
      return ToYaml(value.attr("tolist")(), where);
    if (!py::isinstance<py::float_>(value) && py::hasattr(value, "__index__"))
      return YAML::Node(std::string(py::str(value.attr("__index__")())));
    const double v = value.attr("__float__")().cast<double>();
    if (!std::isfinite(v))
      throw py::value_error(where + " must be finite, got " + std::string(py::repr(value)));
    return YAML::Node(std::string(py::repr(py::float_(v))));
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (const auto& v : value) seq.push_back(ToYaml(v, where));
    return seq;
  }
  throw py::type_error(where + ": unsupported value " + std::string(py::repr(value)));
}

}  // namespace tadell::python
