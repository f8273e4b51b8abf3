// 3-RPS parallel robot: the family adapter of the generic binding (family.hpp) and what only
// the 3-RPS has. Task coordinates p = (z, alpha1, alpha2); joints theta of the actuation
// "revolute" (phi [rad]) or "prismatic" (lambda [m]), chosen per call (docs/rps3.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "pardyn/rps3/derivatives.hpp"
#include "family.hpp"
#include "timing_binding.hpp"
#include "pardyn/rps3.hpp"
#include "pardyn/rps3/regressor.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using pardyn::Status;
using pardyn_py::Input;
using pardyn_py::Shape;
using pardyn_py::V3;
using pardyn_py::M3;
using pardyn_py::put;
using pardyn_py::vec;

namespace {

namespace rp = pardyn::rps3;
constexpr const char* kRPS3 = "RPS3";

struct RPS3Family {
  static constexpr const char* kName = "RPS3";
  static constexpr bool kSeeded = true;  // forward kinematics is iterative: an optional seed per row
  template <class S> using Model = rp::RPS3Model<S>;
  template <class S>
  struct Options {
    rp::Actuation actuation = rp::Actuation::Revolute;
    rp::DynamicsOptions<S> dyn;
  };

  template <class S>
  static Options<S> options(const char* fn, const py::dict& o) {
    Options<S> opt;
    const py::object a = pardyn_py::option(o, "actuation");
    if (!a.is_none())
      opt.actuation = pardyn_py::choice(fn, "actuation", a, {"revolute", "prismatic"}) == 0 ? rp::Actuation::Revolute
                                                                                             : rp::Actuation::Prismatic;
    opt.dyn.method = rp::Method::Lagrange;
    const py::object method = pardyn_py::option(o, "method");
    if (!method.is_none())
      opt.dyn.method = pardyn_py::choice(fn, "method", method, {"lagrange", "virtual_work"}) == 0
                           ? rp::Method::Lagrange
                           : rp::Method::VirtualWork;
    return opt;
  }
  template <class S, class Body>
  static auto with_traits(const Options<S>& o, Body&& body) {
    if (o.actuation == rp::Actuation::Revolute) return body(rp::RevoluteTraits<S>{}, o.dyn);
    return body(rp::PrismaticTraits<S>{}, o.dyn);
  }
  template <class S, class Body>
  static auto with_identification(const Options<S>& o, Body&& body) {
    if (o.actuation == rp::Actuation::Revolute)
      return body(rp::IdentificationTraits<S, rp::Actuation::Revolute>{}, o.dyn);
    return body(rp::IdentificationTraits<S, rp::Actuation::Prismatic>{}, o.dyn);
  }
  template <class S, class Body>
  static auto with_timing(const Options<S>& o, Body&& body) {
    if (o.actuation == rp::Actuation::Revolute)
      return body(rp::RevoluteTraits<S>{}, pardyn::timing::RPS3Task<S, rp::Actuation::Revolute>{}, o.dyn);
    return body(rp::PrismaticTraits<S>{}, pardyn::timing::RPS3Task<S, rp::Actuation::Prismatic>{}, o.dyn);
  }
  template <class S>
  static Status inverse_dynamics_derivatives(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd,
                                             const V3<S>& xdd, M3<S>& a, M3<S>& b, M3<S>& c) {
    return rp::inverse_dynamics_derivatives(m, o.actuation, x, xd, xdd, a, b, c, o.dyn);
  }
  // Forward kinematics by Newton's method from the row's seed, or (none given) from the
  // previous row's solution, the first from the central configuration (h, 0, 0).
  template <class S>
  struct Warm {
    rp::Actuation actuation;
    V3<S> x;
    Warm(const Model<S>& m, const Options<S>& o) : actuation(o.actuation), x(S(m.params().h), S(0), S(0)) {}
    Status solve(const Model<S>& m, const V3<S>& q, const S* seed, rp::RPS3Pose<S>& pose,
                 const rp::DynamicsOptions<S>& o) {
      const Status st = rp::forward_kinematics(m, actuation, q, seed ? vec(seed) : x, pose, o.fk, o.tol);
      if (pardyn::ok(st)) x = pose.x;
      return st;
    }
    // The joint-space kernels then start from the converged pose.
    Status prepare(const Model<S>& m, const S* q, const S* seed, rp::DynamicsOptions<S>& o) {
      rp::RPS3Pose<S> pose;
      const Status st = solve(m, vec(q), seed, pose, o);
      o.use_seed = true;
      o.seed = pose.x;
      return st;
    }
  };

  template <class S>
  static Status motion(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd, const V3<S>& xdd,
                       rp::RPS3Motion<S>& mo) {
    return rp::motion_from_platform(m, x, xd, xdd, mo, o.dyn.tol);
  }
  template <class S>
  static Status inverse_kinematics(const Model<S>& m, const Options<S>& o, const V3<S>& x, V3<S>& q) {
    rp::RPS3Motion<S> mo;
    const Status st = motion(m, o, x, V3<S>(V3<S>::Zero()), V3<S>(V3<S>::Zero()), mo);
    if (pardyn::ok(st)) q = rp::joints(mo.pose, o.actuation);
    return st;
  }
  template <class S>
  static Status joint_velocity(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd, V3<S>& qd) {
    rp::RPS3Motion<S> mo;
    const Status st = motion(m, o, x, xd, V3<S>(V3<S>::Zero()), mo);
    if (pardyn::ok(st)) qd = rp::joint_rates(mo, o.actuation);
    return st;
  }
  template <class S>
  static Status joint_acceleration(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd,
                                   const V3<S>& xdd, V3<S>& qdd) {
    rp::RPS3Motion<S> mo;
    const Status st = motion(m, o, x, xd, xdd, mo);
    if (pardyn::ok(st)) qdd = rp::joint_accelerations(mo, o.actuation);
    return st;
  }
  template <class S>
  static Status inverse_dynamics(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd,
                                 const V3<S>& xdd, V3<S>& tau) {
    return rp::inverse_dynamics(m, o.actuation, x, xd, xdd, tau, o.dyn);
  }
  template <class S>
  static Status energies(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd, S& T, S& V) {
    rp::RPS3Motion<S> mo;
    const Status st = motion(m, o, x, xd, V3<S>(V3<S>::Zero()), mo);
    if (!pardyn::ok(st)) return st;
    T = rp::kinetic_energy(m, mo);
    V = rp::potential_energy(m, mo.pose);
    return st;
  }
  template <class S>
  static Status forward_kinematics(const Model<S>& m, const Options<S>& o, Warm<S>& warm, const V3<S>& q,
                                   const S* seed, V3<S>& x) {
    rp::RPS3Pose<S> pose;
    const Status st = warm.solve(m, q, seed, pose, o.dyn);
    if (pardyn::ok(st)) x = pose.x;
    return st;
  }
  template <class S>
  static Status platform_motion(const Model<S>& m, const Options<S>& o, Warm<S>& warm, const V3<S>& q,
                                const V3<S>& qd, const V3<S>& qdd, const S* seed, V3<S>& x, V3<S>& xd, V3<S>& xdd) {
    rp::RPS3Motion<S> mo;
    const Status st = rp::motion_from_joints(m, o.actuation, q, qd, qdd, seed ? vec(seed) : warm.x, mo, o.dyn.fk,
                                             o.dyn.tol);
    if (!pardyn::ok(st)) return st;
    warm.x = mo.pose.x;
    x = mo.pose.x;
    xd = mo.xd;
    xdd = mo.xdd;
    return st;
  }
};

using PyRPS3 = pardyn_py::Robot<RPS3Family>;
using pardyn_py::kMat;
using pardyn_py::kVec;
using pardyn_py::task_kernel;

// The float32 twin through the Status overload of cast: a parameter that overflows float is
// named (and not converted), one that underflows into an invalid robot is reported by cast's
// status; either way float32 calls then raise.
void make_twin(PyRPS3& d) {
  const auto& p = d.md.params();
  std::string why;
  using pardyn_py::to_float;
  to_float("l0", p.l0, why); to_float("r", p.r, why); to_float("h", p.h, why); to_float("lambda0", p.lambda0, why);
  to_float("l1", p.l1, why); to_float("l2", p.l2, why); to_float("c1", p.c1, why); to_float("c2", p.c2, why);
  to_float("m1", p.m1, why); to_float("m2", p.m2, why); to_float("mP", p.mp, why); to_float("J1", p.J1, why);
  to_float("J2", p.J2, why); to_float("Jp", p.Jp, why); to_float("g", p.g0, why);
  d.twin.problem = pardyn_py::twin_problem(why, why.empty() ? d.md.cast<float>(d.mf) : Status::NonFiniteInput);
}

PyRPS3 make(py::object l0, py::object r, py::object h, py::object lambda0, py::object l1, py::object l2, py::object m1,
            py::object m2, py::object mP, py::object c1, py::object c2, py::object J1, py::object J2, py::object Jp,
            py::object g, py::object leg_radius) {
  using pardyn_py::nonnegative;
  using pardyn_py::positive;
  rp::RPS3Params<double> p;
  p.l0 = positive(kRPS3, "l0", l0);
  p.r = positive(kRPS3, "r", r);
  p.h = positive(kRPS3, "h", h);
  p.lambda0 = nonnegative(kRPS3, "lambda0", lambda0);
  p.l1 = positive(kRPS3, "l1", l1);
  if (l2.is_none()) {
    p.apply_paper_piston_length();
    if (!(p.l2 > 0)) throw py::value_error("RPS3: l2 = h / cos(beta) - lambda0 must be > 0; give l2 or a smaller lambda0");
  } else {
    p.l2 = positive(kRPS3, "l2", l2);
  }
  p.m1 = nonnegative(kRPS3, "m1", m1);
  p.m2 = nonnegative(kRPS3, "m2", m2);
  p.mp = nonnegative(kRPS3, "mP", mP);
  p.g0 = nonnegative(kRPS3, "g", g);
  p.apply_default_inertia(positive(kRPS3, "leg_radius", leg_radius));
  if (!c1.is_none()) p.c1 = pardyn_py::number(kRPS3, "c1", c1);
  if (!c2.is_none()) p.c2 = pardyn_py::number(kRPS3, "c2", c2);
  if (!J1.is_none()) p.J1 = pardyn_py::inertia_param(kRPS3, "J1", J1);
  if (!J2.is_none()) p.J2 = pardyn_py::inertia_param(kRPS3, "J2", J2);
  if (!Jp.is_none()) p.Jp = pardyn_py::inertia_param(kRPS3, "Jp", Jp);
  PyRPS3 d;
  const Status st = rp::RPS3Model<double>::create(p, d.md);
  if (!pardyn::ok(st))
    pardyn_py::check_resolvable(kRPS3, {{"l0", p.l0}, {"r", p.r}, {"h", p.h}, {"l2", p.l2}},
                                std::max({p.l0, p.r, p.h, p.lambda0, p.l1, p.l2}));
  if (!pardyn::ok(st))
    throw py::value_error(std::string("RPS3: inertia tensors must be symmetric with non-negative moments obeying "
                                      "the triangle inequality (") + pardyn::to_string(st) + ")");
  make_twin(d);
  return d;
}

py::dict to_dict(const PyRPS3& d) {
  const auto& p = d.md.params();
  using pardyn_py::list_of;
  return py::dict("l0"_a = p.l0, "r"_a = p.r, "h"_a = p.h, "lambda0"_a = p.lambda0, "l1"_a = p.l1, "l2"_a = p.l2,
                  "m1"_a = p.m1, "m2"_a = p.m2, "mP"_a = p.mp, "c1"_a = p.c1, "c2"_a = p.c2, "J1"_a = list_of(p.J1),
                  "J2"_a = list_of(p.J2), "Jp"_a = list_of(p.Jp), "g"_a = p.g0);
}

// A task-side kernel of the 3-RPS's own: fill(model, options, motion, status, out) after the
// motion of the row's task state (missing rates are zero).
template <std::size_t K, std::size_t M, class Fill>
py::object with_motion(const PyRPS3& d, const char* fn, const std::array<Input, K>& ins, const std::array<Shape, M>& outs,
                       const py::dict& o, Fill fill) {
  return task_kernel<RPS3Family>(d, fn, ins, outs, o, [&](const auto& m, const auto& opt, const auto* const* in,
                                                           auto* const* out) {
    using S = std::decay_t<decltype(**in)>;
    const V3<S> zero = V3<S>::Zero();
    rp::RPS3Motion<S> mo;
    const Status st = RPS3Family::motion(m, opt, vec(in[0]), K > 1 ? vec(in[1]) : zero, K > 2 ? vec(in[2]) : zero, mo);
    return fill(m, opt, mo, st, out);
  });
}

}  // namespace

void bind_rps3(py::module_& mod) {
  py::class_<PyRPS3> c(mod, "RPS3", "The C++ 3-RPS robot (use pardyn.RPS3).");
  c.def(py::init(&make), "l0"_a, "r"_a, "h"_a, "lambda0"_a, "l1"_a, "l2"_a, "m1"_a, "m2"_a, "mP"_a, "c1"_a, "c2"_a,
        "J1"_a, "J2"_a, "Jp"_a, "g"_a, "leg_radius"_a);
  c.def_static("staicu_example", [] {
    PyRPS3 d;
    (void)rp::RPS3Model<double>::create(rp::staicu_example<double>(), d.md);
    make_twin(d);
    return d;
  });
  c.def("with_payload", [](const PyRPS3& d, double mass) {
    rp::RPS3Params<double> p = d.md.params();
    p.mp += mass;  // a point mass at the platform's centre of mass: Jp (about that centre) is unchanged
    PyRPS3 o;
    if (!pardyn::ok(rp::RPS3Model<double>::create(p, o.md))) throw py::value_error("with_payload: invalid mass");
    make_twin(o);
    return o;
  }, "mass"_a);
  c.def("to_dict", &to_dict);
  c.def_property_readonly("beta", [](const PyRPS3& d) { return d.md.beta(); }, "central leg inclination [rad]");
  pardyn_py::bind_family<RPS3Family>(c);
  pardyn_py::bind_identification<RPS3Family>(c, make_twin);
  pardyn_py::bind_timing<RPS3Family>(c);
  pardyn_py::bind_derivatives<RPS3Family>(c);

  c.def("parasitic_motion", [](const PyRPS3& d, py::object x, py::dict o) {
    return with_motion(d, "parasitic_motion", std::array<Input, 1>{{{"p", x}}}, std::array<Shape, 1>{kVec}, o,
                       [](const auto&, const auto&, const auto& mo, Status st, auto* const* out) {
                         using S = typename std::decay_t<decltype(mo.pose.p)>::Scalar;
                         put(out[0], V3<S>(mo.pose.p.x(), mo.pose.p.y(), mo.pose.alpha.z()));
                         return st;
                       });
  }, "p"_a, "options"_a = py::dict());
  c.def("singularity_measures", [](const PyRPS3& d, py::object x, py::dict o) {
    return with_motion(d, "singularity_measures", std::array<Input, 1>{{{"p", x}}}, std::array<Shape, 1>{kVec}, o,
                       [](const auto&, const auto&, const auto& mo, Status st, auto* const* out) {
                         out[0][0] = mo.pose.constraint_measure;
                         out[0][1] = mo.pose.revolute_measure;
                         out[0][2] = mo.pose.prismatic_measure;
                         return st;
                       });
  }, "p"_a, "options"_a = py::dict());
  c.def("jacobian", [](const PyRPS3& d, py::object x, py::dict o) {
    return with_motion(d, "jacobian", std::array<Input, 1>{{{"p", x}}}, std::array<Shape, 1>{kMat}, o,
                       [](const auto&, const auto& opt, const auto& mo, Status st, auto* const* out) {
                         if (pardyn::ok(st)) st = rp::actuation_status(mo.pose, opt.actuation);
                         put(out[0], rp::jacobian_inverse(mo.pose, opt.actuation));
                         return st;
                       });
  }, "p"_a, "options"_a = py::dict());
  c.def("inverse_jacobian", [](const PyRPS3& d, py::object x, py::dict o) {
    return with_motion(d, "inverse_jacobian", std::array<Input, 1>{{{"p", x}}}, std::array<Shape, 1>{kMat}, o,
                       [](const auto&, const auto& opt, const auto& mo, Status st, auto* const* out) {
                         put(out[0], rp::jacobian(mo.pose, opt.actuation));
                         return st;
                       });
  }, "p"_a, "options"_a = py::dict());
  c.def("platform_pose", [](const PyRPS3& d, py::object x, py::object xd, py::object xdd, py::dict o) {
    return with_motion(d, "platform_pose", std::array<Input, 3>{{{"p", x}, {"pd", xd}, {"pdd", xdd}}},
                       std::array<Shape, 6>{kVec, kVec, kVec, kVec, kVec, kVec}, o,
                       [](const auto&, const auto&, const auto& mo, Status st, auto* const* out) {
                         put(out[0], mo.pose.p); put(out[1], mo.pose.alpha);
                         put(out[2], mo.pd); put(out[3], mo.alphad);
                         put(out[4], mo.pdd); put(out[5], mo.alphadd);
                         return st;
                       });
  }, "p"_a, "pd"_a, "pdd"_a, "options"_a = py::dict());
  c.def("lagrange_multipliers", [](const PyRPS3& d, py::object x, py::object xd, py::object xdd, py::dict o) {
    return with_motion(d, "lagrange_multipliers", std::array<Input, 3>{{{"p", x}, {"pd", xd}, {"pdd", xdd}}},
                       std::array<Shape, 1>{kMat}, o,
                       [](const auto& m, const auto& opt, const auto& mo, Status st, auto* const* out) {
                         using S = typename std::decay_t<decltype(mo.pose.p)>::Scalar;
                         V3<S> tau;
                         Eigen::Matrix<S, 9, 1> mu = Eigen::Matrix<S, 9, 1>::Zero();
                         if (pardyn::ok(st)) st = rp::lagrange(m, mo, opt.actuation, tau, rp::Tolerances<S>{}, &mu);
                         for (int i = 0; i < 9; ++i) out[0][i] = mu(i);
                         return st;
                       });
  }, "p"_a, "pd"_a, "pdd"_a, "options"_a = py::dict());
}
