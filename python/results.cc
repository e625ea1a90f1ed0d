// A run's YAML files (config.yaml) as Python values for tadell.results,
// read by the same strict reader as the CLI's (config/loader.h), so the
// package needs no YAML library of its own.
#include <string>

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include "config/loader.h"
#include "config/scalars.h"

namespace tadell::python {

namespace py = pybind11;

namespace {

// A plain scalar as the YAML core schema types it; a quoted one is a string.
py::object Scalar(const YAML::Node& node) {
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return py::str(s);
  if (s == "null" || s == "~" || s.empty()) return py::none();
  bool b = false;
  if (config::internal::ParseScalar(node, &b)) return py::bool_(b);
  long long whole = 0;
  try {
    std::size_t used = 0;
    whole = std::stoll(s, &used);
    if (used == s.size()) return py::int_(whole);
  } catch (const std::exception&) {
  }
  double d = 0;
  if (config::internal::ParseScalar(node, &d)) return py::float_(d);
  return py::str(s);
}

py::object ToPython(const YAML::Node& node) {
  if (node.IsMap()) {
    py::dict d;
    for (const auto& kv : node) d[py::str(kv.first.Scalar())] = ToPython(kv.second);
    return d;
  }
  if (node.IsSequence()) {
    py::list l;
    for (const auto& v : node) l.append(ToPython(v));
    return l;
  }
  if (node.IsScalar()) return Scalar(node);
  return py::none();
}

}  // namespace

void BindResults(py::module_& m) {
  m.def(
      "load_yaml",
      [](const std::string& file) { return ToPython(config::LoadStrictYamlFile(file)); },
      py::arg("file"), "A YAML file (a run's config.yaml) as dicts, lists and scalars");
}

}  // namespace tadell::python
