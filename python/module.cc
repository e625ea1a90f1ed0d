// The `tadell` Python module (docs/python.md): the learners, domains and
// policy gradient of the same libraries as the CLI. Each binding file adds
// its part (learners.cc, domains.cc, pg.cc, results.cc, supervised.cc); the
// library's errors become ValueError with their message.
#include <pybind11/pybind11.h>

#include "core/check.h"
#include "core/version.h"

namespace tadell::python {
namespace py = pybind11;
void BindLearners(py::module_& m);
void BindDomains(py::module_& m);
void BindPolicyGradient(py::module_& m);
void BindResults(py::module_& m);
void BindSupervised(py::module_& m);
}  // namespace tadell::python

PYBIND11_MODULE(_tadell, m) {
  namespace py = pybind11;
  m.doc() = "tadell: lifelong reinforcement learning with task descriptors (C++ core)";
  // InputError (bad input, divergence) and CheckError (a broken
  // precondition) are both reported to Python as ValueError with the
  // library's message; neither may end the interpreter.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const tadell::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const tadell::CheckError& e) {
      PyErr_SetString(PyExc_ValueError,
                      (std::string("internal check failed: ") + e.what()).c_str());
    }
  });
  tadell::python::BindLearners(m);
  tadell::python::BindDomains(m);
  tadell::python::BindPolicyGradient(m);
  tadell::python::BindResults(m);
  tadell::python::BindSupervised(m);
  m.attr("__version__") = tadell::Version();
}
