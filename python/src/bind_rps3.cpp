// 3-RPS parallel robot bindings: pardyn.RPS3 (docs/rps3.md, "Python"). Same shape of API as
// pardyn.Delta; the task coordinates are x = (z, alpha1, alpha2), the joints q those of the
// chosen actuation ("revolute": phi [rad], "prismatic": lambda [m]).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>

#include "pardyn/rps3.hpp"
#include "vectorize.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using pardyn::Status;
using pardyn_py::Input;
using pardyn_py::Shape;

namespace {

namespace rp = pardyn::rps3;

template <class S> using V3 = pardyn::Vec3<S>;
template <class S> using M3 = pardyn::Mat3<S>;
using pardyn_py::put;
using pardyn_py::vec;

struct PyRPS3 {
  rp::RPS3Model<double> md;
  rp::RPS3Model<float> mf;
  pardyn_py::FloatTwin twin;  // why mf is not this robot (empty: it is)
  template <class S> const rp::RPS3Model<S>& model() const;
};
template <> const rp::RPS3Model<double>& PyRPS3::model<double>() const { return md; }
template <> const rp::RPS3Model<float>& PyRPS3::model<float>() const {
  twin.check("RPS3");
  return mf;
}

// The float32 twin through the Status overload of cast: a parameter that overflows float is
// named (and not converted), one that underflows into an invalid robot is reported by cast's
// status; either way float32 calls then raise.
void make_twin(PyRPS3& d) {
  const auto& p = d.md.params();
  std::string why;
  using pardyn_py::to_float;
  to_float("l0", p.l0, why); to_float("r", p.r, why); to_float("h", p.h, why); to_float("lambda0", p.lambda0, why);
  to_float("l1", p.l1, why); to_float("l2", p.l2, why); to_float("c1", p.c1, why); to_float("c2", p.c2, why);
  to_float("m1", p.m1, why); to_float("m2", p.m2, why); to_float("mp", p.mp, why); to_float("J1", p.J1, why);
  to_float("J2", p.J2, why); to_float("Jp", p.Jp, why); to_float("g", p.g0, why);
  d.twin.problem = pardyn_py::twin_problem(why, why.empty() ? d.md.cast<float>(d.mf) : Status::NonFiniteInput);
}

double number(const char* name, const py::handle& o) {
  if (o.is_none() || py::isinstance<py::bool_>(o) ||
      !(py::isinstance<py::float_>(o) || py::isinstance<py::int_>(o) || py::hasattr(o, "__float__")))
    throw py::value_error(std::string("RPS3: ") + name + " must be a number, got " + py::repr(o).cast<std::string>());
  double v;
  try {
    v = o.cast<double>();
  } catch (const std::exception&) {  // an array of two numbers has __float__; 2**2000 overflows
    throw py::value_error(std::string("RPS3: ") + name + " must be one number, got " + py::repr(o).cast<std::string>());
  }
  if (!std::isfinite(v)) throw py::value_error(std::string("RPS3: ") + name + " must be finite");
  return v;
}
double positive(const char* name, const py::handle& o) {
  const double v = number(name, o);
  if (!(v > 0)) throw py::value_error(std::string("RPS3: ") + name + " must be > 0, got " + std::to_string(v));
  return v;
}
double nonnegative(const char* name, const py::handle& o) {
  const double v = number(name, o);
  if (!(v >= 0)) throw py::value_error(std::string("RPS3: ") + name + " must be >= 0, got " + std::to_string(v));
  return v;
}
// An inertia tensor: three principal moments (diagonal) or a symmetric 3 x 3 matrix.
M3<double> tensor(const char* name, const py::object& o) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::cast<py::array_t<double, py::array::c_style | py::array::forcecast>>(o);
  } catch (const std::exception&) {
    throw py::value_error(std::string("RPS3: ") + name + " must be 3 numbers or a 3 x 3 matrix");
  }
  M3<double> J = M3<double>::Zero();
  if (a.ndim() == 1 && a.shape(0) == 3) {
    for (int i = 0; i < 3; ++i) J(i, i) = a.at(i);
  } else if (a.ndim() == 2 && a.shape(0) == 3 && a.shape(1) == 3) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) J(i, j) = a.at(i, j);
  } else {
    throw py::value_error(std::string("RPS3: ") + name + " must be 3 numbers or a 3 x 3 matrix");
  }
  if (!J.allFinite()) throw py::value_error(std::string("RPS3: ") + name + " must be finite");
  return J;
}

PyRPS3 make(py::object l0, py::object r, py::object h, py::object lambda0, py::object l1, py::object l2, py::object m1,
            py::object m2, py::object mp, py::object c1, py::object c2, py::object J1, py::object J2, py::object Jp,
            py::object g, py::object leg_radius) {
  rp::RPS3Params<double> p;
  p.l0 = positive("l0", l0);
  p.r = positive("r", r);
  p.h = positive("h", h);
  p.lambda0 = nonnegative("lambda0", lambda0);
  p.l1 = positive("l1", l1);
  if (l2.is_none()) {
    p.apply_paper_piston_length();
    if (!(p.l2 > 0)) throw py::value_error("RPS3: l2 = h / cos(beta) - lambda0 must be > 0; give l2 or a smaller lambda0");
  } else {
    p.l2 = positive("l2", l2);
  }
  p.m1 = nonnegative("m1", m1);
  p.m2 = nonnegative("m2", m2);
  p.mp = nonnegative("mp", mp);
  p.g0 = nonnegative("g", g);
  p.apply_default_inertia(positive("leg_radius", leg_radius));
  if (!c1.is_none()) p.c1 = number("c1", c1);
  if (!c2.is_none()) p.c2 = number("c2", c2);
  if (!J1.is_none()) p.J1 = tensor("J1", J1);
  if (!J2.is_none()) p.J2 = tensor("J2", J2);
  if (!Jp.is_none()) p.Jp = tensor("Jp", Jp);
  PyRPS3 d;
  const Status st = rp::RPS3Model<double>::create(p, d.md);
  if (!pardyn::ok(st))
    throw py::value_error(std::string("RPS3: inertia tensors must be symmetric with non-negative moments obeying "
                                      "the triangle inequality (") + pardyn::to_string(st) + ")");
  make_twin(d);
  return d;
}

rp::Actuation actuation(const std::string& a) {
  if (a == "revolute") return rp::Actuation::Revolute;
  if (a == "prismatic") return rp::Actuation::Prismatic;
  throw py::value_error("actuation must be \"revolute\" or \"prismatic\", got \"" + a + "\"");
}
template <class S>
rp::DynamicsOptions<S> options(const std::string& method) {
  rp::DynamicsOptions<S> o;
  if (method == "virtual_work") o.method = rp::Method::VirtualWork;
  else if (method == "lagrange") o.method = rp::Method::Lagrange;
  else throw py::value_error("method must be \"virtual_work\" or \"lagrange\", got \"" + method + "\"");
  return o;
}

using pardyn_py::dispatch_scalar;
using pardyn_py::vectorize;
const Shape kVec{3};
const Shape kMat{3, 3};

// Task-side kernels: inputs x (, xd (, xdd)), a motion from the platform.
template <std::size_t K, std::size_t M, class Fill>
py::object task_kernel(const PyRPS3& d, const char* fn, const std::array<Input, K>& in_list, const std::array<Shape, M>& outs,
                       Fill fill) {
  return dispatch_scalar(in_list[0].value, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    return vectorize<S>(fn, in_list, outs, [&](const S* const* in, S* const* out) {
      const V3<S> zero = V3<S>::Zero();
      rp::RPS3Motion<S> mo;
      Status st = rp::motion_from_platform(m, vec(in[0]), K > 1 ? vec(in[1]) : zero, K > 2 ? vec(in[2]) : zero, mo);
      return fill(m, mo, st, out);
    });
  });
}

// Joint-side kernels with a forward-kinematics seed: an input, or (seed=None) the central
// configuration for the first row and the previous row's solution after that.
template <std::size_t K, std::size_t M, class Kernel>
py::object seeded_kernel(const PyRPS3& d, const char* fn, std::array<Input, K> in_list, const std::array<Shape, M>& outs,
                         py::object seed, Kernel kernel) {
  return dispatch_scalar(in_list[0].value, [&](auto tag) -> py::object {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    V3<S> warm(S(m.params().h), S(0), S(0));
    if (seed.is_none()) {
      return vectorize<S>(fn, in_list, outs, [&](const S* const* in, S* const* out) {
        V3<S> x;
        const Status st = kernel(m, in, warm, out, x);
        if (pardyn::ok(st)) warm = x;
        return st;
      });
    }
    std::array<Input, K + 1> with_seed;
    for (std::size_t k = 0; k < K; ++k) with_seed[k] = in_list[k];
    with_seed[K] = Input{"seed", seed};
    return vectorize<S>(fn, with_seed, outs, [&](const S* const* in, S* const* out) {
      V3<S> x;
      return kernel(m, in, vec(in[K]), out, x);
    });
  });
}

}  // namespace

void bind_rps3(py::module_& mod) {
  py::class_<PyRPS3> c(mod, "RPS3", R"doc(3-RPS parallel robot (Staicu). Parameters in SI units, names as in
docs/conventions.md ("3-RPS"): l0, r (base and platform circumradii), h (height of the central
configuration), lambda0 (pivot to piston origin at zero stroke), l1, l2 (cylinder and piston
lengths; l2=None: h / cos(beta) - lambda0), m1, m2, mp (cylinder, piston, platform masses),
c1, c2 (centres of mass along the leg, default l1/2, l2/2), J1, J2, Jp (inertia tensors about the
centres of mass in the body frames, 3 principal moments or 3 x 3; default solid cylinders of
radius leg_radius and a thin triangular plate), g (gravity magnitude).
Task coordinates x = (z, alpha1, alpha2); joints q of the actuation "revolute" (phi, rad) or
"prismatic" (lambda, m). Every method takes one state (3,) or a trajectory (N, 3).)doc");
  c.def(py::init(&make), "l0"_a = 1.0, "r"_a = 0.5, "h"_a = 1.2, "lambda0"_a = 0.35, "l1"_a = 0.7, "l2"_a = py::none(),
        "m1"_a = 0.5, "m2"_a = 0.5, "mp"_a = 5.0, "c1"_a = py::none(), "c2"_a = py::none(), "J1"_a = py::none(),
        "J2"_a = py::none(), "Jp"_a = py::none(), "g"_a = 9.81, py::kw_only(), "leg_radius"_a = 0.02);
  c.def_static("staicu_example", [] {
    PyRPS3 d;
    (void)rp::RPS3Model<double>::create(rp::staicu_example<double>(), d.md);
    make_twin(d);
    return d;
  }, "The paper's example robot (l0 = 1, r = 0.5, h = 1.2, lambda0 = 0.35, l1 = 0.7, m1 = m2 = 0.5, mp = 5).");
#define PARDYN_PROP(name, doc) c.def_property_readonly(#name, [](const PyRPS3& d) { return d.md.params().name; }, doc)
  PARDYN_PROP(l0, "base circumradius [m]");
  PARDYN_PROP(r, "platform circumradius [m]");
  PARDYN_PROP(h, "central height [m]");
  PARDYN_PROP(lambda0, "pivot to piston origin at zero stroke [m]");
  PARDYN_PROP(l1, "cylinder length [m]");
  PARDYN_PROP(l2, "piston length [m]");
  PARDYN_PROP(m1, "cylinder mass [kg]");
  PARDYN_PROP(m2, "piston mass [kg]");
  PARDYN_PROP(mp, "platform mass [kg]");
  PARDYN_PROP(c1, "cylinder centre of mass from the pivot [m]");
  PARDYN_PROP(c2, "piston centre of mass from its origin [m]");
#undef PARDYN_PROP
  c.def_property_readonly("g", [](const PyRPS3& d) { return d.md.params().g0; }, "gravity magnitude [m/s^2]");
  c.def_property_readonly("beta", [](const PyRPS3& d) { return d.md.beta(); }, "central leg inclination [rad]");
  auto mat = [](const M3<double>& J) {
    py::array_t<double> a({3, 3});
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) a.mutable_at(i, j) = J(i, j);
    return a;
  };
  c.def_property_readonly("J1", [mat](const PyRPS3& d) { return mat(d.md.params().J1); }, "cylinder inertia [kg m^2]");
  c.def_property_readonly("J2", [mat](const PyRPS3& d) { return mat(d.md.params().J2); }, "piston inertia [kg m^2]");
  c.def_property_readonly("Jp", [mat](const PyRPS3& d) { return mat(d.md.params().Jp); }, "platform inertia [kg m^2]");

  c.def("parasitic_motion", [](const PyRPS3& d, py::object x) {
    return task_kernel(d, "parasitic_motion", std::array<Input, 1>{{{"x", x}}}, std::array<Shape, 1>{kVec},
                       [](const auto&, const auto& mo, Status st, auto* const* out) {
                         using S = typename std::decay_t<decltype(mo.pose.p)>::Scalar;
                         put(out[0], V3<S>(mo.pose.p.x(), mo.pose.p.y(), mo.pose.alpha.z()));
                         return st;
                       });
  }, "x"_a, "(x0, y0, alpha3) of task poses x = (z, alpha1, alpha2) (the paper's Eq. 11).");
  c.def("inverse_kinematics", [](const PyRPS3& d, py::object x, const std::string& act) {
    const rp::Actuation a = actuation(act);
    return task_kernel(d, "inverse_kinematics", std::array<Input, 1>{{{"x", x}}}, std::array<Shape, 1>{kVec},
                       [a](const auto&, const auto& mo, Status st, auto* const* out) {
                         put(out[0], rp::joints(mo.pose, a));
                         return st;
                       });
  }, "x"_a, "actuation"_a = "revolute", "Joints q (phi [rad] or lambda [m]) of task poses x.");
  c.def("singularity_measures", [](const PyRPS3& d, py::object x) {
    return task_kernel(d, "singularity_measures", std::array<Input, 1>{{{"x", x}}}, std::array<Shape, 1>{kVec},
                       [](const auto&, const auto& mo, Status st, auto* const* out) {
                         out[0][0] = mo.pose.constraint_measure;
                         out[0][1] = mo.pose.revolute_measure;
                         out[0][2] = mo.pose.prismatic_measure;
                         return st;
                       });
  }, "x"_a, "(constraint, revolute, prismatic) scale-free measures in [0, 1]; 0 is singular.");
  c.def("jacobian", [](const PyRPS3& d, py::object x, const std::string& act) {
    const rp::Actuation a = actuation(act);
    return task_kernel(d, "jacobian", std::array<Input, 1>{{{"x", x}}}, std::array<Shape, 1>{kMat},
                       [a](const auto&, const auto& mo, Status st, auto* const* out) {
                         if (pardyn::ok(st)) st = rp::actuation_status(mo.pose, a);
                         put(out[0], rp::jacobian_inverse(mo.pose, a));
                         return st;
                       });
  }, "x"_a, "actuation"_a = "revolute", "J = dx/dq at task poses x: (3, 3) or (N, 3, 3).");
  c.def("inverse_jacobian", [](const PyRPS3& d, py::object x, const std::string& act) {
    const rp::Actuation a = actuation(act);
    return task_kernel(d, "inverse_jacobian", std::array<Input, 1>{{{"x", x}}}, std::array<Shape, 1>{kMat},
                       [a](const auto&, const auto& mo, Status st, auto* const* out) {
                         put(out[0], rp::jacobian(mo.pose, a));
                         return st;
                       });
  }, "x"_a, "actuation"_a = "revolute", "dq/dx at task poses x (finite at parallel singularities).");
  c.def("joint_velocity", [](const PyRPS3& d, py::object x, py::object xd, const std::string& act) {
    const rp::Actuation a = actuation(act);
    return task_kernel(d, "joint_velocity", std::array<Input, 2>{{{"x", x}, {"xd", xd}}}, std::array<Shape, 1>{kVec},
                       [a](const auto&, const auto& mo, Status st, auto* const* out) {
                         put(out[0], rp::joint_rates(mo, a));
                         return st;
                       });
  }, "x"_a, "xd"_a, "actuation"_a = "revolute", "Joint rates qd.");
  c.def("joint_acceleration", [](const PyRPS3& d, py::object x, py::object xd, py::object xdd, const std::string& act) {
    const rp::Actuation a = actuation(act);
    return task_kernel(d, "joint_acceleration", std::array<Input, 3>{{{"x", x}, {"xd", xd}, {"xdd", xdd}}},
                       std::array<Shape, 1>{kVec}, [a](const auto&, const auto& mo, Status st, auto* const* out) {
                         put(out[0], rp::joint_accelerations(mo, a));
                         return st;
                       });
  }, "x"_a, "xd"_a, "xdd"_a, "actuation"_a = "revolute", "Joint accelerations qdd.");
  c.def("platform_pose", [](const PyRPS3& d, py::object x, py::object xd, py::object xdd) {
    return task_kernel(d, "platform_pose", std::array<Input, 3>{{{"x", x}, {"xd", xd}, {"xdd", xdd}}},
                       std::array<Shape, 6>{kVec, kVec, kVec, kVec, kVec, kVec},
                       [](const auto&, const auto& mo, Status st, auto* const* out) {
                         put(out[0], mo.pose.p); put(out[1], mo.pose.alpha);
                         put(out[2], mo.pd); put(out[3], mo.alphad);
                         put(out[4], mo.pdd); put(out[5], mo.alphadd);
                         return st;
                       });
  }, "x"_a, "xd"_a, "xdd"_a, "(p, alpha, pd, alphad, pdd, alphadd): all six pose variables and their rates.");
  c.def("inverse_dynamics", [](const PyRPS3& d, py::object x, py::object xd, py::object xdd, const std::string& act,
                               const std::string& method) {
    const rp::Actuation a = actuation(act);
    return dispatch_scalar(x, [&](auto tag) {
      using S = decltype(tag);
      const auto& m = d.model<S>();
      const rp::DynamicsOptions<S> o = options<S>(method);
      return vectorize<S>("inverse_dynamics", std::array<Input, 3>{{{"x", x}, {"xd", xd}, {"xdd", xdd}}},
                          std::array<Shape, 2>{kVec, kVec}, [&](const S* const* in, S* const* out) {
                            V3<S> tau, p;
                            const Status st = rp::inverse_dynamics(m, a, vec(in[0]), vec(in[1]), vec(in[2]), tau, o, &p);
                            put(out[0], tau);
                            put(out[1], p);
                            return st;
                          });
    });
  }, "x"_a, "xd"_a, "xdd"_a, "actuation"_a = "revolute", "method"_a = "virtual_work",
     "(tau, power): actuator efforts (N m or N) and powers tau_i qd_i (W) for task states.");
  c.def("lagrange_multipliers", [](const PyRPS3& d, py::object x, py::object xd, py::object xdd, const std::string& act) {
    const rp::Actuation a = actuation(act);
    return dispatch_scalar(x, [&](auto tag) {
      using S = decltype(tag);
      const auto& m = d.model<S>();
      return vectorize<S>("lagrange_multipliers", std::array<Input, 3>{{{"x", x}, {"xd", xd}, {"xdd", xdd}}},
                          std::array<Shape, 1>{kMat}, [&](const S* const* in, S* const* out) {
                            rp::RPS3Motion<S> mo;
                            Status st = rp::motion_from_platform(m, vec(in[0]), vec(in[1]), vec(in[2]), mo);
                            V3<S> tau;
                            Eigen::Matrix<S, 9, 1> mu = Eigen::Matrix<S, 9, 1>::Zero();
                            if (pardyn::ok(st)) st = rp::lagrange(m, mo, a, tau, rp::Tolerances<S>{}, &mu);
                            for (int i = 0; i < 9; ++i) out[0][i] = mu(i);
                            return st;
                          });
    });
  }, "x"_a, "xd"_a, "xdd"_a, "actuation"_a = "revolute",
     "Multipliers of the 9 loop closures, (3, 3) per state: leg, xyz [N].");
  c.def("energies", [](const PyRPS3& d, py::object x, py::object xd) {
    return dispatch_scalar(x, [&](auto tag) {
      using S = decltype(tag);
      const auto& m = d.model<S>();
      return vectorize<S>("energies", std::array<Input, 2>{{{"x", x}, {"xd", xd}}}, std::array<Shape, 1>{Shape{2}},
                          [&](const S* const* in, S* const* out) {
                            rp::RPS3Motion<S> mo;
                            const Status st = rp::motion_from_platform(m, vec(in[0]), vec(in[1]), V3<S>(V3<S>::Zero()), mo);
                            out[0][0] = rp::kinetic_energy(m, mo);
                            out[0][1] = rp::potential_energy(m, mo.pose);
                            return st;
                          });
    });
  }, "x"_a, "xd"_a, "(T, V): kinetic and potential energy [J].");

  // Joint side.
  c.def("forward_kinematics", [](const PyRPS3& d, py::object q, const std::string& act, py::object seed) {
    const rp::Actuation a = actuation(act);
    return seeded_kernel(d, "forward_kinematics", std::array<Input, 1>{{{"q", q}}}, std::array<Shape, 1>{kVec}, seed,
                         [a](const auto& m, const auto* const* in, const auto& start, auto* const* out, auto& x) {
                           using S = typename std::decay_t<decltype(m)>::Scalar;
                           rp::RPS3Pose<S> pose;
                           const Status st = rp::forward_kinematics(m, a, vec(in[0]), start, pose);
                           x = pose.x;
                           put(out[0], pose.x);
                           return st;
                         });
  }, "q"_a, "actuation"_a = "revolute", "seed"_a = py::none(),
     "Task poses x of joints q by Newton's method from seed (None: previous row, first from (h, 0, 0)).");
  c.def("platform_motion", [](const PyRPS3& d, py::object q, py::object qd, py::object qdd, const std::string& act,
                              py::object seed) {
    const rp::Actuation a = actuation(act);
    return seeded_kernel(d, "platform_motion", std::array<Input, 3>{{{"q", q}, {"qd", qd}, {"qdd", qdd}}},
                         std::array<Shape, 3>{kVec, kVec, kVec}, seed,
                         [a](const auto& m, const auto* const* in, const auto& start, auto* const* out, auto& x) {
                           using S = typename std::decay_t<decltype(m)>::Scalar;
                           rp::RPS3Motion<S> mo;
                           const Status st = rp::motion_from_joints(m, a, vec(in[0]), vec(in[1]), vec(in[2]), start, mo);
                           x = mo.pose.x;
                           put(out[0], mo.pose.x); put(out[1], mo.xd); put(out[2], mo.xdd);
                           return st;
                         });
  }, "q"_a, "qd"_a, "qdd"_a, "actuation"_a = "revolute", "seed"_a = py::none(), "(x, xd, xdd) of a joint state.");

  // Joint-space dynamics through the generic kernels (core/joint_space.hpp).
  auto joint_fn = [](const char* name, int kind) {
    return [name, kind](const PyRPS3& d, py::object q, py::object qd, py::object qdd, const std::string& act,
                        const std::string& method, py::object seed) {
      const rp::Actuation a = actuation(act);
      // kind: 0 inverse dynamics (q, qd, qdd), 1 forward dynamics (q, qd, tau), 2 bias (q, qd), 3 gravity (q), 4 M (q)
      const Shape out_shape = kind == 4 ? kMat : kVec;
      auto body = [&](auto ins) {
        return seeded_kernel(d, name, ins, std::array<Shape, 1>{out_shape}, seed,
                             [&](const auto& m, const auto* const* in, const auto& start, auto* const* out, auto& x) {
                               using S = typename std::decay_t<decltype(m)>::Scalar;
                               rp::DynamicsOptions<S> o = options<S>(method);
                               o.use_seed = true;
                               o.seed = start;
                               rp::RPS3Pose<S> pose;  // for the warm start of the next row
                               Status st = rp::forward_kinematics(m, a, vec(in[0]), start, pose, o.fk, o.tol);
                               x = pose.x;
                               o.seed = pose.x;
                               V3<S> v = V3<S>::Zero();
                               M3<S> M = M3<S>::Zero();
                               if (pardyn::ok(st)) {
                                 if (kind == 0) st = rp::inverse_dynamics_joint(m, a, vec(in[0]), vec(in[1]), vec(in[2]), v, o);
                                 if (kind == 1) st = rp::forward_dynamics(m, a, vec(in[0]), vec(in[1]), vec(in[2]), v, o);
                                 if (kind == 2) st = rp::bias(m, a, vec(in[0]), vec(in[1]), v, o);
                                 if (kind == 3) st = rp::gravity_efforts(m, a, vec(in[0]), v, o);
                                 if (kind == 4) st = rp::mass_matrix(m, a, vec(in[0]), M, o);
                               }
                               if (kind == 4) put(out[0], M); else put(out[0], v);
                               return st;
                             });
      };
      if (kind == 0) return body(std::array<Input, 3>{{{"q", q}, {"qd", qd}, {"qdd", qdd}}});
      if (kind == 1) return body(std::array<Input, 3>{{{"q", q}, {"qd", qd}, {"tau", qdd}}});
      if (kind == 2) return body(std::array<Input, 2>{{{"q", q}, {"qd", qd}}});
      return body(std::array<Input, 1>{{{"q", q}}});
    };
  };
  auto id = joint_fn("inverse_dynamics_joint", 0);
  auto fd = joint_fn("forward_dynamics", 1);
  auto bi = joint_fn("bias", 2);
  auto gr = joint_fn("gravity_efforts", 3);
  auto mm = joint_fn("mass_matrix", 4);
  const py::none none;
  c.def("inverse_dynamics_joint", id, "q"_a, "qd"_a, "qdd"_a, "actuation"_a = "revolute", "method"_a = "virtual_work",
        "seed"_a = py::none(), "Actuator efforts for joint states (forward kinematics from seed).");
  c.def("forward_dynamics", fd, "q"_a, "qd"_a, "tau"_a, "actuation"_a = "revolute", "method"_a = "virtual_work",
        "seed"_a = py::none(), "Joint accelerations under efforts tau.");
  c.def("bias", [bi](const PyRPS3& d, py::object q, py::object qd, const std::string& a, py::object seed) {
    return bi(d, q, qd, py::none(), a, "virtual_work", seed);
  }, "q"_a, "qd"_a, "actuation"_a = "revolute", "seed"_a = py::none(), "h(q, qd): velocity-product and gravity terms.");
  c.def("gravity_efforts", [gr](const PyRPS3& d, py::object q, const std::string& a, py::object seed) {
    return gr(d, q, py::none(), py::none(), a, "virtual_work", seed);
  }, "q"_a, "actuation"_a = "revolute", "seed"_a = py::none(), "Efforts holding the robot at rest.");
  c.def("mass_matrix", [mm](const PyRPS3& d, py::object q, const std::string& a, py::object seed) {
    return mm(d, q, py::none(), py::none(), a, "virtual_work", seed);
  }, "q"_a, "actuation"_a = "revolute", "seed"_a = py::none(), "Joint-space mass matrix M(q).");
  (void)none;

  auto to_dict = [mat](const PyRPS3& d) {
    const auto& p = d.md.params();
    return py::dict("l0"_a = p.l0, "r"_a = p.r, "h"_a = p.h, "lambda0"_a = p.lambda0, "l1"_a = p.l1, "l2"_a = p.l2,
                    "m1"_a = p.m1, "m2"_a = p.m2, "mp"_a = p.mp, "c1"_a = p.c1, "c2"_a = p.c2, "J1"_a = mat(p.J1),
                    "J2"_a = mat(p.J2), "Jp"_a = mat(p.Jp), "g"_a = p.g0);
  };
  c.def("to_dict", to_dict, "The parameters as a dict of constructor keywords.");
  c.def(py::pickle([to_dict](const PyRPS3& d) { return to_dict(d); },
                   [](const py::dict& kw) {
                     return make(kw["l0"], kw["r"], kw["h"], kw["lambda0"], kw["l1"], kw["l2"], kw["m1"], kw["m2"],
                                 kw["mp"], kw["c1"], kw["c2"], kw["J1"], kw["J2"], kw["Jp"], kw["g"], py::float_(0.02));
                   }));
  c.def("__repr__", [](const PyRPS3& d) {
    const auto& p = d.md.params();
    return py::str("RPS3(l0={}, r={}, h={}, lambda0={}, l1={}, l2={}, m1={}, m2={}, mp={}, g={})")
        .format(p.l0, p.r, p.h, p.lambda0, p.l1, p.l2, p.m1, p.m2, p.mp, p.g0);
  });
}
