// Conversions between Python values and the library's types, each checking
// what it converts: a wrong shape, a non-finite entry or a value of the
// wrong type raises ValueError (or TypeError) naming the argument, so no
// input reaches a TADELL_CHECK of the library unchecked.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

namespace tadell::python {

namespace py = pybind11;

// Any length when n < 0.
Eigen::VectorXd Vector(const py::handle& obj, const std::string& name, Eigen::Index n = -1);
// Any number of rows (or columns) when rows (or cols) < 0.
Eigen::MatrixXd Matrix(const py::handle& obj, const std::string& name, Eigen::Index rows,
                       Eigen::Index cols);
// A stack of `count` (any when < 0) rows x cols matrices, as given in a
// (count, rows, cols) array or a list of matrices.
std::vector<Eigen::MatrixXd> Matrices(const py::handle& obj, const std::string& name,
                                      Eigen::Index count, Eigen::Index rows, Eigen::Index cols);

// A whole number in [lo, hi] (bool refused: True is not a count).
long long Whole(const py::handle& obj, const std::string& name, long long lo, long long hi);
// A finite number.
double Finite(const py::handle& obj, const std::string& name);
// A random seed: a whole number in [0, 2^64).
std::uint64_t Seed(const py::handle& obj, const std::string& name);
// The path of a random stream (core/rng.h): whole numbers >= 0 and labels
// (strings, hashed as the CLI's stream labels are: StreamLabel).
std::vector<std::uint64_t> StreamPath(const py::handle& obj, const std::string& name);

}  // namespace tadell::python
