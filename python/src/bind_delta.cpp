// Delta robot: the family adapter of the generic binding (family.hpp) and what only the
// Delta has (its parameters, internal forces, multipliers, measures). pardyn.Delta in
// python/pardyn/_families.py gives the methods their signatures (docs/python.md).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <string>

#include "pardyn/delta/derivatives.hpp"
#include "family.hpp"
#include "timing_binding.hpp"
#include "pardyn/delta.hpp"
#include "pardyn/delta/regressor.hpp"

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

namespace dl = pardyn::delta;
constexpr const char* kDelta = "Delta";

template <class S>
Status pose_from_platform(const dl::DeltaModel<S>& m, const V3<S>& p, dl::DeltaPose<S>& pose,
                          const dl::Tolerances<S>& tol) {
  Status st = dl::inverse_kinematics(m, p, pose);
  if (pardyn::ok(st)) st = dl::factorize(m, pose, tol);
  return st;
}

struct DeltaFamily {
  static constexpr const char* kName = "Delta";
  static constexpr bool kSeeded = false;
  template <class S> using Model = dl::DeltaModel<S>;
  template <class S> using Options = dl::DynamicsOptions<S>;
  using Traits = dl::DeltaTraits<double>;

  // model= "complete" | "A" | "B" | a number nu1 in [0, 1]; method= "lagrange" | "virtual_work" | "newton_euler".
  template <class S>
  static Options<S> options(const char* fn, const py::dict& o) {
    Options<S> opt;
    const py::object model = pardyn_py::option(o, "model");
    if (model.is_none()) {
      opt.forearm = dl::ForearmModel<S>::complete();
    } else if (py::isinstance<py::str>(model)) {
      switch (pardyn_py::choice(fn, "model", model, {"complete", "A", "B"})) {
        case 0: opt.forearm = dl::ForearmModel<S>::complete(); break;
        case 1: opt.forearm = dl::ForearmModel<S>::model_A(); break;
        default: opt.forearm = dl::ForearmModel<S>::model_B(); break;
      }
    } else {
      if (py::isinstance<py::bool_>(model) ||
          !(py::isinstance<py::float_>(model) || py::isinstance<py::int_>(model) || py::hasattr(model, "__float__")))
        throw py::value_error(std::string(fn) + ": model must be \"complete\", \"A\", \"B\" or a number nu1 in [0, 1], got " +
                              py::repr(model).cast<std::string>());
      const double nu1 = model.cast<double>();
      if (!(nu1 >= 0.0 && nu1 <= 1.0))
        throw py::value_error(std::string(fn) + ": model: nu1 must be in [0, 1], got " + pardyn_py::show(nu1));
      opt.forearm = dl::ForearmModel<S>::simplified(S(nu1));
    }
    const py::object method = pardyn_py::option(o, "method");
    if (!method.is_none()) {
      switch (pardyn_py::choice(fn, "method", method, {"lagrange", "virtual_work", "newton_euler"})) {
        case 0: opt.method = dl::Method::Lagrange; break;
        case 1: opt.method = dl::Method::VirtualWork; break;
        default: opt.method = dl::Method::NewtonEuler; break;
      }
    }
    return opt;
  }
  template <class S, class Body>
  static auto with_traits(const Options<S>& o, Body&& body) {
    return body(dl::DeltaTraits<S>{}, o);
  }
  template <class S, class Body>
  static auto with_identification(const Options<S>& o, Body&& body) {
    return body(dl::IdentificationTraits<S>{}, o);
  }
  template <class S, class Body>
  static auto with_timing(const Options<S>& o, Body&& body) {
    return body(dl::DeltaTraits<S>{}, pardyn::timing::DeltaTask<S>{}, o);
  }
  template <class S>
  static Status inverse_dynamics_derivatives(const Model<S>& m, const Options<S>& o, const V3<S>& p, const V3<S>& pd,
                                             const V3<S>& pdd, M3<S>& a, M3<S>& b, M3<S>& c) {
    return dl::inverse_dynamics_derivatives(m, p, pd, pdd, a, b, c, o);
  }
  template <class S>
  struct Warm {  // the Delta's forward kinematics is closed-form: no warm start
    Warm(const Model<S>&, const Options<S>&) {}
    Status prepare(const Model<S>&, const S*, const S*, Options<S>&) const { return Status::Ok; }
  };

  template <class S>
  static Status inverse_kinematics(const Model<S>& m, const Options<S>&, const V3<S>& p, V3<S>& theta) {
    return dl::inverse_kinematics(m, p, theta);
  }
  template <class S>
  static Status joint_velocity(const Model<S>& m, const Options<S>& o, const V3<S>& p, const V3<S>& pd, V3<S>& thd) {
    dl::DeltaPose<S> pose;
    const Status st = pose_from_platform(m, p, pose, o.tol);
    if (pardyn::ok(st)) dl::joint_velocity(pose, pd, thd);
    return st;
  }
  template <class S>
  static Status joint_acceleration(const Model<S>& m, const Options<S>& o, const V3<S>& p, const V3<S>& pd,
                                   const V3<S>& pdd, V3<S>& thdd) {
    dl::DeltaMotion<S> mo;
    const Status st = dl::motion_from_platform(m, p, pd, pdd, mo, o.tol);
    if (pardyn::ok(st)) thdd = mo.thetadd;
    return st;
  }
  template <class S>
  static Status inverse_dynamics(const Model<S>& m, const Options<S>& o, const V3<S>& p, const V3<S>& pd,
                                 const V3<S>& pdd, V3<S>& tau) {
    return dl::inverse_dynamics(m, p, pd, pdd, tau, o);
  }
  template <class S>
  static Status energies(const Model<S>& m, const Options<S>& o, const V3<S>& p, const V3<S>& pd, S& T, S& V) {
    dl::DeltaPose<S> pose;
    const Status st = pose_from_platform(m, p, pose, o.tol);
    if (!pardyn::ok(st)) return st;
    V3<S> thd;
    dl::joint_velocity(pose, pd, thd);
    T = dl::DeltaTraits<S>::kinetic_energy(m, pose, thd, o);
    V = dl::DeltaTraits<S>::potential_energy(m, pose, o);
    return Status::Ok;
  }
  template <class S>
  static Status forward_kinematics(const Model<S>& m, const Options<S>&, Warm<S>&, const V3<S>& theta, const S*,
                                   V3<S>& p) {
    return dl::forward_kinematics(m, theta, p);
  }
  template <class S>
  static Status platform_motion(const Model<S>& m, const Options<S>&, Warm<S>&, const V3<S>& th, const V3<S>& thd,
                                const V3<S>& thdd, const S*, V3<S>& p, V3<S>& pd, V3<S>& pdd) {
    dl::DeltaMotion<S> mo;
    const Status st = dl::motion_from_joints(m, th, thd, thdd, mo);
    if (!pardyn::ok(st)) return st;
    p = mo.pose.p;
    pd = mo.pd;
    pdd = mo.pdd;
    return st;
  }
};

using PyDelta = pardyn_py::Robot<DeltaFamily>;
using pardyn_py::kMat;
using pardyn_py::kVec;
using pardyn_py::task_kernel;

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

PyDelta make_delta(py::object R, py::object r, py::object L, py::object l, py::object m1, py::object m2,
                   py::object mP, py::object c1, py::object I1, py::object Im, py::object mE, py::object gamma,
                   py::object g, py::object rP, py::object w) {
  using pardyn_py::nonnegative;
  using pardyn_py::positive;
  dl::DeltaParams<double> p;
  p.R = positive(kDelta, "R", R);
  p.r = positive(kDelta, "r", r);
  p.L = positive(kDelta, "L", L);
  p.l = positive(kDelta, "l", l);
  p.m1 = nonnegative(kDelta, "m1", m1);
  p.m2 = nonnegative(kDelta, "m2", m2);
  p.mP = nonnegative(kDelta, "mP", mP);
  dl::apply_default_inertia(p);
  if (!c1.is_none()) p.c1 = pardyn_py::number(kDelta, "c1", c1);
  if (!I1.is_none()) p.I1 = nonnegative(kDelta, "I1", I1);
  if (!w.is_none()) p.w = positive(kDelta, "w", w);
  p.Im = nonnegative(kDelta, "Im", Im);
  p.mE = nonnegative(kDelta, "mE", mE);
  p.g0 = nonnegative(kDelta, "g", g);
  if (!gamma.is_none()) p.gamma = pardyn_py::vec3_param(kDelta, "gamma", gamma);
  if (!rP.is_none()) p.rP = pardyn_py::vec3_param(kDelta, "rP", rP);
  PyDelta d;
  const Status st = dl::DeltaModel<double>::create(p, d.md);
  if (!pardyn::ok(st)) {
    if (!(p.L + p.l > std::abs(p.R - p.r)))
      throw py::value_error("Delta: no workspace: L + l must exceed |R - r|");
    // create's resolvability rule (delta/params.hpp): an arm or forearm under 64 eps of the
    // largest length is below the robot's precision.
    pardyn_py::check_resolvable("Delta", {{"L", p.L}, {"l", p.l}}, std::max({p.R, p.r, p.L, p.l}));
    throw py::value_error("Delta: gamma: the three leg azimuths must be distinct (" +
                          std::string(pardyn::to_string(st)) + ")");
  }
  make_twin(d);
  return d;
}

py::dict to_dict(const PyDelta& d) {
  const auto& p = d.md.params();
  return py::dict("R"_a = p.R, "r"_a = p.r, "L"_a = p.L, "l"_a = p.l, "m1"_a = p.m1, "m2"_a = p.m2, "mP"_a = p.mP,
                  "c1"_a = p.c1, "I1"_a = p.I1, "Im"_a = p.Im, "mE"_a = p.mE, "gamma"_a = pardyn_py::list_of(p.gamma),
                  "g"_a = p.g0, "rP"_a = pardyn_py::list_of(p.rP), "w"_a = p.w);
}

}  // namespace

void bind_delta(py::module_& m) {
  py::class_<PyDelta> c(m, "Delta", "The C++ Delta robot (use pardyn.Delta).");
  c.def(py::init(&make_delta), "R"_a, "r"_a, "L"_a, "l"_a, "m1"_a, "m2"_a, "mP"_a, "c1"_a = py::none(),
        "I1"_a = py::none(), "Im"_a = py::float_(0.0), "mE"_a = py::float_(0.0), "gamma"_a = py::none(),
        "g"_a = py::float_(9.81), "rP"_a = py::none(), "w"_a = py::none());
  c.def_static("brinker2015", [] {
    PyDelta d;
    (void)dl::DeltaModel<double>::create(dl::brinker2015<double>(), d.md);
    make_twin(d);
    return d;
  }, "The reference robot of Brinker, Corves, Wahle (2015), Table 1.");
  c.def("with_payload", [](const PyDelta& d, double mass) {
    PyDelta o;
    if (!pardyn::ok(d.md.with_payload(mass, o.md))) throw py::value_error("with_payload: invalid mass");
    make_twin(o);
    return o;
  }, "mass"_a, "A copy with `mass` [kg] added to the platform.");
  c.def("to_dict", &to_dict, "The parameters as a dict of the constructor's keywords (JSON types).");
  pardyn_py::bind_family<DeltaFamily>(c);
  pardyn_py::bind_identification<DeltaFamily>(c, make_twin);
  pardyn_py::bind_timing<DeltaFamily>(c);
  pardyn_py::bind_derivatives<DeltaFamily>(c);

  // What only the Delta has.
  c.def("jacobian", [](const PyDelta& d, py::object p, py::dict o) {
    return task_kernel<DeltaFamily>(d, "jacobian", std::array<Input, 1>{{{"p", p}}}, std::array<Shape, 1>{kMat}, o,
                                    [](const auto& md, const auto& opt, const auto* const* in, auto* const* out) {
                                      using S = std::decay_t<decltype(**in)>;
                                      M3<S> J = M3<S>::Zero();
                                      const Status st = dl::jacobian(md, vec(in[0]), J, opt.tol);
                                      put(out[0], J);
                                      return st;
                                    });
  }, "p"_a, "options"_a = py::dict());
  c.def("singularity_measures", [](const PyDelta& d, py::object p, py::dict o) {
    return task_kernel<DeltaFamily>(d, "singularity_measures", std::array<Input, 1>{{{"p", p}}},
                                    std::array<Shape, 1>{Shape{2}}, o,
                                    [](const auto& md, const auto&, const auto* const* in, auto* const* out) {
                                      using S = std::decay_t<decltype(**in)>;
                                      dl::DeltaPose<S> pose;
                                      Status st = dl::inverse_kinematics(md, vec(in[0]), pose);
                                      dl::Tolerances<S> none;
                                      none.min_serial = none.min_parallel = S(0);
                                      if (pardyn::ok(st)) st = dl::factorize(md, pose, none);
                                      // An exactly singular pose still has its measures (0): report them.
                                      if (st == Status::Singular) st = Status::Ok;
                                      out[0][0] = pardyn::ok(st) ? pose.serial_measure : S(0);
                                      out[0][1] = pardyn::ok(st) ? pose.parallel_measure : S(0);
                                      return st;
                                    });
  }, "p"_a, "options"_a = py::dict());
  c.def("internal_forces", [](const PyDelta& d, py::object p, py::object pd, py::object pdd, py::dict o) {
    py::object res = task_kernel<DeltaFamily>(
        d, "internal_forces", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}},
        std::array<Shape, 7>{kVec, kMat, kMat, kMat, kVec, kVec, Shape{1}}, o,
        [](const auto& md, const auto& opt, const auto* const* in, auto* const* out) {
          using S = std::decay_t<decltype(**in)>;
          dl::DeltaMotion<S> mo;
          const Status st = dl::motion_from_platform(md, vec(in[0]), vec(in[1]), vec(in[2]), mo, opt.tol);
          dl::InternalForces<S> F;
          V3<S> tau = V3<S>::Zero();
          if (pardyn::ok(st)) dl::newton_euler(md, mo, opt.forearm, tau, &F);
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
    py::tuple t = res;
    py::dict out("tau"_a = t[0], "platform_joint"_a = t[1], "elbow_joint"_a = t[2], "tangential"_a = t[3],
                 "axial"_a = t[4], "rod_difference"_a = t[5]);
    py::array resolved = t[6];
    out["rods_resolved"] = resolved.attr("astype")("bool").attr("reshape")(
        resolved.attr("shape").attr("__getitem__")(py::slice(0, resolved.ndim() - 1, 1)));
    return out;
  }, "p"_a, "pd"_a, "pdd"_a, "options"_a = py::dict());
  c.def("lagrange_multipliers", [](const PyDelta& d, py::object p, py::object pd, py::object pdd, py::dict o) {
    return task_kernel<DeltaFamily>(d, "lagrange_multipliers", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}},
                                    std::array<Shape, 1>{kVec}, o,
                                    [](const auto& md, const auto& opt, const auto* const* in, auto* const* out) {
                                      using S = std::decay_t<decltype(**in)>;
                                      dl::DeltaMotion<S> mo;
                                      const Status st = dl::motion_from_platform(md, vec(in[0]), vec(in[1]),
                                                                                 vec(in[2]), mo, opt.tol);
                                      V3<S> tau = V3<S>::Zero(), lam = V3<S>::Zero();
                                      if (pardyn::ok(st)) dl::lagrange(md, mo, opt.forearm, tau, &lam);
                                      put(out[0], lam);
                                      return st;
                                    });
  }, "p"_a, "pd"_a, "pdd"_a, "options"_a = py::dict());
}
