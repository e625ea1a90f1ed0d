#include "convert.h"

#include <cmath>
#include <limits>

#include "core/rng.h"

namespace tadell::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string Shape(const Array& a) {
  std::string out = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    out += (i ? ", " : "") + std::to_string(a.shape(i)) + (a.ndim() == 1 ? "," : "");
  return out + ")";
}

// obj as a C-ordered float64 array of `ndim` dimensions with finite entries.
Array AsArray(const py::handle& obj, const std::string& name, py::ssize_t ndim) {
  if (obj.is_none() || py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) ||
      py::isinstance<py::dict>(obj))
    throw py::type_error(name + " must be an array of numbers, got " +
                         std::string(py::str(py::type::of(obj).attr("__name__"))));
  if (py::isinstance<py::array>(obj) && py::cast<py::array>(obj).dtype().kind() == 'c')
    throw py::type_error(name + " must be real, got a complex array");
  Array a;
  try {
    a = Array::ensure(obj);
  } catch (const py::error_already_set&) {
    a = Array();
  }
  if (!a) {
    PyErr_Clear();
    throw py::type_error(name + " must be an array of numbers");
  }
  if (a.ndim() != ndim)
    throw py::value_error(name + " must have " + std::to_string(ndim) + " dimension" +
                          (ndim == 1 ? "" : "s") + ", got shape " + Shape(a));
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(p[i]))
      throw py::value_error(name + " must be finite, got " +
                            std::string(py::str(py::float_(p[i]))) + " at flat index " +
                            std::to_string(i));
  return a;
}

void CheckDim(const Array& a, const std::string& name, int axis, Eigen::Index want) {
  if (want >= 0 && a.shape(axis) != want)
    throw py::value_error(name + " has shape " + Shape(a) + "; dimension " + std::to_string(axis) +
                          " must be " + std::to_string(want));
}

}  // namespace

Eigen::VectorXd Vector(const py::handle& obj, const std::string& name, Eigen::Index n) {
  const Array a = AsArray(obj, name, 1);
  CheckDim(a, name, 0, n);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

Eigen::MatrixXd Matrix(const py::handle& obj, const std::string& name, Eigen::Index rows,
                       Eigen::Index cols) {
  const Array a = AsArray(obj, name, 2);
  CheckDim(a, name, 0, rows);
  CheckDim(a, name, 1, cols);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  return Eigen::Map<const RowMajor>(a.data(), a.shape(0), a.shape(1));
}

std::vector<Eigen::MatrixXd> Matrices(const py::handle& obj, const std::string& name,
                                      Eigen::Index count, Eigen::Index rows, Eigen::Index cols) {
  const Array a = AsArray(obj, name, 3);
  CheckDim(a, name, 0, count);
  CheckDim(a, name, 1, rows);
  CheckDim(a, name, 2, cols);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  std::vector<Eigen::MatrixXd> out;
  const py::ssize_t r = a.shape(1), c = a.shape(2);
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    out.emplace_back(Eigen::Map<const RowMajor>(a.data() + i * r * c, r, c));
  return out;
}

long long Whole(const py::handle& obj, const std::string& name, long long lo, long long hi) {
  if (py::isinstance<py::bool_>(obj) || !py::hasattr(obj, "__index__") ||
      py::isinstance<py::float_>(obj))
    throw py::type_error(name + " must be a whole number, got " + std::string(py::repr(obj)));
  const py::int_ value = obj.attr("__index__")();
  const py::int_ py_lo(lo), py_hi(hi);
  if (value < py_lo || value > py_hi)
    throw py::value_error(name + " must be in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                          "], got " + std::string(py::repr(py::object(value))));
  return value.cast<long long>();
}

double Finite(const py::handle& obj, const std::string& name) {
  if (py::isinstance<py::bool_>(obj) || py::isinstance<py::str>(obj) || obj.is_none() ||
      !py::hasattr(obj, "__float__"))
    throw py::type_error(name + " must be a number, got " + std::string(py::repr(obj)));
  const double v = obj.attr("__float__")().cast<double>();
  if (!std::isfinite(v))
    throw py::value_error(name + " must be finite, got " + std::string(py::repr(obj)));
  return v;
}

std::uint64_t Seed(const py::handle& obj, const std::string& name) {
  if (py::isinstance<py::bool_>(obj) || !py::hasattr(obj, "__index__") ||
      py::isinstance<py::float_>(obj))
    throw py::type_error(name + " must be a whole number, got " + std::string(py::repr(obj)));
  const py::int_ value = obj.attr("__index__")();
  if (value < py::int_(0) || value > py::int_(std::numeric_limits<std::uint64_t>::max()))
    throw py::value_error(name + " must be in [0, 2^64), got " +
                          std::string(py::repr(py::object(value))));
  return value.cast<std::uint64_t>();
}

std::vector<std::uint64_t> StreamPath(const py::handle& obj, const std::string& name) {
  if (obj.is_none()) return {};
  if (py::isinstance<py::str>(obj) || !py::isinstance<py::sequence>(obj))
    throw py::type_error(name +
                         " must be a sequence of whole numbers and labels, e.g. "
                         "(0, 'learning-eval', 2, 0)");
  std::vector<std::uint64_t> path;
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(obj);
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const std::string what = name + "[" + std::to_string(i) + "]";
    if (py::isinstance<py::str>(seq[i]))
      path.push_back(StreamLabel(seq[i].cast<std::string>()));
    else
      path.push_back(Seed(seq[i], what));
  }
  return path;
}

}  // namespace tadell::python
