// Carpal Wrist: the family adapter of the generic binding (family.hpp) and what only the wrist
// has. Task (tool-space) coordinates p = (alpha, beta, p_d) (Eqs. 5.3-5.4), joints theta [rad]
// (docs/carpal.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "pardyn/carpal/derivatives.hpp"
#include "family.hpp"
#include "timing_binding.hpp"
#include "pardyn/carpal.hpp"
#include "pardyn/carpal/regressor.hpp"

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

namespace cw = pardyn::carpal;
constexpr const char* kCarpal = "CarpalWrist";

struct CarpalFamily {
  static constexpr const char* kName = "CarpalWrist";
  static constexpr bool kSeeded = false;
  template <class S> using Model = cw::CarpalModel<S>;
  template <class S> using Options = cw::DynamicsOptions<S>;

  template <class S>
  static Options<S> options(const char* fn, const py::dict& o) {
    Options<S> opt;
    opt.method = cw::Method::Lagrange;
    const py::object method = pardyn_py::option(o, "method");
    if (!method.is_none())
      opt.method = pardyn_py::choice(fn, "method", method, {"lagrange", "virtual_work"}) == 0 ? cw::Method::Lagrange
                                                                                               : cw::Method::VirtualWork;
    return opt;
  }
  template <class S, class Body>
  static auto with_traits(const Options<S>& o, Body&& body) {
    return body(cw::CarpalTraits<S>{}, o);
  }
  template <class S, class Body>
  static auto with_identification(const Options<S>& o, Body&& body) {
    return body(cw::IdentificationTraits<S>{}, o);
  }
  template <class S, class Body>
  static auto with_timing(const Options<S>& o, Body&& body) {
    return body(cw::CarpalTraits<S>{}, pardyn::timing::CarpalTask<S>{}, o);
  }
  template <class S>
  static Status inverse_dynamics_derivatives(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd,
                                             const V3<S>& xdd, M3<S>& a, M3<S>& b, M3<S>& c) {
    return cw::inverse_dynamics_derivatives(m, x, xd, xdd, a, b, c, o);
  }
  template <class S>
  struct Warm {  // closed-form forward kinematics: no warm start
    Warm(const Model<S>&, const Options<S>&) {}
    Status prepare(const Model<S>&, const S*, const S*, Options<S>&) const { return Status::Ok; }
  };

  template <class S>
  static Status inverse_kinematics(const Model<S>& m, const Options<S>&, const V3<S>& x, V3<S>& theta) {
    return cw::inverse_kinematics(m, x, theta);
  }
  template <class S>
  static Status joint_velocity(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd, V3<S>& thd) {
    cw::CarpalMotion<S> mo;
    const Status st = cw::motion_from_tool(m, x, xd, V3<S>::Zero().eval(), mo, o.tol);
    if (pardyn::ok(st)) thd = mo.thetad;
    return st;
  }
  template <class S>
  static Status joint_acceleration(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd,
                                   const V3<S>& xdd, V3<S>& thdd) {
    cw::CarpalMotion<S> mo;
    const Status st = cw::motion_from_tool(m, x, xd, xdd, mo, o.tol);
    if (pardyn::ok(st)) thdd = mo.thetadd;
    return st;
  }
  template <class S>
  static Status inverse_dynamics(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd,
                                 const V3<S>& xdd, V3<S>& tau) {
    return cw::inverse_dynamics(m, x, xd, xdd, tau, o);
  }
  template <class S>
  static Status energies(const Model<S>& m, const Options<S>& o, const V3<S>& x, const V3<S>& xd, S& T, S& V) {
    cw::CarpalMotion<S> mo;
    const Status st = cw::motion_from_tool(m, x, xd, V3<S>::Zero().eval(), mo, o.tol);
    if (!pardyn::ok(st)) return st;
    const cw::Energy<S> E = cw::energy<S>(m, mo.pose.theta, mo.thetad);
    T = E.kinetic;
    V = E.potential;
    return st;
  }
  template <class S>
  static Status forward_kinematics(const Model<S>& m, const Options<S>&, Warm<S>&, const V3<S>& theta, const S*,
                                   V3<S>& x) {
    return cw::forward_kinematics(m, theta, x);
  }
  // (x, xd, xdd) of a joint state; singular at beta = 0 where alpha is undefined.
  template <class S>
  static Status platform_motion(const Model<S>& m, const Options<S>& o, Warm<S>&, const V3<S>& th, const V3<S>& thd,
                                const V3<S>& thdd, const S*, V3<S>& x, V3<S>& xd, V3<S>& xdd) {
    cw::CarpalMotion<S> mo;
    Status st = cw::motion_from_joints(m, th, thd, thdd, mo, o.tol);
    if (pardyn::ok(st)) st = cw::tool_rates_from_normal(mo.pose, mo.sd, mo.sdd, xd, xdd);
    if (!pardyn::ok(st)) return st;
    x = V3<S>(mo.pose.alpha, mo.pose.beta, mo.pose.plunge);
    return st;
  }
};

using PyCarpal = pardyn_py::Robot<CarpalFamily>;
using pardyn_py::kMat;
using pardyn_py::kVec;
using pardyn_py::task_kernel;

// The float32 twin through the Status overload of cast: a parameter that overflows float is
// named (and not converted), one that underflows into an invalid robot is reported by cast's
// status; either way float32 calls then raise.
void make_twin(PyCarpal& c) {
  const auto& p = c.md.params();
  std::string why;
  using pardyn_py::to_float;
  to_float("l", p.l, why); to_float("b", p.b, why); to_float("psi", p.psi, why);
  to_float("mP", p.tool_mass, why); to_float("tool_inertia", p.tool_inertia, why);
  to_float("tool_com", p.tool_com, why);
  const auto leg = [&why](const char* name, const cw::LegInertia<double>& a) {
    to_float(name, a.mass, why); to_float(name, a.com, why); to_float(name, a.inertia, why);
  };
  leg("base_leg", p.base_leg); leg("distal_leg", p.distal_leg);
  to_float("node_mass", p.node_mass, why); to_float("rotor_inertia", p.rotor_inertia, why);
  to_float("g", p.gravity, why);
  c.twin.problem = pardyn_py::twin_problem(why, why.empty() ? c.md.cast<float>(c.mf) : Status::NonFiniteInput);
}

cw::LegInertia<double> leg_param(const char* prefix, const py::object& mass, const py::object& com,
                                 const py::object& inertia, double l) {
  const std::string p(prefix);
  const double m = pardyn_py::nonnegative(kCarpal, (p + "_mass").c_str(), mass);
  cw::LegInertia<double> leg = cw::slender_leg(m, l);  // defaults: uniform slender rod
  if (!com.is_none()) leg.com = pardyn_py::number(kCarpal, (p + "_com").c_str(), com);
  if (!inertia.is_none()) leg.inertia = pardyn_py::vec3_param(kCarpal, (p + "_inertia").c_str(), inertia);
  return leg;
}

// g: a magnitude along -z of the base, or the whole gravity vector (a wrist rides on an arm).
V3<double> gravity_param(const py::object& g) {
  if (py::isinstance<py::float_>(g) || py::isinstance<py::int_>(g) || py::isinstance<py::bool_>(g) ||
      g.is_none() || py::isinstance<py::str>(g))
    return V3<double>(0, 0, -pardyn_py::nonnegative(kCarpal, "g", g));
  return pardyn_py::vec3_param(kCarpal, "g", g);
}

PyCarpal make_carpal(py::object l, py::object b, py::object mP, py::object tool_inertia, py::object tool_com,
                     py::object g, py::object psi, py::object base_leg_mass, py::object base_leg_com,
                     py::object base_leg_inertia, py::object distal_leg_mass, py::object distal_leg_com,
                     py::object distal_leg_inertia, py::object node_mass, py::object rotor_inertia) {
  using pardyn_py::nonnegative;
  cw::CarpalParams<double> p;
  p.l = pardyn_py::positive(kCarpal, "l", l);
  p.b = pardyn_py::positive(kCarpal, "b", b);
  p.tool_mass = nonnegative(kCarpal, "mP", mP);
  if (!tool_inertia.is_none()) p.tool_inertia = pardyn_py::inertia_param(kCarpal, "tool_inertia", tool_inertia);
  if (!tool_com.is_none()) p.tool_com = pardyn_py::vec3_param(kCarpal, "tool_com", tool_com);
  p.gravity = gravity_param(g);
  if (!psi.is_none()) p.psi = pardyn_py::vec3_param(kCarpal, "psi", psi);
  p.base_leg = leg_param("base_leg", base_leg_mass, base_leg_com, base_leg_inertia, p.l);
  p.distal_leg = leg_param("distal_leg", distal_leg_mass, distal_leg_com, distal_leg_inertia, p.l);
  p.node_mass = nonnegative(kCarpal, "node_mass", node_mass);
  p.rotor_inertia = nonnegative(kCarpal, "rotor_inertia", rotor_inertia);
  PyCarpal c;
  const Status st = cw::CarpalModel<double>::create(p, c.md);
  if (!pardyn::ok(st)) pardyn_py::check_resolvable(kCarpal, {{"l", p.l}, {"b", p.b}}, std::max(p.l, p.b));
  if (!pardyn::ok(st))
    throw py::value_error(std::string("CarpalWrist: invalid parameters (") + pardyn::to_string(st) +
                          "): inertias must be physical (tool_inertia symmetric, positive semidefinite, triangle "
                          "inequality) and the leg azimuths psi distinct");
  make_twin(c);
  return c;
}

py::dict to_dict(const PyCarpal& c) {
  const auto& p = c.md.params();
  using pardyn_py::list_of;
  // g as a magnitude when gravity is along -z (the constructor's default form), else the vector.
  const bool down = p.gravity.x() == 0 && p.gravity.y() == 0 && p.gravity.z() <= 0;
  const py::object g = down ? py::object(py::float_(-p.gravity.z())) : py::object(list_of(p.gravity));
  return py::dict("l"_a = p.l, "b"_a = p.b, "mP"_a = p.tool_mass, "tool_inertia"_a = list_of(p.tool_inertia),
                  "tool_com"_a = list_of(p.tool_com), "g"_a = g, "psi"_a = list_of(p.psi),
                  "base_leg_mass"_a = p.base_leg.mass, "base_leg_com"_a = p.base_leg.com,
                  "base_leg_inertia"_a = list_of(p.base_leg.inertia), "distal_leg_mass"_a = p.distal_leg.mass,
                  "distal_leg_com"_a = p.distal_leg.com, "distal_leg_inertia"_a = list_of(p.distal_leg.inertia),
                  "node_mass"_a = p.node_mass, "rotor_inertia"_a = p.rotor_inertia);
}

}  // namespace

void bind_carpal(py::module_& m) {
  py::class_<PyCarpal> c(m, "CarpalWrist", "The C++ Carpal Wrist (use pardyn.CarpalWrist).");
  c.def(py::init(&make_carpal), "l"_a, "b"_a, "mP"_a, "tool_inertia"_a, "tool_com"_a, "g"_a, "psi"_a,
        "base_leg_mass"_a, "base_leg_com"_a, "base_leg_inertia"_a, "distal_leg_mass"_a, "distal_leg_com"_a,
        "distal_leg_inertia"_a, "node_mass"_a, "rotor_inertia"_a);
  c.def_static("canfield1997", [] {
    PyCarpal w;
    make_twin(w);
    return w;
  });
  c.def("with_payload", [](const PyCarpal& w, double mass) {
    cw::CarpalParams<double> p = w.md.params();
    p.tool_mass += mass;  // a point mass at the tool's centre of mass: tool_inertia (about it) is unchanged
    PyCarpal o;
    if (!pardyn::ok(cw::CarpalModel<double>::create(p, o.md))) throw py::value_error("with_payload: invalid mass");
    make_twin(o);
    return o;
  }, "mass"_a);
  c.def("to_dict", &to_dict);
  pardyn_py::bind_family<CarpalFamily>(c);
  pardyn_py::bind_identification<CarpalFamily>(c, make_twin);
  pardyn_py::bind_timing<CarpalFamily>(c);
  pardyn_py::bind_derivatives<CarpalFamily>(c);

  c.def("distal_frame", [](const PyCarpal& w, py::object theta, py::dict o) {
    py::object res = task_kernel<CarpalFamily>(
        w, "distal_frame", std::array<Input, 1>{{{"theta", theta}}}, std::array<Shape, 4>{kVec, Shape{}, kMat, kVec}, o,
        [](const auto& md, const auto& opt, const auto* const* in, auto* const* out) {
          using S = std::decay_t<decltype(**in)>;
          cw::CarpalPose<S> pose;
          const Status st = cw::forward_kinematics(md, vec(in[0]), pose, opt.tol);
          put(out[0], pose.normal);
          out[1][0] = pose.plunge;
          put(out[2], pose.R);
          put(out[3], pose.centre);
          return st;
        });
    py::tuple t = res;
    return py::dict("normal"_a = t[0], "plunge"_a = t[1], "R"_a = t[2], "centre"_a = t[3]);
  }, "theta"_a, "options"_a = py::dict());
  c.def("jacobian", [](const PyCarpal& w, py::object theta, py::dict o) {
    return task_kernel<CarpalFamily>(w, "jacobian", std::array<Input, 1>{{{"theta", theta}}}, std::array<Shape, 1>{kMat},
                                     o, [](const auto& md, const auto&, const auto* const* in, auto* const* out) {
                                       using S = std::decay_t<decltype(**in)>;
                                       M3<S> J = M3<S>::Zero();
                                       const Status st = cw::jacobian(md, vec(in[0]), J);
                                       put(out[0], J);
                                       return st;
                                     });
  }, "theta"_a, "options"_a = py::dict());
  c.def("singularity_measures", [](const PyCarpal& w, py::object theta, py::dict o) {
    return task_kernel<CarpalFamily>(
        w, "singularity_measures", std::array<Input, 1>{{{"theta", theta}}}, std::array<Shape, 1>{kVec}, o,
        [](const auto& md, const auto&, const auto* const* in, auto* const* out) {
          using S = std::decay_t<decltype(**in)>;
          cw::CarpalPose<S> pose;
          Status st = cw::forward_kinematics(md, vec(in[0]), pose);
          cw::Tolerances<S> none;
          none.min_serial = none.min_parallel = none.min_constraint = S(0);
          if (pardyn::ok(st)) st = cw::factorize(md, pose, none);
          out[0][0] = pose.serial_measure;
          out[0][1] = pose.parallel_measure;
          out[0][2] = pose.constraint_measure;
          return st;
        });
  }, "theta"_a, "options"_a = py::dict());
  // (s, sd, sdd) with s = (N_1, N_2, p_d): regular at beta = 0.
  c.def("normal_motion", [](const PyCarpal& w, py::object th, py::object thd, py::object thdd, py::dict o) {
    return task_kernel<CarpalFamily>(
        w, "normal_motion", std::array<Input, 3>{{{"theta", th}, {"thetad", thd}, {"thetadd", thdd}}},
        std::array<Shape, 3>{kVec, kVec, kVec}, o,
        [](const auto& md, const auto& opt, const auto* const* in, auto* const* out) {
          using S = std::decay_t<decltype(**in)>;
          cw::CarpalMotion<S> mo;
          const Status st = cw::motion_from_joints(md, vec(in[0]), vec(in[1]), vec(in[2]), mo, opt.tol);
          put(out[0], V3<S>(mo.pose.normal.x(), mo.pose.normal.y(), mo.pose.plunge));
          put(out[1], mo.sd);
          put(out[2], mo.sdd);
          return st;
        });
  }, "theta"_a, "thetad"_a, "thetadd"_a, "options"_a = py::dict());
}
