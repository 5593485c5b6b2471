#include "python/src/convert.hpp"

#include <charconv>
#include <cmath>
#include <cstddef>

namespace robosmc::python {
namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i)
    s += (i ? ", " : "") + std::to_string(a.shape(i)) + (a.ndim() == 1 ? "," : "");
  return s + ")";
}

// `obj` as a float64 array, or a ValueError naming the dtype
py::array_t<double> as_float64(py::handle obj, const char* name) {
  // a float64 ndarray as it is (the common case: no call into numpy)
  if (py::isinstance<py::array_t<double>>(obj)) return py::reinterpret_borrow<py::array_t<double>>(obj);
  py::module_ np = py::module_::import("numpy");
  py::array a;
  try {
    a = np.attr("asarray")(obj);
  } catch (py::error_already_set& e) {
    throw py::value_error(std::string(name) + ": not an array of numbers (" + e.what() + ")");
  }
  const char kind = a.dtype().kind();
  // f: float, i/u: integers; bool, complex, object, str and the rest are refused
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::value_error(std::string(name) + ": expected an array of float64, got dtype " +
                          std::string(py::str(a.dtype())));
  return py::array_t<double, py::array::forcecast>::ensure(a);
}

}  // namespace

void check(const MaybeError& error, const std::string& context) {
  if (error) throw ValidationError(context.empty() ? error->message : context + error->message);
}

Vector to_vector(py::handle obj, const char* name, Eigen::Index n) {
  py::array_t<double> a = as_float64(obj, name);
  if (a.ndim() == 0 && n == 1) return Vector::Constant(1, *a.data());
  if (a.ndim() != 1 || (n >= 0 && a.shape(0) != n))
    throw py::value_error(std::string(name) + ": expected shape (" +
                          (n >= 0 ? std::to_string(n) : std::string("n")) + ",), got " +
                          shape_text(a));
  Vector v(a.shape(0));
  auto r = a.unchecked<1>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) v[i] = r(i);
  return v;
}

Matrix to_matrix(py::handle obj, const char* name, Eigen::Index rows, Eigen::Index cols) {
  py::array_t<double> a = as_float64(obj, name);
  if (a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) || (cols >= 0 && a.shape(1) != cols))
    throw py::value_error(std::string(name) + ": expected shape (" +
                          (rows >= 0 ? std::to_string(rows) : std::string("rows")) + ", " +
                          (cols >= 0 ? std::to_string(cols) : std::string("cols")) + "), got " +
                          shape_text(a));
  Matrix m(a.shape(0), a.shape(1));
  auto r = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i)
    for (py::ssize_t j = 0; j < a.shape(1); ++j) m(i, j) = r(i, j);
  return m;
}

double to_double(py::handle obj, const char* name) {
  if (py::isinstance<py::float_>(obj) || py::isinstance<py::int_>(obj))
    return obj.cast<double>();
  py::array_t<double> a = as_float64(obj, name);
  if (a.ndim() != 0 && !(a.ndim() == 1 && a.shape(0) == 1))
    throw py::value_error(std::string(name) + ": expected a number, got shape " + shape_text(a));
  return *a.data();
}

py::array_t<double> to_array(const Vector& v) {
  py::array_t<double> a(v.size());
  std::copy(v.data(), v.data() + v.size(), a.mutable_data());
  return a;
}

py::array_t<double> to_array(const Matrix& m) {
  py::array_t<double> a({m.rows(), m.cols()});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) w(i, j) = m(i, j);
  return a;
}

YAML::Node to_yaml(py::handle obj, const std::string& where) {
  if (obj.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(obj)) return YAML::Node(obj.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(obj)) return YAML::Node(std::string(py::str(obj)));
  if (py::isinstance<py::float_>(obj) || (py::isinstance<py::array>(obj) &&
                                          py::array(py::reinterpret_borrow<py::array>(obj)).ndim() == 0)) {
    const double v = to_double(obj, where.c_str());
    if (std::isnan(v)) return YAML::Node(".nan");
    if (std::isinf(v)) return YAML::Node(v > 0 ? ".inf" : "-.inf");
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
    return YAML::Node(std::string(buf, res.ptr));
  }
  if (py::isinstance<py::str>(obj)) return YAML::Node(obj.cast<std::string>());
  if (py::isinstance<py::dict>(obj)) {
    YAML::Node map(YAML::NodeType::Map);
    for (auto [k, v] : py::reinterpret_borrow<py::dict>(obj)) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error(where + ": a key must be a str, got " +
                             std::string(py::str(py::type::of(k))));
      const std::string key = k.cast<std::string>();
      map[key] = to_yaml(v, where + "." + key);
    }
    return map;
  }
  if (py::isinstance<py::list>(obj) || py::isinstance<py::tuple>(obj) ||
      py::isinstance<py::array>(obj)) {
    YAML::Node seq(YAML::NodeType::Sequence);
    std::size_t i = 0;
    for (py::handle item : obj) seq.push_back(to_yaml(item, where + "[" + std::to_string(i++) + "]"));
    return seq;
  }
  // numpy scalars (np.float64 is a float; np.int64 and np.bool_ are not)
  py::module_ np = py::module_::import("numpy");
  if (py::isinstance(obj, np.attr("bool_"))) return YAML::Node(obj.cast<bool>() ? "true" : "false");
  if (py::isinstance(obj, np.attr("integer"))) return YAML::Node(std::string(py::str(obj)));
  if (py::isinstance(obj, np.attr("floating"))) return to_yaml(py::float_(py::reinterpret_borrow<py::object>(obj)), where);
  if (py::hasattr(obj, "__fspath__")) return YAML::Node(to_path(obj));
  throw py::type_error(where + ": cannot be written as YAML (a " +
                       std::string(py::str(py::type::of(obj).attr("__name__"))) +
                       "); use dict, list, str, bool, int or float");
}

std::string to_path(py::handle obj) {
  py::module_ os = py::module_::import("os");
  return py::str(os.attr("fspath")(obj)).cast<std::string>();
}

}  // namespace robosmc::python
