// pardyn._core: one bind_<family>() per robot family, each in its own python/src/bind_<family>.cpp.
#include <pybind11/pybind11.h>

#include "pardyn/version.hpp"

namespace py = pybind11;

void bind_delta(py::module_& m);
void bind_carpal(py::module_& m);
void bind_rps3(py::module_& m);
void bind_sim(py::module_& m);

PYBIND11_MODULE(_core, m) {
  m.doc() = "pardyn C++ kernels (use the pardyn package, not this module)";
  m.attr("__version__") = PARDYN_VERSION_STRING;
  bind_delta(m);
  bind_carpal(m);
  bind_rps3(m);
  bind_sim(m);
}
