#pragma once
// Parameters of a robot given from Python, checked by name: the one set of helpers every
// family's constructor uses (a number, a positive or non-negative one, three numbers, an
// inertia tensor, one of a few choices). Each raises ValueError "<Family>: <name> ...".
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

#include "pardyn/core/math.hpp"

namespace pardyn_py {
namespace py = pybind11;

[[noreturn]] inline void bad_param(const char* owner, const std::string& name, const std::string& why) {
  throw py::value_error(std::string(owner) + ": " + name + " " + why);
}

inline std::string show(double v) { return py::str(py::float_(v)).cast<std::string>(); }

// One finite Python number (bool, None, strings and arrays of several values refused).
inline double number(const char* owner, const char* name, const py::handle& o) {
  if (o.is_none() || py::isinstance<py::bool_>(o) || py::isinstance<py::str>(o) ||
      !(py::isinstance<py::float_>(o) || py::isinstance<py::int_>(o) || py::hasattr(o, "__float__")))
    bad_param(owner, name, "must be a number, got " + py::repr(o).cast<std::string>());
  double v = 0;
  try {
    v = o.cast<double>();
  } catch (const std::exception&) {  // an array of two numbers has __float__; 2**2000 overflows
    bad_param(owner, name, "must be one number, got " + py::repr(o).cast<std::string>());
  }
  if (!std::isfinite(v)) bad_param(owner, name, "must be finite, got " + show(v));
  return v;
}
inline double positive(const char* owner, const char* name, const py::handle& o) {
  const double v = number(owner, name, o);
  if (!(v > 0)) bad_param(owner, name, "must be > 0, got " + show(v));
  return v;
}
inline double nonnegative(const char* owner, const char* name, const py::handle& o) {
  const double v = number(owner, name, o);
  if (!(v >= 0)) bad_param(owner, name, "must be >= 0, got " + show(v));
  return v;
}

// create's resolvability rule (core/math.hpp, length_precision_of): each named length must
// exceed the robot's precision, 64 eps of its largest length; raises naming the first that does not.
inline void check_resolvable(const char* owner, std::initializer_list<std::pair<const char*, double>> lengths,
                             double largest) {
  const double precision = pardyn::detail::length_precision_of(largest);
  for (const auto& [name, value] : lengths)
    if (!(value > precision))
      bad_param(owner, name, "= " + show(value) + " is below the robot's precision: it must exceed 64 eps (1.4e-14) "
                "of the largest length, " + show(largest));
}

inline py::array_t<double, py::array::c_style | py::array::forcecast> numbers(const char* owner, const char* name,
                                                                             const py::handle& o) {
  if (o.is_none() || py::isinstance<py::str>(o) || py::isinstance<py::bool_>(o))
    bad_param(owner, name, "must be an array of numbers, got " + py::repr(o).cast<std::string>());
  try {
    return py::cast<py::array_t<double, py::array::c_style | py::array::forcecast>>(o);
  } catch (const std::exception&) {
    bad_param(owner, name, "must be an array of numbers, got " + py::repr(o).cast<std::string>());
  }
}

inline pardyn::Vec3<double> vec3_param(const char* owner, const char* name, const py::handle& o) {
  const auto a = numbers(owner, name, o);
  if (a.ndim() != 1 || a.shape(0) != 3) bad_param(owner, name, "must be three numbers");
  pardyn::Vec3<double> v(a.at(0), a.at(1), a.at(2));
  if (!pardyn::detail::all_finite(v)) bad_param(owner, name, "must be finite");
  return v;
}

// An inertia tensor: three principal moments (its diagonal) or a 3 x 3 matrix.
inline pardyn::Mat3<double> inertia_param(const char* owner, const char* name, const py::handle& o) {
  const auto a = numbers(owner, name, o);
  pardyn::Mat3<double> J = pardyn::Mat3<double>::Zero();
  if (a.ndim() == 1 && a.shape(0) == 3) {
    for (int i = 0; i < 3; ++i) J(i, i) = a.at(i);
  } else if (a.ndim() == 2 && a.shape(0) == 3 && a.shape(1) == 3) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) J(i, j) = a.at(i, j);
  } else {
    bad_param(owner, name, "must be 3 numbers (principal moments) or a 3 x 3 matrix");
  }
  if (!pardyn::detail::all_finite(J)) bad_param(owner, name, "must be finite");
  return J;
}

// JSON-friendly values for to_dict (lists, not arrays: json.dumps(robot.to_dict()) works).
inline py::list list_of(const pardyn::Vec3<double>& v) {
  py::list l;
  for (int i = 0; i < 3; ++i) l.append(v(i));
  return l;
}
inline py::list list_of(const pardyn::Mat3<double>& M) {
  py::list l;
  for (int i = 0; i < 3; ++i) {
    py::list row;
    for (int j = 0; j < 3; ++j) row.append(M(i, j));
    l.append(row);
  }
  return l;
}
inline py::array_t<double> array_of(const pardyn::Vec3<double>& v) {
  py::array_t<double> a(3);
  for (int i = 0; i < 3; ++i) a.mutable_at(i) = v(i);
  return a;
}
inline py::array_t<double> array_of(const pardyn::Mat3<double>& M) {
  py::array_t<double> a({3, 3});
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a.mutable_at(i, j) = M(i, j);
  return a;
}

// The closest of `valid` to `given` ("" if none is close): for "did you mean" messages.
inline std::string closest(const std::string& given, std::initializer_list<const char*> valid) {
  py::list names;
  for (const char* v : valid) names.append(v);
  py::list hits = py::module_::import("difflib").attr("get_close_matches")(given, names, 1, 0.5);
  return hits.empty() ? std::string() : hits[0].cast<std::string>();
}

// One of a few names: returns its index; ValueError listing them (and the closest) otherwise.
inline int choice(const char* fn, const char* name, const py::handle& o, std::initializer_list<const char*> valid) {
  std::string list;
  int k = 0;
  for (const char* v : valid) list += std::string(k++ ? ", " : "") + "\"" + v + "\"";
  if (!py::isinstance<py::str>(o))
    throw py::value_error(std::string(fn) + ": " + name + " must be one of " + list + ", got " +
                          py::repr(o).cast<std::string>());
  const std::string s = o.cast<std::string>();
  k = 0;
  for (const char* v : valid) {
    if (s == v) return k;
    ++k;
  }
  const std::string near = closest(s, valid);
  throw py::value_error(std::string(fn) + ": " + name + " must be one of " + list + ", got \"" + s + "\"" +
                        (near.empty() ? std::string() : " (did you mean \"" + near + "\"?)"));
}

}  // namespace pardyn_py
