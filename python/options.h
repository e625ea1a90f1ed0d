// Keyword arguments onto the library's options structs (config/schema.h):
// the kwargs become a YAML mapping read by the same config::Reader as a
// config file, so every option has the CLI's name, default, type and range
// check, and a bad value is a ValueError whose message names the key
// ("TaDeLL: 'mu' must be >= 0, got -1"). OptionsDict is the way back: every
// field's value, defaults included.
#pragma once

#include <string>
#include <type_traits>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <yaml-cpp/yaml.h>

#include "config/loader.h"
#include "config/schema.h"
#include "core/enum_names.h"

namespace tadell::python {

namespace py = pybind11;

// A Python value as YAML: bool, whole number, finite float, str, a mapping
// of them or a sequence (list, tuple, 1-D array). `where` names it in errors.
YAML::Node ToYaml(const py::handle& value, const std::string& where);

// Reads `kwargs` into `options`; errors are prefixed by `who`.
template <config::Visitable T>
void ReadOptions(const py::dict& kwargs, const std::string& who, T& options) {
  const YAML::Node node = ToYaml(kwargs, who);
  config::Context ctx(who);
  config::Reader::Read(node, "", ctx, options);
  ctx.ThrowIfErrors();
}

// Calls f(section) on the nested options struct named `name` of a
// Visitable (e.g. MethodOptions' "tadell").
template <class F>
struct SectionPicker {
  const std::string& name;
  F f;
  template <class S, class... Rest>
  void operator()(const char* key, S& value, const char*, const Rest&...) {
    if constexpr (config::Visitable<S>)
      if (name == key) f(value);
  }
};

// Reads `kwargs` into the section `section` of `all`.
template <config::Visitable T>
void ReadSection(const py::dict& kwargs, const std::string& who, const std::string& section,
                 T& all) {
  auto read = [&](auto& value) { ReadOptions(kwargs, who, value); };
  SectionPicker<decltype(read)> picker{section, read};
  all.Visit(picker);
}

// Every field of an options struct as a dict (enums by name, auto as "auto").
class DictWriter {
 public:
  explicit DictWriter(py::dict& out) : out_(out) {}

  template <class T, class... Constraint>
  void operator()(const char* key, T& value, const char* /*doc*/, const Constraint&...) {
    if constexpr (config::Visitable<T>) {
      py::dict nested;
      DictWriter w(nested);
      value.Visit(w);
      out_[key] = nested;
    } else if constexpr (NamedEnum<T>) {
      out_[key] = ToString(value);
    } else if constexpr (std::is_same_v<T, config::AutoNumber>) {
      out_[key] = value.is_auto ? py::object(py::str("auto")) : py::object(py::float_(value.value));
    } else {
      out_[key] = py::cast(value);
    }
  }

 private:
  py::dict& out_;
};

template <config::Visitable T>
py::dict OptionsDict(T& options) {
  py::dict out;
  DictWriter w(out);
  options.Visit(w);
  return out;
}

// The dict of the section `section` of `all`.
template <config::Visitable T>
py::dict SectionDict(T& all, const std::string& section) {
  py::dict out;
  auto write = [&](auto& value) { out = OptionsDict(value); };
  SectionPicker<decltype(write)> picker{section, write};
  all.Visit(picker);
  return out;
}

}  // namespace tadell::python
