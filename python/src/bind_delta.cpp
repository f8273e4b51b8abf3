// Delta robot bindings: pardyn.Delta (docs/python.md). Keyword names follow CONVENTIONS.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <string>

#include "pardyn/delta.hpp"
#include "vectorize.hpp"

namespace py = pybind11;
using namespace pybind11::literals;
using pardyn::Status;
using pardyn_py::Input;
using pardyn_py::Shape;

namespace {

namespace dl = pardyn::delta;

template <class S> using V3 = pardyn::Vec3<S>;
template <class S> using M3 = pardyn::Mat3<S>;
using pardyn_py::put;
using pardyn_py::vec;

// The robot: a validated model in both scalars (float32 input runs the float kernels).
struct PyDelta {
  dl::DeltaModel<double> md;
  dl::DeltaModel<float> mf;
  pardyn_py::FloatTwin twin;  // why mf is not this robot (empty: it is)
  template <class S> const dl::DeltaModel<S>& model() const;
};
template <> const dl::DeltaModel<double>& PyDelta::model<double>() const { return md; }
template <> const dl::DeltaModel<float>& PyDelta::model<float>() const {
  twin.check("Delta");
  return mf;
}

// The float32 twin through the Status overload of cast (docs/robustness.md, Python): a
// parameter that overflows float is named (and not converted), one that underflows into an
// invalid robot is reported by cast's status; either way float32 calls then raise.
void make_twin(PyDelta& d) {
  const auto& p = d.md.params();
  std::string why;
  using pardyn_py::to_float;
  to_float("R", p.R, why); to_float("r", p.r, why); to_float("L", p.L, why); to_float("l", p.l, why);
  to_float("m1", p.m1, why); to_float("m2", p.m2, why); to_float("mP", p.mP, why); to_float("c1", p.c1, why);
  to_float("I1", p.I1, why); to_float("Im", p.Im, why); to_float("mE", p.mE, why); to_float("w", p.w, why);
  to_float("g", p.g0, why); to_float("gamma", p.gamma, why); to_float("rP", p.rP, why);
  d.twin.problem = pardyn_py::twin_problem(why, why.empty() ? d.md.cast<float>(d.mf) : Status::NonFiniteInput);
}

[[noreturn]] void bad_param(const std::string& name, const std::string& why, double value) {
  throw py::value_error("Delta: " + name + " " + why + ", got " + py::str(py::float_(value)).cast<std::string>());
}

// A parameter given as any Python number (bool and None refused), checked by name.
double number(const char* name, const py::handle& o) {
  if (o.is_none() || py::isinstance<py::bool_>(o) ||
      !(py::isinstance<py::float_>(o) || py::isinstance<py::int_>(o) || py::hasattr(o, "__float__")))
    throw py::value_error(std::string("Delta: ") + name + " must be a number, got " + py::repr(o).cast<std::string>());
  try {
    return o.cast<double>();
  } catch (const py::error_already_set&) {
  } catch (const py::cast_error&) {
  }
  throw py::value_error(std::string("Delta: ") + name + " must be one number, got " + py::repr(o).cast<std::string>());
}
double finite_param(const char* name, const py::handle& o) {
  const double v = number(name, o);
  if (!std::isfinite(v)) bad_param(name, "must be finite", v);
  return v;
}
double positive(const char* name, const py::handle& o) {
  const double v = finite_param(name, o);
  if (!(v > 0)) bad_param(name, "must be > 0", v);
  return v;
}
double nonnegative(const char* name, const py::handle& o) {
  const double v = finite_param(name, o);
  if (!(v >= 0)) bad_param(name, "must be >= 0", v);
  return v;
}

V3<double> vec3_param(const char* name, const py::object& o) {
  py::array_t<double, py::array::c_style | py::array::forcecast> a;
  try {
    a = py::cast<py::array_t<double, py::array::c_style | py::array::forcecast>>(o);
  } catch (const std::exception&) {
    throw py::value_error(std::string("Delta: ") + name + " must be three numbers");
  }
  if (a.ndim() != 1 || a.shape(0) != 3) throw py::value_error(std::string("Delta: ") + name + " must be three numbers");
  V3<double> v(a.at(0), a.at(1), a.at(2));
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(v(i))) throw py::value_error(std::string("Delta: ") + name + " must be finite");
  return v;
}

PyDelta make_delta(py::object R, py::object r, py::object L, py::object l, py::object m1, py::object m2,
                   py::object mP, py::object c1, py::object I1, py::object Im, py::object mE, py::object gamma,
                   py::object g, py::object rP, py::object w) {
  dl::DeltaParams<double> p;
  p.R = positive("R", R);
  p.r = positive("r", r);
  p.L = positive("L", L);
  p.l = positive("l", l);
  p.m1 = nonnegative("m1", m1);
  p.m2 = nonnegative("m2", m2);
  p.mP = nonnegative("mP", mP);
  dl::apply_default_inertia(p);
  if (!c1.is_none()) p.c1 = finite_param("c1", c1);
  if (!I1.is_none()) p.I1 = nonnegative("I1", I1);
  if (!w.is_none()) p.w = positive("w", w);
  p.Im = nonnegative("Im", Im);
  p.mE = nonnegative("mE", mE);
  p.g0 = nonnegative("g", g);
  if (!gamma.is_none()) p.gamma = vec3_param("gamma", gamma);
  if (!rP.is_none()) p.rP = vec3_param("rP", rP);
  PyDelta d;
  const Status st = dl::DeltaModel<double>::create(p, d.md);
  if (!pardyn::ok(st)) {
    if (!(p.L + p.l > std::abs(p.R - p.r)))
      throw py::value_error("Delta: no workspace: L + l must exceed |R - r|");
    throw py::value_error("Delta: gamma: the three leg azimuths must be distinct (" +
                          std::string(pardyn::to_string(st)) + ")");
  }
  make_twin(d);
  return d;
}

// model= "complete" | "A" | "B" | float nu1 in [0, 1]; method= "lagrange" | "virtual_work" | "newton_euler".
template <class S>
dl::DynamicsOptions<S> options(const py::object& model, const std::string& method) {
  dl::DynamicsOptions<S> opt;
  if (py::isinstance<py::str>(model)) {
    const std::string name = model.cast<std::string>();
    if (name == "complete") opt.forearm = dl::ForearmModel<S>::complete();
    else if (name == "A") opt.forearm = dl::ForearmModel<S>::model_A();
    else if (name == "B") opt.forearm = dl::ForearmModel<S>::model_B();
    else throw py::value_error("model must be \"complete\", \"A\", \"B\" or a number nu1 in [0, 1], got \"" + name + "\"");
  } else {
    double nu1;
    try {
      nu1 = model.cast<double>();
    } catch (const py::cast_error&) {
      throw py::value_error("model must be \"complete\", \"A\", \"B\" or a number nu1 in [0, 1]");
    }
    if (!(nu1 >= 0.0 && nu1 <= 1.0))
      throw py::value_error("model: nu1 must be in [0, 1], got " + py::str(py::float_(nu1)).cast<std::string>());
    opt.forearm = dl::ForearmModel<S>::simplified(S(nu1));
  }
  if (method == "lagrange") opt.method = dl::Method::Lagrange;
  else if (method == "virtual_work") opt.method = dl::Method::VirtualWork;
  else if (method == "newton_euler") opt.method = dl::Method::NewtonEuler;
  else throw py::value_error("method must be \"lagrange\", \"virtual_work\" or \"newton_euler\", got \"" + method + "\"");
  return opt;
}

template <class S>
Status pose_from_platform(const dl::DeltaModel<S>& m, const S* p, dl::DeltaPose<S>& pose) {
  Status st = dl::inverse_kinematics(m, vec(p), pose);
  if (pardyn::ok(st)) st = dl::factorize(m, pose);
  return st;
}

using pardyn_py::dispatch_scalar;
using pardyn_py::vectorize;

const Shape kVec{3};
const Shape kMat{3, 3};

py::object inverse_kinematics(const PyDelta& d, py::object p) {
  return dispatch_scalar(p, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    return vectorize<S>("inverse_kinematics", std::array<Input, 1>{{{"p", p}}}, std::array<Shape, 1>{kVec},
                        [&](const S* const* in, S* const* out) {
                          V3<S> th;
                          const Status st = dl::inverse_kinematics(m, vec(in[0]), th);
                          put(out[0], th);
                          return st;
                        });
  });
}

py::object forward_kinematics(const PyDelta& d, py::object theta) {
  return dispatch_scalar(theta, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    return vectorize<S>("forward_kinematics", std::array<Input, 1>{{{"theta", theta}}}, std::array<Shape, 1>{kVec},
                        [&](const S* const* in, S* const* out) {
                          V3<S> p;
                          const Status st = dl::forward_kinematics(m, vec(in[0]), p);
                          put(out[0], p);
                          return st;
                        });
  });
}

py::object jacobian(const PyDelta& d, py::object p) {
  return dispatch_scalar(p, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    return vectorize<S>("jacobian", std::array<Input, 1>{{{"p", p}}}, std::array<Shape, 1>{kMat},
                        [&](const S* const* in, S* const* out) {
                          M3<S> J;
                          const Status st = dl::jacobian(m, vec(in[0]), J);
                          put(out[0], J);
                          return st;
                        });
  });
}

py::object joint_velocity(const PyDelta& d, py::object p, py::object pd) {
  return dispatch_scalar(p, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    return vectorize<S>("joint_velocity", std::array<Input, 2>{{{"p", p}, {"pd", pd}}}, std::array<Shape, 1>{kVec},
                        [&](const S* const* in, S* const* out) {
                          dl::DeltaPose<S> pose;
                          const Status st = pose_from_platform(m, in[0], pose);
                          V3<S> thd = V3<S>::Zero();
                          if (pardyn::ok(st)) dl::joint_velocity(pose, vec(in[1]), thd);
                          put(out[0], thd);
                          return st;
                        });
  });
}

py::object joint_acceleration(const PyDelta& d, py::object p, py::object pd, py::object pdd) {
  return dispatch_scalar(p, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    return vectorize<S>("joint_acceleration", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}},
                        std::array<Shape, 1>{kVec}, [&](const S* const* in, S* const* out) {
                          dl::DeltaMotion<S> mo;
                          const Status st = dl::motion_from_platform(m, vec(in[0]), vec(in[1]),
                                                                     vec(in[2]), mo);
                          put(out[0], mo.thetadd);
                          return st;
                        });
  });
}

// (p, pd, pdd) from a joint state.
py::object platform_motion(const PyDelta& d, py::object theta, py::object thetad, py::object thetadd) {
  return dispatch_scalar(theta, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    return vectorize<S>("platform_motion",
                        std::array<Input, 3>{{{"theta", theta}, {"thetad", thetad}, {"thetadd", thetadd}}},
                        std::array<Shape, 3>{kVec, kVec, kVec}, [&](const S* const* in, S* const* out) {
                          dl::DeltaMotion<S> mo;
                          const Status st = dl::motion_from_joints(m, vec(in[0]), vec(in[1]),
                                                                   vec(in[2]), mo);
                          put(out[0], mo.pose.p);
                          put(out[1], mo.pd);
                          put(out[2], mo.pdd);
                          return st;
                        });
  });
}

py::object inverse_dynamics(const PyDelta& d, py::object p, py::object pd, py::object pdd, py::object model,
                            const std::string& method) {
  return dispatch_scalar(p, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    const dl::DynamicsOptions<S> opt = options<S>(model, method);
    return vectorize<S>("inverse_dynamics", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}},
                        std::array<Shape, 1>{kVec}, [&](const S* const* in, S* const* out) {
                          V3<S> tau;
                          const Status st = dl::inverse_dynamics(m, vec(in[0]), vec(in[1]),
                                                                 vec(in[2]), tau, opt);
                          put(out[0], tau);
                          return st;
                        });
  });
}

py::object inverse_dynamics_joint(const PyDelta& d, py::object th, py::object thd, py::object thdd, py::object model,
                                  const std::string& method) {
  return dispatch_scalar(th, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    const dl::DynamicsOptions<S> opt = options<S>(model, method);
    return vectorize<S>("inverse_dynamics_joint",
                        std::array<Input, 3>{{{"theta", th}, {"thetad", thd}, {"thetadd", thdd}}},
                        std::array<Shape, 1>{kVec}, [&](const S* const* in, S* const* out) {
                          V3<S> tau;
                          const Status st = dl::inverse_dynamics_joint(m, vec(in[0]), vec(in[1]),
                                                                       vec(in[2]), tau, opt);
                          put(out[0], tau);
                          return st;
                        });
  });
}

py::object mass_matrix(const PyDelta& d, py::object th, py::object model) {
  return dispatch_scalar(th, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    const dl::DynamicsOptions<S> opt = options<S>(model, "lagrange");
    return vectorize<S>("mass_matrix", std::array<Input, 1>{{{"theta", th}}}, std::array<Shape, 1>{kMat},
                        [&](const S* const* in, S* const* out) {
                          M3<S> M;
                          const Status st = dl::mass_matrix(m, vec(in[0]), M, opt);
                          put(out[0], M);
                          return st;
                        });
  });
}

py::object bias(const PyDelta& d, py::object th, py::object thd, py::object model) {
  return dispatch_scalar(th, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    const dl::DynamicsOptions<S> opt = options<S>(model, "lagrange");
    return vectorize<S>("bias", std::array<Input, 2>{{{"theta", th}, {"thetad", thd}}}, std::array<Shape, 1>{kVec},
                        [&](const S* const* in, S* const* out) {
                          V3<S> h;
                          const Status st = dl::bias(m, vec(in[0]), vec(in[1]), h, opt);
                          put(out[0], h);
                          return st;
                        });
  });
}

py::object gravity_torques(const PyDelta& d, py::object th, py::object model) {
  return dispatch_scalar(th, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    const dl::DynamicsOptions<S> opt = options<S>(model, "lagrange");
    return vectorize<S>("gravity_torques", std::array<Input, 1>{{{"theta", th}}}, std::array<Shape, 1>{kVec},
                        [&](const S* const* in, S* const* out) {
                          V3<S> tg;
                          const Status st = dl::gravity_torques(m, vec(in[0]), tg, opt);
                          put(out[0], tg);
                          return st;
                        });
  });
}

py::object forward_dynamics(const PyDelta& d, py::object th, py::object thd, py::object tau, py::object model) {
  return dispatch_scalar(th, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    const dl::DynamicsOptions<S> opt = options<S>(model, "lagrange");
    return vectorize<S>("forward_dynamics", std::array<Input, 3>{{{"theta", th}, {"thetad", thd}, {"tau", tau}}},
                        std::array<Shape, 1>{kVec}, [&](const S* const* in, S* const* out) {
                          V3<S> thdd;
                          const Status st = dl::forward_dynamics(m, vec(in[0]), vec(in[1]),
                                                                 vec(in[2]), thdd, opt);
                          put(out[0], thdd);
                          return st;
                        });
  });
}

// Newton-Euler with the cut forces: a dict of arrays (docs/python.md lists the keys).
py::dict internal_forces(const PyDelta& d, py::object p, py::object pd, py::object pdd, py::object model) {
  py::object res = dispatch_scalar(p, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    const dl::DynamicsOptions<S> opt = options<S>(model, "newton_euler");
    return vectorize<S>(
        "internal_forces", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}},
        std::array<Shape, 7>{kVec, kMat, kMat, kMat, kVec, kVec, Shape{1}}, [&](const S* const* in, S* const* out) {
          dl::DeltaMotion<S> mo;
          const Status st = dl::motion_from_platform(m, vec(in[0]), vec(in[1]),
                                                     vec(in[2]), mo, opt.tol);
          dl::InternalForces<S> F;
          V3<S> tau = V3<S>::Zero();
          if (pardyn::ok(st)) dl::newton_euler(m, mo, opt.forearm, tau, &F);
          put(out[0], tau);
          for (int i = 0; i < 3; ++i) {
            put(out[1] + 3 * i, F.platform_joint[i]);
            put(out[2] + 3 * i, F.elbow_joint[i]);
            put(out[3] + 3 * i, F.tangential[i]);
          }
          put(out[4], F.axial);
          put(out[5], F.rod_difference);
          out[6][0] = F.rods_resolved ? S(1) : S(0);
          return st;
        });
  });
  py::tuple t = res;
  py::dict out("tau"_a = t[0], "platform_joint"_a = t[1], "elbow_joint"_a = t[2], "tangential"_a = t[3],
               "axial"_a = t[4], "rod_difference"_a = t[5]);
  py::array resolved = t[6];
  out["rods_resolved"] = resolved.attr("astype")("bool").attr("reshape")(resolved.attr("shape").attr("__getitem__")(
      py::slice(0, resolved.ndim() - 1, 1)));
  return out;
}

// Lagrange multipliers of the closures Gamma_i = |P_i - E_i|^2 - l^2 (docs/delta.md, "Lagrange").
py::object lagrange_multipliers(const PyDelta& d, py::object p, py::object pd, py::object pdd, py::object model) {
  return dispatch_scalar(p, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = d.model<S>();
    const dl::DynamicsOptions<S> opt = options<S>(model, "lagrange");
    return vectorize<S>("lagrange_multipliers", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}},
                        std::array<Shape, 1>{kVec}, [&](const S* const* in, S* const* out) {
                          dl::DeltaMotion<S> mo;
                          const Status st = dl::motion_from_platform(m, vec(in[0]), vec(in[1]),
                                                                     vec(in[2]), mo, opt.tol);
                          V3<S> tau = V3<S>::Zero(), lam = V3<S>::Zero();
                          if (pardyn::ok(st)) dl::lagrange(m, mo, opt.forearm, tau, &lam);
                          put(out[0], lam);
                          return st;
                        });
  });
}

py::array_t<double> vec_out(const V3<double>& v) {
  py::array_t<double> a(3);
  for (int i = 0; i < 3; ++i) a.mutable_at(i) = v(i);
  return a;
}

py::dict to_dict(const PyDelta& d) {
  const auto& p = d.md.params();
  return py::dict("R"_a = p.R, "r"_a = p.r, "L"_a = p.L, "l"_a = p.l, "m1"_a = p.m1, "m2"_a = p.m2, "mP"_a = p.mP,
                  "c1"_a = p.c1, "I1"_a = p.I1, "Im"_a = p.Im, "mE"_a = p.mE, "gamma"_a = vec_out(p.gamma),
                  "g"_a = p.g0, "rP"_a = vec_out(p.rP), "w"_a = p.w);
}

}  // namespace

void bind_delta(py::module_& m) {
  py::class_<PyDelta> c(m, "Delta", R"doc(Delta robot (Clavel's Delta). Parameters in SI units, names as in docs/conventions.md:
R, r, L, l (base radius, platform radius, upper-arm and forearm lengths), m1, m2, mP (upper arm,
one whole forearm, platform + payload), c1 (arm centre of mass from the axis, default L/2), I1
(arm inertia about its centre of mass, default m1 L^2/12), Im (rotor inertia), mE (elbow mass),
gamma (leg azimuths [rad], default i 2 pi / 3), g (gravity magnitude). Keyword-only extras:
rP (platform centre-of-mass offset), w (parallelogram half width, default r/2).
Every method takes one state (shape (3,)) or a trajectory (shape (N, 3)).)doc");
  c.def(py::init(&make_delta), "R"_a, "r"_a, "L"_a, "l"_a, "m1"_a, "m2"_a, "mP"_a, "c1"_a = py::none(),
        "I1"_a = py::none(), "Im"_a = py::float_(0.0), "mE"_a = py::float_(0.0), "gamma"_a = py::none(),
        "g"_a = py::float_(9.81), py::kw_only(),
        "rP"_a = py::none(), "w"_a = py::none());
  c.def_static("brinker2015", [] {
    PyDelta d;
    (void)dl::DeltaModel<double>::create(dl::brinker2015<double>(), d.md);
    make_twin(d);
    return d;
  }, "The reference robot of Brinker, Corves, Wahle (2015), Table 1.");
  c.def("with_payload", [](const PyDelta& d, double mass) {
    if (!std::isfinite(mass)) throw py::value_error("with_payload: mass must be finite");
    if (!(mass >= 0)) throw py::value_error("with_payload: mass must be >= 0");
    PyDelta o;
    if (!pardyn::ok(d.md.with_payload(mass, o.md))) throw py::value_error("with_payload: invalid mass");
    make_twin(o);
    return o;
  }, "mass"_a, "A copy with `mass` [kg] added to the platform.");

#define PARDYN_PROP(name, doc) c.def_property_readonly(#name, [](const PyDelta& d) { return d.md.params().name; }, doc)
  PARDYN_PROP(R, "base radius [m]");
  PARDYN_PROP(r, "platform radius [m]");
  PARDYN_PROP(L, "upper-arm length [m]");
  PARDYN_PROP(l, "forearm length [m]");
  PARDYN_PROP(m1, "upper-arm mass [kg]");
  PARDYN_PROP(m2, "mass of one whole forearm [kg]");
  PARDYN_PROP(mP, "platform mass including payload [kg]");
  PARDYN_PROP(c1, "upper-arm centre of mass from the axis [m]");
  PARDYN_PROP(I1, "upper-arm inertia about its centre of mass [kg m^2]");
  PARDYN_PROP(Im, "rotor inertia about the axis [kg m^2]");
  PARDYN_PROP(mE, "lumped elbow mass [kg]");
  PARDYN_PROP(w, "parallelogram half width [m]");
#undef PARDYN_PROP
  c.def_property_readonly("g", [](const PyDelta& d) { return d.md.params().g0; }, "gravity magnitude [m/s^2]");
  c.def_property_readonly("gamma", [](const PyDelta& d) { return vec_out(d.md.params().gamma); }, "leg azimuths [rad]");
  c.def_property_readonly("rP", [](const PyDelta& d) { return vec_out(d.md.params().rP); }, "platform COM offset [m]");

  c.def("inverse_kinematics", &inverse_kinematics, "p"_a, "Joint angles theta [rad] of platform positions p [m].");
  c.def("forward_kinematics", &forward_kinematics, "theta"_a, "Platform positions p [m] of joint angles theta [rad].");
  c.def("jacobian", &jacobian, "p"_a, "J = dp/dtheta at platform positions p: shape (3, 3) or (N, 3, 3).");
  c.def("joint_velocity", &joint_velocity, "p"_a, "pd"_a, "Joint rates thetad of platform velocities pd at p.");
  c.def("joint_acceleration", &joint_acceleration, "p"_a, "pd"_a, "pdd"_a, "Joint accelerations thetadd.");
  c.def("platform_motion", &platform_motion, "theta"_a, "thetad"_a, "thetadd"_a,
        "(p, pd, pdd) of a joint state (forward kinematics, velocity and acceleration).");
  c.def("inverse_dynamics", &inverse_dynamics, "p"_a, "pd"_a, "pdd"_a, "model"_a = "complete", "method"_a = "lagrange",
        "Actuator torques [N m] for platform states. model: \"complete\", \"A\", \"B\" or a number nu1; "
        "method: \"lagrange\", \"virtual_work\" or \"newton_euler\".");
  c.def("inverse_dynamics_joint", &inverse_dynamics_joint, "theta"_a, "thetad"_a, "thetadd"_a, "model"_a = "complete",
        "method"_a = "lagrange", "Actuator torques for joint states.");
  c.def("mass_matrix", &mass_matrix, "theta"_a, "model"_a = "complete", "Joint-space mass matrix M(theta).");
  c.def("bias", &bias, "theta"_a, "thetad"_a, "model"_a = "complete", "h(theta, thetad): Coriolis, centrifugal, gravity.");
  c.def("gravity_torques", &gravity_torques, "theta"_a, "model"_a = "complete", "Torques holding the robot at rest.");
  c.def("forward_dynamics", &forward_dynamics, "theta"_a, "thetad"_a, "tau"_a, "model"_a = "complete",
        "Joint accelerations under torques tau.");
  c.def("internal_forces", &internal_forces, "p"_a, "pd"_a, "pdd"_a, "model"_a = "complete",
        "Newton-Euler cut forces: dict with tau, platform_joint, elbow_joint, tangential (each (3, 3): leg, xyz), "
        "axial, rod_difference (3,), rods_resolved.");
  c.def("lagrange_multipliers", &lagrange_multipliers, "p"_a, "pd"_a, "pdd"_a, "model"_a = "complete",
        "Multipliers lambda_i of the closures |P_i - E_i|^2 - l^2 = 0 [N/m].");
  c.def("to_dict", &to_dict, "The parameters as a dict of CONVENTIONS names (the constructor's keywords).");
  c.def(py::pickle([](const PyDelta& d) { return to_dict(d); },
                   [](const py::dict& kw) {
                     return make_delta(kw["R"], kw["r"], kw["L"], kw["l"], kw["m1"], kw["m2"], kw["mP"], kw["c1"],
                                       kw["I1"], kw["Im"], kw["mE"], kw["gamma"], kw["g"], kw["rP"], kw["w"]);
                   }));
  c.def("__repr__", [](const PyDelta& d) {
    const auto& p = d.md.params();
    return py::str("Delta(R={}, r={}, L={}, l={}, m1={}, m2={}, mP={}, c1={}, I1={}, Im={}, mE={}, g={})")
        .format(p.R, p.r, p.L, p.l, p.m1, p.m2, p.mP, p.c1, p.I1, p.Im, p.mE, p.g0);
  });
}
