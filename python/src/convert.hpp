#pragma once
/// \file
/// What the binding files share: numpy <-> Eigen conversions that check shape and dtype (a wrong
/// one is a ValueError naming the argument, never a crash), Python values -> YAML nodes (so that a
/// dict goes through the app's scenario readers and their messages), and the error types.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>  // std::vector and std::string arguments and results, in every file
#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>

#include "robosmc/core/error.hpp"
#include "robosmc/core/types.hpp"

namespace robosmc::python {

namespace py = pybind11;

/// A library validation error (a MaybeError's message): robosmc.ValidationError (a ValueError).
class ValidationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws ValidationError with the error's message, prefixed by `context` when not empty.
void check(const MaybeError& error, const std::string& context = "");

/// `obj` as a float64 vector of `n` entries (n < 0: any length): any array-like of real numbers
/// (float64 taken as is; integers and float32 converted). A scalar is refused unless `n` is 1.
/// Throws py::value_error naming `name`, the shape or dtype expected and the one given.
Vector to_vector(py::handle obj, const char* name, Eigen::Index n = -1);
/// The same for a matrix of `rows` x `cols` (< 0: any).
Matrix to_matrix(py::handle obj, const char* name, Eigen::Index rows = -1, Eigen::Index cols = -1);
/// A finite-or-not float from a Python number; TypeError-free: a ValueError naming `name`.
double to_double(py::handle obj, const char* name);

/// A copy of `v` as a new 1-D numpy array.
py::array_t<double> to_array(const Vector& v);
/// A copy of `m` as a new 2-D numpy array (C order).
py::array_t<double> to_array(const Matrix& m);

/// A Python value as a YAML node: dict -> map (keys str), list/tuple/ndarray -> sequence, bool,
/// int, float (shortest round-trip text; inf/nan as .inf/.nan), str, None -> null. Anything else
/// is a TypeError naming `where`.
YAML::Node to_yaml(py::handle obj, const std::string& where = "value");

/// The path of a path-like or str.
std::string to_path(py::handle obj);

}  // namespace robosmc::python
