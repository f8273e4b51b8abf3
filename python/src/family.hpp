#pragma once
// The generic binding of a robot family (docs/python.md, "Adding a robot family"). A family
// is described to Python by an adapter struct F:
//
//   static constexpr const char* kName;                 // "Delta", "RPS3", "CarpalWrist"
//   template <class S> using Model = ...;               // the C++ model
//   template <class S> struct Options;                  // parsed per call by
//   template <class S> static Options<S> options(const char* fn, const py::dict&);
//   template <class S, class Body> static py::object with_traits(const Options<S>&, Body&&);
//       // body(Traits{}, traits_options) with the traits of these options (the 3-RPS: per actuation)
//   template <class S> struct Warm;                     // per-call state of the joint side:
//       //  Warm(const Model<S>&, const Options<S>&); Status prepare(const Model<S>&, const S* theta,
//       //  const S* seed /* nullptr */, typename Traits::Options&): the 3-RPS's forward-kinematics warm start
//   static constexpr bool kSeeded;                      // joint-side calls take an optional `seed` input
//   task-side kernels on one state (S = float or double; V = Vec3<S>):
//     inverse_kinematics(m, o, p, theta), joint_velocity(m, o, p, pd, thetad),
//     joint_acceleration(m, o, p, pd, pdd, thetadd), inverse_dynamics(m, o, p, pd, pdd, tau),
//     energies(m, o, p, pd, T, V)
//   joint-side kinematics (through Warm): forward_kinematics(m, o, warm, theta, seed, p),
//     platform_motion(m, o, warm, theta, thetad, thetadd, seed, p, pd, pdd)
//
// bind_family<F>(cls) then binds every kernel the traits contract and the adapter give, once,
// through one vectorization path: the same names, inputs, shapes and errors on every family.
// Options reach C++ as one dict (the Python layer, pardyn/_robot.py, gives each method its
// real signature, keyword checks and deprecated spellings).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <string>
#include <type_traits>

#include "pardyn/core/derivatives.hpp"
#include "pardyn/core/identification.hpp"
#include "pardyn/sim/transition.hpp"
#include "pardyn/core/joint_space.hpp"
#include "params.hpp"
#include "payload_binding.hpp"
#include "vectorize.hpp"

namespace pardyn_py {

template <class S> using V3 = pardyn::Vec3<S>;
template <class S> using M3 = pardyn::Mat3<S>;

const Shape kVec{3};
const Shape kMat{3, 3};
const Shape kScalar{};

// A robot of family F in both scalars (float32 input runs the float kernels).
template <class F>
struct Robot {
  typename F::template Model<double> md;
  typename F::template Model<float> mf;
  FloatTwin twin;  // why mf is not this robot (empty: it is)

  template <class S>
  const typename F::template Model<S>& model() const {
    if constexpr (std::is_same<S, float>::value) {
      twin.check(F::kName);
      return mf;
    } else {
      return md;
    }
  }
};

// An option of the dict (None or absent: the fallback).
inline py::object option(const py::dict& o, const char* key) {
  return o.contains(key) ? py::reinterpret_borrow<py::object>(o[key]) : py::object(py::none());
}

template <std::size_t K>
std::array<Input, K + 1> with_input(const std::array<Input, K>& in, Input extra) {
  std::array<Input, K + 1> out;
  for (std::size_t k = 0; k < K; ++k) out[k] = in[k];
  out[K] = extra;
  return out;
}

// Task-side kernel: kernel(model, options, in, out) -> Status on every row.
template <class F, std::size_t K, std::size_t M, class Kernel>
py::object task_kernel(const Robot<F>& r, const char* fn, const std::array<Input, K>& ins,
                       const std::array<Shape, M>& outs, const py::dict& opts, Kernel&& kernel) {
  return dispatch_scalar(ins, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = r.template model<S>();
    const auto o = F::template options<S>(fn, opts);
    return vectorize<S>(fn, ins, outs, [&](const S* const* in, S* const* out) { return kernel(m, o, in, out); });
  });
}

// Joint-side kinematics with the family's warm start: kernel(model, options, warm, in, seed, out).
template <class F, std::size_t K, std::size_t M, class Kernel>
py::object warm_kernel(const Robot<F>& r, const char* fn, const std::array<Input, K>& ins,
                       const std::array<Shape, M>& outs, const py::dict& opts, Kernel&& kernel) {
  const py::object seed = option(opts, "seed");
  if (!F::kSeeded || seed.is_none()) {
    return dispatch_scalar(ins, [&](auto tag) {
      using S = decltype(tag);
      const auto& m = r.template model<S>();
      const auto o = F::template options<S>(fn, opts);
      typename F::template Warm<S> warm(m, o);
      return vectorize<S>(fn, ins, outs, [&](const S* const* in, S* const* out) {
        return kernel(m, o, warm, in, static_cast<const S*>(nullptr), out);
      });
    });
  }
  const auto all = with_input(ins, Input{"seed", seed});
  return dispatch_scalar(all, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = r.template model<S>();
    const auto o = F::template options<S>(fn, opts);
    typename F::template Warm<S> warm(m, o);
    return vectorize<S>(fn, all, outs, [&](const S* const* in, S* const* out) {
      return kernel(m, o, warm, in, in[K], out);
    });
  });
}

// Joint-side dynamics through the family's traits (core/joint_space.hpp):
// kernel(traits_tag, model, traits_options, in, out) after the warm start of the row.
template <class F, std::size_t K, std::size_t M, class Kernel>
py::object joint_kernel(const Robot<F>& r, const char* fn, const std::array<Input, K>& ins,
                        const std::array<Shape, M>& outs, const py::dict& opts, Kernel&& kernel) {
  return warm_kernel<F>(r, fn, ins, outs, opts, [&](const auto& m, const auto& o, auto& warm, const auto* const* in,
                                                    const auto* seed, auto* const* out) {
    return F::with_traits(o, [&](auto traits, auto topt) {
      pardyn::Status st = warm.prepare(m, in[0], seed, topt);
      if (!pardyn::ok(st)) return st;
      return kernel(traits, m, topt, in, out);
    });
  });
}

template <class S, int R, int C>
void put_block(S* x, const Eigen::Matrix<S, R, C>& v) {
  Eigen::Map<Eigen::Matrix<S, R, C, (C > 1 ? Eigen::RowMajor : Eigen::ColMajor)>> dst(x);
  dst = v;
}

// Exact derivatives (issue 16, core/derivatives.hpp and the families' derivatives.hpp): the
// task-side one through the adapter's inverse_dynamics_derivatives, the rest through the traits.
template <class F, class Cls>
void bind_derivatives(Cls& c) {
  using R = Robot<F>;
  using pardyn::Status;
  namespace pj = pardyn;
  using namespace pybind11::literals;
  const Shape k66{6, 6}, k63{6, 3};
  c.def("inverse_dynamics_derivatives", [](const R& r, py::object p, py::object pd, py::object pdd, py::dict o) {
    return task_kernel<F>(r, "inverse_dynamics_derivatives", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}},
                          std::array<Shape, 3>{kMat, kMat, kMat}, o,
                          [](const auto& m, const auto& opt, const auto* const* in, auto* const* out) {
                            using S = std::decay_t<decltype(**in)>;
                            M3<S> a, b, d;
                            const Status st = F::inverse_dynamics_derivatives(m, opt, vec(in[0]), vec(in[1]), vec(in[2]),
                                                                              a, b, d);
                            put(out[0], a);
                            put(out[1], b);
                            put(out[2], d);
                            return st;
                          });
  }, "p"_a, "pd"_a, "pdd"_a, "options"_a = py::dict(), "(dtau/dp, dtau/dpd, dtau/dpdd).");
  c.def("inverse_dynamics_joint_derivatives", [](const R& r, py::object th, py::object thd, py::object thdd, py::dict o) {
    return joint_kernel<F>(r, "inverse_dynamics_joint_derivatives",
                           std::array<Input, 3>{{{"theta", th}, {"thetad", thd}, {"thetadd", thdd}}},
                           std::array<Shape, 3>{kMat, kMat, kMat}, o,
                           [](auto traits, const auto& m, const auto& topt, const auto* const* in, auto* const* out) {
                             using T = decltype(traits);
                             pj::JointMatrix<T> a, b, d;
                             const Status st = pj::inverse_dynamics_joint_derivatives<T>(m, vec(in[0]), vec(in[1]),
                                                                                          vec(in[2]), a, b, d, topt);
                             put(out[0], a);
                             put(out[1], b);
                             put(out[2], d);
                             return st;
                           });
  }, "theta"_a, "thetad"_a, "thetadd"_a, "options"_a = py::dict(), "(dtau/dtheta, dtau/dthetad, dtau/dthetadd = M).");
  c.def("forward_dynamics_derivatives", [](const R& r, py::object th, py::object thd, py::object tau, py::dict o) {
    return joint_kernel<F>(r, "forward_dynamics_derivatives",
                           std::array<Input, 3>{{{"theta", th}, {"thetad", thd}, {"tau", tau}}},
                           std::array<Shape, 3>{kMat, kMat, kMat}, o,
                           [](auto traits, const auto& m, const auto& topt, const auto* const* in, auto* const* out) {
                             using T = decltype(traits);
                             pj::JointMatrix<T> a, b, d;
                             const Status st = pj::forward_dynamics_derivatives<T>(m, vec(in[0]), vec(in[1]), vec(in[2]),
                                                                                    a, b, d, topt);
                             put(out[0], a);
                             put(out[1], b);
                             put(out[2], d);
                             return st;
                           });
  }, "theta"_a, "thetad"_a, "tau"_a, "options"_a = py::dict(), "(dthetadd/dtheta, dthetadd/dthetad, dthetadd/dtau).");
  c.def("coriolis_matrix", [](const R& r, py::object th, py::object thd, py::dict o) {
    return joint_kernel<F>(r, "coriolis_matrix", std::array<Input, 2>{{{"theta", th}, {"thetad", thd}}},
                           std::array<Shape, 1>{kMat}, o,
                           [](auto traits, const auto& m, const auto& topt, const auto* const* in, auto* const* out) {
                             using T = decltype(traits);
                             pj::JointMatrix<T> C;
                             const Status st = pj::coriolis_matrix<T>(m, vec(in[0]), vec(in[1]), C, topt);
                             put(out[0], C);
                             return st;
                           });
  }, "theta"_a, "thetad"_a, "options"_a = py::dict(), "C(theta, thetad): Christoffel form, Mdot - 2C skew.");
  c.def("transition_jacobians", [k66, k63](const R& r, py::object th, py::object thd, py::object tau, double dt,
                                          py::object integrator, py::dict o) {
    if (!(dt > 0) || !std::isfinite(dt)) throw py::value_error("transition_jacobians: dt must be > 0, got " + show(dt));
    const pardyn::sim::Integrator integ = choice("transition_jacobians", "integrator", integrator,
                                                 {"rk4", "semi_implicit_euler"}) == 0
                                              ? pardyn::sim::Integrator::RK4
                                              : pardyn::sim::Integrator::SemiImplicitEuler;
    return joint_kernel<F>(r, "transition_jacobians", std::array<Input, 3>{{{"theta", th}, {"thetad", thd}, {"tau", tau}}},
                           std::array<Shape, 2>{k66, k63}, o,
                           [&](auto traits, const auto& m, const auto& topt, const auto* const* in, auto* const* out) {
                             using T = decltype(traits);
                             using S = typename T::Scalar;
                             pardyn::sim::StateMatrix<T> A;
                             pardyn::sim::InputMatrix<T> B;
                             const Status st = pardyn::sim::transition_jacobians<T>(m, vec(in[0]), vec(in[1]), vec(in[2]),
                                                                                     S(dt), integ, A, B, topt);
                             put_block(out[0], A);
                             put_block(out[1], B);
                             return st;
                           });
  }, "theta"_a, "thetad"_a, "tau"_a, "dt"_a, "integrator"_a = "rk4", "options"_a = py::dict(),
     "(A, B) of one integrator step: x = (theta, thetad), u = tau; A (6, 6), B (6, 3).");
}

// Regressor kernels (issue 14): tau = Y(state) pi with the family's standard parameter vector
// (F::with_identification gives the family's IdentificationTraits and dynamics options).
template <class F, std::size_t K>
py::object regressor_kernel(const Robot<F>& r, const char* fn, const std::array<Input, K>& ins, const py::dict& opts,
                            bool joint) {
  const py::object seed = option(opts, "seed");
  if (joint && F::kSeeded && !seed.is_none()) {
    const auto all = with_input(ins, Input{"seed", seed});
    return dispatch_scalar(all, [&](auto tag) {
      using S = decltype(tag);
      const auto& m = r.template model<S>();
      const auto o = F::template options<S>(fn, opts);
      return F::with_identification(o, [&](auto id, auto dyn) -> py::object {
        using I = decltype(id);
        typename F::template Warm<S> warm(m, o);
        return vectorize<S>(fn, all, std::array<Shape, 1>{Shape{3, I::kParams}}, [&](const S* const* in, S* const* out) {
          pardyn::Status st = warm.prepare(m, in[0], in[K], dyn);
          Eigen::Matrix<S, 3, I::kParams> Y = Eigen::Matrix<S, 3, I::kParams>::Zero();
          if (pardyn::ok(st)) st = I::regressor_joint(m, vec(in[0]), vec(in[1]), vec(in[2]), Y, dyn);
          put_block(out[0], Y);
          return st;
        });
      });
    });
  }
  return dispatch_scalar(ins, [&](auto tag) {
    using S = decltype(tag);
    const auto& m = r.template model<S>();
    const auto o = F::template options<S>(fn, opts);
    return F::with_identification(o, [&](auto id, auto dyn) -> py::object {
      using I = decltype(id);
      typename F::template Warm<S> warm(m, o);
      return vectorize<S>(fn, ins, std::array<Shape, 1>{Shape{3, I::kParams}}, [&](const S* const* in, S* const* out) {
        Eigen::Matrix<S, 3, I::kParams> Y = Eigen::Matrix<S, 3, I::kParams>::Zero();
        pardyn::Status st = pardyn::Status::Ok;
        if (joint) {
          st = warm.prepare(m, in[0], static_cast<const S*>(nullptr), dyn);
          if (pardyn::ok(st)) st = I::regressor_joint(m, vec(in[0]), vec(in[1]), vec(in[2]), Y, dyn);
        } else {
          st = I::regressor(m, vec(in[0]), vec(in[1]), vec(in[2]), Y, dyn);
        }
        put_block(out[0], Y);
        return st;
      });
    });
  });
}

// The standard parameter vector's names, units and values, and a robot from a vector.
template <class F, class Cls, class Make>
void bind_identification(Cls& c, Make make_twin) {
  using R = Robot<F>;
  using namespace pybind11::literals;
  c.def("regressor", [](const R& r, py::object p, py::object pd, py::object pdd, py::dict o) {
    return regressor_kernel<F>(r, "regressor", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}}, o, false);
  }, "p"_a, "pd"_a, "pdd"_a, "options"_a = py::dict(), "Y (3, P) or (N, 3, P): tau = Y pi at task states.");
  c.def("regressor_joint", [](const R& r, py::object th, py::object thd, py::object thdd, py::dict o) {
    return regressor_kernel<F>(r, "regressor_joint",
                               std::array<Input, 3>{{{"theta", th}, {"thetad", thd}, {"thetadd", thdd}}}, o, true);
  }, "theta"_a, "thetad"_a, "thetadd"_a, "options"_a = py::dict(), "Y (3, P) or (N, 3, P) at joint states.");
  c.def("identification", [](const R& r, py::dict o) {
    const auto opt = F::template options<double>("parameters", o);
    return F::with_identification(opt, [&](auto id, auto) -> py::object {
      using I = decltype(id);
      py::list names, units;
      for (int i = 0; i < I::kParams; ++i) {
        names.append(I::parameter_name(i));
        units.append(I::parameter_unit(i));
      }
      // values: None where the robot's standard parameters overflow double (products such as
      // m c^2 of valid masses and lengths); parameters() names that.
      Eigen::Matrix<double, I::kParams, 1> pi;
      py::object values = py::none();
      if (pardyn::ok(I::parameters(r.md, pi))) {
        py::array_t<double> v(I::kParams);
        for (int i = 0; i < I::kParams; ++i) v.mutable_at(i) = pi(i);
        values = v;
      }
      return py::make_tuple(names, units, values, I::kPlatformBegin, I::kPlatformParams, I::kFrictionBegin);
    });
  }, "options"_a = py::dict(), "(names, units, values, platform_begin, platform_count, friction_begin).");
  c.def("with_parameters", [make_twin](const R& r, py::object pi_obj, py::dict o) {
    const auto opt = F::template options<double>("with_parameters", o);
    return F::with_identification(opt, [&](auto id, auto) -> py::object {
      using I = decltype(id);
      const auto a = numbers(F::kName, "pi", pi_obj);
      if (a.ndim() != 1 || a.shape(0) != I::kParams)
        throw py::value_error(std::string("with_parameters: pi must have shape (") + std::to_string(I::kParams) +
                              ",), got " + shape_string(a));
      Eigen::Matrix<double, I::kParams, 1> pi;
      for (int i = 0; i < I::kParams; ++i) pi(i) = a.at(i);
      R out;
      pardyn::ParameterMask unmapped = 0;
      const pardyn::Status st = I::from_parameters(pi, r.md, out.md, &unmapped);
      if (!pardyn::ok(st)) {
        std::string names;
        for (int i = 0; i < I::kParams; ++i)
          if (unmapped & pardyn::parameter_bit(i)) names += std::string(names.empty() ? "" : ", ") + I::parameter_name(i);
        throw py::value_error(std::string("with_parameters: ") + pardyn::to_string(st) + ": " +
                              (names.empty() ? std::string("the parameters are not a valid model")
                                             : "these parameters do not map onto the model: " + names));
      }
      make_twin(out);
      return py::cast(std::move(out));
    });
  }, "pi"_a, "options"_a = py::dict(), "A robot carrying the standard parameters pi (legs equal, no friction).");
  c.def("payload_estimator", [](const R& r, py::dict o, int count, double forgetting, double initial_variance,
                                double max_variance) {
    const auto opt = F::template options<double>("PayloadEstimator", o);
    pardyn::RlsOptions<double> rls;
    rls.forgetting = forgetting;
    rls.initial_variance = initial_variance;
    rls.max_variance = max_variance;
    return F::with_identification(opt, [&](auto id, auto dyn) {
      return make_payload_estimator<F, decltype(id)>(r.md, opt, dyn, count, rls);
    });
  }, "options"_a, "count"_a, "forgetting"_a, "initial_variance"_a, "max_variance"_a,
     "A payload estimator (pardyn.PayloadEstimator) for this robot without its payload.");
}

// Everything every family has, bound once.
template <class F, class Cls>
void bind_family(Cls& c) {
  using R = Robot<F>;
  using pardyn::Status;
  namespace pj = pardyn;
  using namespace pybind11::literals;
  const py::dict none_opts;

  // --- task side: platform (task) coordinates p and their rates
  c.def("inverse_kinematics", [](const R& r, py::object p, py::dict o) {
    return task_kernel<F>(r, "inverse_kinematics", std::array<Input, 1>{{{"p", p}}}, std::array<Shape, 1>{kVec}, o,
                          [](const auto& m, const auto& opt, const auto* const* in, auto* const* out) {
                            using S = std::decay_t<decltype(**in)>;
                            V3<S> th = V3<S>::Zero();
                            const Status st = F::inverse_kinematics(m, opt, vec(in[0]), th);
                            put(out[0], th);
                            return st;
                          });
  }, "p"_a, "options"_a = py::dict(), "Joint coordinates theta of task poses p.");
  c.def("joint_velocity", [](const R& r, py::object p, py::object pd, py::dict o) {
    return task_kernel<F>(r, "joint_velocity", std::array<Input, 2>{{{"p", p}, {"pd", pd}}},
                          std::array<Shape, 1>{kVec}, o,
                          [](const auto& m, const auto& opt, const auto* const* in, auto* const* out) {
                            using S = std::decay_t<decltype(**in)>;
                            V3<S> thd = V3<S>::Zero();
                            const Status st = F::joint_velocity(m, opt, vec(in[0]), vec(in[1]), thd);
                            put(out[0], thd);
                            return st;
                          });
  }, "p"_a, "pd"_a, "options"_a = py::dict(), "Joint rates thetad of task rates pd at p.");
  c.def("joint_acceleration", [](const R& r, py::object p, py::object pd, py::object pdd, py::dict o) {
    return task_kernel<F>(r, "joint_acceleration", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}},
                          std::array<Shape, 1>{kVec}, o,
                          [](const auto& m, const auto& opt, const auto* const* in, auto* const* out) {
                            using S = std::decay_t<decltype(**in)>;
                            V3<S> thdd = V3<S>::Zero();
                            const Status st = F::joint_acceleration(m, opt, vec(in[0]), vec(in[1]), vec(in[2]), thdd);
                            put(out[0], thdd);
                            return st;
                          });
  }, "p"_a, "pd"_a, "pdd"_a, "options"_a = py::dict(), "Joint accelerations thetadd of a task state.");
  c.def("inverse_dynamics", [](const R& r, py::object p, py::object pd, py::object pdd, py::dict o) {
    return task_kernel<F>(r, "inverse_dynamics", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}},
                          std::array<Shape, 1>{kVec}, o,
                          [](const auto& m, const auto& opt, const auto* const* in, auto* const* out) {
                            using S = std::decay_t<decltype(**in)>;
                            V3<S> tau = V3<S>::Zero();
                            const Status st = F::inverse_dynamics(m, opt, vec(in[0]), vec(in[1]), vec(in[2]), tau);
                            put(out[0], tau);
                            return st;
                          });
  }, "p"_a, "pd"_a, "pdd"_a, "options"_a = py::dict(), "Actuator efforts tau for task states.");
  // Power of each actuator, tau_i thetad_i [W].
  c.def("power", [](const R& r, py::object p, py::object pd, py::object pdd, py::dict o) {
    return task_kernel<F>(r, "power", std::array<Input, 3>{{{"p", p}, {"pd", pd}, {"pdd", pdd}}},
                          std::array<Shape, 1>{kVec}, o,
                          [](const auto& m, const auto& opt, const auto* const* in, auto* const* out) {
                            using S = std::decay_t<decltype(**in)>;
                            V3<S> tau = V3<S>::Zero(), thd = V3<S>::Zero();
                            Status st = F::inverse_dynamics(m, opt, vec(in[0]), vec(in[1]), vec(in[2]), tau);
                            if (pj::ok(st)) st = F::joint_velocity(m, opt, vec(in[0]), vec(in[1]), thd);
                            put(out[0], V3<S>(pj::ok(st) ? V3<S>(tau.cwiseProduct(thd)) : V3<S>::Zero()));
                            return st;
                          });
  }, "p"_a, "pd"_a, "pdd"_a, "options"_a = py::dict(), "Power of each actuator tau_i thetad_i [W].");
  c.def("energies", [](const R& r, py::object p, py::object pd, py::dict o) {
    return task_kernel<F>(r, "energies", std::array<Input, 2>{{{"p", p}, {"pd", pd}}},
                          std::array<Shape, 2>{kScalar, kScalar}, o,
                          [](const auto& m, const auto& opt, const auto* const* in, auto* const* out) {
                            using S = std::decay_t<decltype(**in)>;
                            S T(0), V(0);
                            const Status st = F::energies(m, opt, vec(in[0]), vec(in[1]), T, V);
                            out[0][0] = pj::ok(st) ? T : S(0);
                            out[1][0] = pj::ok(st) ? V : S(0);
                            return st;
                          });
  }, "p"_a, "pd"_a, "options"_a = py::dict(), "(T, V): kinetic and potential energy [J] of task states.");

  // --- joint side: kinematics
  c.def("forward_kinematics", [](const R& r, py::object theta, py::dict o) {
    return warm_kernel<F>(r, "forward_kinematics", std::array<Input, 1>{{{"theta", theta}}},
                          std::array<Shape, 1>{kVec}, o,
                          [](const auto& m, const auto& opt, auto& warm, const auto* const* in, const auto* seed,
                             auto* const* out) {
                            using S = std::decay_t<decltype(**in)>;
                            V3<S> p = V3<S>::Zero();
                            const Status st = F::forward_kinematics(m, opt, warm, vec(in[0]), seed, p);
                            put(out[0], p);
                            return st;
                          });
  }, "theta"_a, "options"_a = py::dict(), "Task poses p of joint coordinates theta.");
  c.def("platform_motion", [](const R& r, py::object th, py::object thd, py::object thdd, py::dict o) {
    return warm_kernel<F>(r, "platform_motion",
                          std::array<Input, 3>{{{"theta", th}, {"thetad", thd}, {"thetadd", thdd}}},
                          std::array<Shape, 3>{kVec, kVec, kVec}, o,
                          [](const auto& m, const auto& opt, auto& warm, const auto* const* in, const auto* seed,
                             auto* const* out) {
                            using S = std::decay_t<decltype(**in)>;
                            V3<S> p = V3<S>::Zero(), pd = V3<S>::Zero(), pdd = V3<S>::Zero();
                            const Status st = F::platform_motion(m, opt, warm, vec(in[0]), vec(in[1]), vec(in[2]),
                                                                 seed, p, pd, pdd);
                            put(out[0], p);
                            put(out[1], pd);
                            put(out[2], pdd);
                            return st;
                          });
  }, "theta"_a, "thetad"_a, "thetadd"_a, "options"_a = py::dict(), "(p, pd, pdd) of joint states.");

  // --- joint side: the traits contract (core/joint_space.hpp)
  c.def("inverse_dynamics_joint", [](const R& r, py::object th, py::object thd, py::object thdd, py::dict o) {
    return joint_kernel<F>(r, "inverse_dynamics_joint",
                           std::array<Input, 3>{{{"theta", th}, {"thetad", thd}, {"thetadd", thdd}}},
                           std::array<Shape, 1>{kVec}, o,
                           [](auto traits, const auto& m, const auto& topt, const auto* const* in, auto* const* out) {
                             using T = decltype(traits);
                             typename T::JointVector tau;
                             const Status st = pj::inverse_dynamics_joint<T>(m, vec(in[0]), vec(in[1]), vec(in[2]), tau, topt);
                             put(out[0], tau);
                             return st;
                           });
  }, "theta"_a, "thetad"_a, "thetadd"_a, "options"_a = py::dict(), "Actuator efforts tau for joint states.");
  c.def("forward_dynamics", [](const R& r, py::object th, py::object thd, py::object tau, py::dict o) {
    return joint_kernel<F>(r, "forward_dynamics", std::array<Input, 3>{{{"theta", th}, {"thetad", thd}, {"tau", tau}}},
                           std::array<Shape, 1>{kVec}, o,
                           [](auto traits, const auto& m, const auto& topt, const auto* const* in, auto* const* out) {
                             using T = decltype(traits);
                             typename T::JointVector qdd;
                             const Status st = pj::forward_dynamics<T>(m, vec(in[0]), vec(in[1]), vec(in[2]), qdd, topt);
                             put(out[0], qdd);
                             return st;
                           });
  }, "theta"_a, "thetad"_a, "tau"_a, "options"_a = py::dict(), "Joint accelerations thetadd under efforts tau.");
  c.def("mass_matrix", [](const R& r, py::object th, py::dict o) {
    return joint_kernel<F>(r, "mass_matrix", std::array<Input, 1>{{{"theta", th}}}, std::array<Shape, 1>{kMat}, o,
                           [](auto traits, const auto& m, const auto& topt, const auto* const* in, auto* const* out) {
                             using T = decltype(traits);
                             pj::JointMatrix<T> M;
                             const Status st = pj::mass_matrix<T>(m, vec(in[0]), M, topt);
                             put(out[0], M);
                             return st;
                           });
  }, "theta"_a, "options"_a = py::dict(), "Joint-space mass matrix M(theta).");
  c.def("bias", [](const R& r, py::object th, py::object thd, py::dict o) {
    return joint_kernel<F>(r, "bias", std::array<Input, 2>{{{"theta", th}, {"thetad", thd}}},
                           std::array<Shape, 1>{kVec}, o,
                           [](auto traits, const auto& m, const auto& topt, const auto* const* in, auto* const* out) {
                             using T = decltype(traits);
                             typename T::JointVector h;
                             const Status st = pj::bias<T>(m, vec(in[0]), vec(in[1]), h, topt);
                             put(out[0], h);
                             return st;
                           });
  }, "theta"_a, "thetad"_a, "options"_a = py::dict(), "h(theta, thetad) = tau - M thetadd.");
  c.def("gravity_torques", [](const R& r, py::object th, py::dict o) {
    return joint_kernel<F>(r, "gravity_torques", std::array<Input, 1>{{{"theta", th}}}, std::array<Shape, 1>{kVec}, o,
                           [](auto traits, const auto& m, const auto& topt, const auto* const* in, auto* const* out) {
                             using T = decltype(traits);
                             typename T::JointVector g;
                             const Status st = pj::gravity_torques<T>(m, vec(in[0]), g, topt);
                             put(out[0], g);
                             return st;
                           });
  }, "theta"_a, "options"_a = py::dict(), "Efforts holding the robot at rest at theta.");
  c.def("energies_joint", [](const R& r, py::object th, py::object thd, py::dict o) {
    return joint_kernel<F>(r, "energies_joint", std::array<Input, 2>{{{"theta", th}, {"thetad", thd}}},
                           std::array<Shape, 2>{kScalar, kScalar}, o,
                           [](auto traits, const auto& m, const auto& topt, const auto* const* in, auto* const* out) {
                             using T = decltype(traits);
                             using S = typename T::Scalar;
                             typename T::Configuration cfg;
                             const typename T::JointVector q = vec(in[0]), qd = vec(in[1]);
                             const Status st = pj::configure_checked<T>(m, q, cfg, topt);
                             out[0][0] = pj::ok(st) ? T::kinetic_energy(m, cfg, qd, topt) : S(0);
                             out[1][0] = pj::ok(st) ? T::potential_energy(m, cfg, topt) : S(0);
                             return st;
                           });
  }, "theta"_a, "thetad"_a, "options"_a = py::dict(), "(T, V): kinetic and potential energy [J] of joint states.");
  (void)none_opts;
}

}  // namespace pardyn_py
