#pragma once
// The derivative kernels of issue 16 (core/derivatives.hpp, the families' derivatives.hpp,
// sim/transition.hpp) as named, uniform callables, each next to the kernel it differentiates,
// per family, on the families' state rings (bench/delta_, rps3_ and carpal_kernels.hpp):
//   Delta: brinker2015, Lagrange, complete forearm;
//   3-RPS: revolute scheme, forward kinematics seeded one 1 kHz cycle earlier, virtual work;
//   Carpal Wrist: the full model (legs, nodes, rotors), virtual work.
// Shared by derivatives_bench (Google Benchmark) and derivatives_instructions (callgrind);
// docs/performance.md, "Derivatives and closed-form joint-space terms".
#include <pardyn/carpal/derivatives.hpp>
#include <pardyn/delta/derivatives.hpp>
#include <pardyn/rps3/derivatives.hpp>
#include <pardyn/sim/transition.hpp>

#include "carpal_kernels.hpp"
#include "delta_kernels.hpp"
#include "rps3_kernels.hpp"

namespace pardyn_bench_derivatives {

using pardyn::Mat3;
using pardyn::Vec3;

template <class S>
struct DerivativeStates {
  static constexpr int kCount = 256;
  pardyn_bench::DeltaStates<S> delta;
  pardyn_bench_rps3::RPS3States<S> rps3;
  pardyn_bench_carpal::CarpalStates<S> carpal;
  // The models cast to the dual scalars once (core/derivatives.hpp), for the *_ws kernels.
  pardyn::DerivativeWorkspace<pardyn::delta::DeltaTraits<S>> delta_ws;
  pardyn::DerivativeWorkspace<pardyn::rps3::RevoluteTraits<S>> rps3_ws;
  pardyn::DerivativeWorkspace<pardyn::carpal::CarpalTraits<S>> carpal_ws;

  DerivativeStates() {
    (void)decltype(delta_ws)::create(delta.model, delta_ws);
    (void)decltype(rps3_ws)::create(rps3.model, rps3_ws);
    (void)decltype(carpal_ws)::create(carpal.full, carpal_ws);
  }
};

// A family as the joint-space kernels see it: traits, model, the k-th joint state, options.
template <class S>
struct DeltaFamily {
  using Traits = pardyn::delta::DeltaTraits<S>;
  static const pardyn::delta::DeltaModel<S>& model(const DerivativeStates<S>& s) { return s.delta.model; }
  static const Vec3<S>& q(const DerivativeStates<S>& s, int k) { return s.delta.th[k]; }
  static const Vec3<S>& qd(const DerivativeStates<S>& s, int k) { return s.delta.thd[k]; }
  static const Vec3<S>& qdd(const DerivativeStates<S>& s, int k) { return s.delta.thdd[k]; }
  static const pardyn::DerivativeWorkspace<Traits>& workspace(const DerivativeStates<S>& s) { return s.delta_ws; }
  static typename Traits::Options options(const DerivativeStates<S>&, int) { return {}; }
};
template <class S>
struct RPS3Family {
  using Traits = pardyn::rps3::RevoluteTraits<S>;
  static const pardyn::rps3::RPS3Model<S>& model(const DerivativeStates<S>& s) { return s.rps3.model; }
  static const Vec3<S>& q(const DerivativeStates<S>& s, int k) { return s.rps3.phi[k]; }
  static const Vec3<S>& qd(const DerivativeStates<S>& s, int k) { return s.rps3.phid[k]; }
  static const Vec3<S>& qdd(const DerivativeStates<S>& s, int k) { return s.rps3.phidd[k]; }
  static const pardyn::DerivativeWorkspace<Traits>& workspace(const DerivativeStates<S>& s) { return s.rps3_ws; }
  static typename Traits::Options options(const DerivativeStates<S>& s, int k) { return s.rps3.seeded(k); }
};
template <class S>
struct CarpalFamily {
  using Traits = pardyn::carpal::CarpalTraits<S>;
  static const pardyn::carpal::CarpalModel<S>& model(const DerivativeStates<S>& s) { return s.carpal.full; }
  static const Vec3<S>& q(const DerivativeStates<S>& s, int k) { return s.carpal.th[k]; }
  static const Vec3<S>& qd(const DerivativeStates<S>& s, int k) { return s.carpal.thd[k]; }
  static const Vec3<S>& qdd(const DerivativeStates<S>& s, int k) { return s.carpal.thdd[k]; }
  static const pardyn::DerivativeWorkspace<Traits>& workspace(const DerivativeStates<S>& s) { return s.carpal_ws; }
  static typename Traits::Options options(const DerivativeStates<S>&, int) { return {}; }
};

template <class S>
struct Kernel {
  const char* name;
  S (*run)(const DerivativeStates<S>&, int);
};

// ---- the joint-space kernels and their derivatives, generic over the family -------------
// (the ring's qdd doubles as the torque of the forward dynamics: any finite torque will do)

template <class F, class S>
S id_joint(const DerivativeStates<S>& s, int k) {
  Vec3<S> tau;
  pardyn::inverse_dynamics_joint<typename F::Traits>(F::model(s), F::q(s, k), F::qd(s, k), F::qdd(s, k), tau,
                                                     F::options(s, k));
  return tau(0) + tau(2);
}
template <class F, class S>
S id_joint_derivatives(const DerivativeStates<S>& s, int k) {
  Mat3<S> a, b, c;
  pardyn::inverse_dynamics_joint_derivatives<typename F::Traits>(F::model(s), F::q(s, k), F::qd(s, k), F::qdd(s, k),
                                                                 a, b, c, F::options(s, k));
  return a(0, 1) + b(2, 0) + c(1, 1);
}
template <class F, class S>
S fd(const DerivativeStates<S>& s, int k) {
  Vec3<S> qdd;
  pardyn::forward_dynamics<typename F::Traits>(F::model(s), F::q(s, k), F::qd(s, k), F::qdd(s, k), qdd,
                                               F::options(s, k));
  return qdd(0) + qdd(2);
}
template <class F, class S>
S fd_derivatives(const DerivativeStates<S>& s, int k) {
  Mat3<S> a, b, c;
  pardyn::forward_dynamics_derivatives<typename F::Traits>(F::model(s), F::q(s, k), F::qd(s, k), F::qdd(s, k), a, b,
                                                           c, F::options(s, k));
  return a(0, 1) + b(2, 0) + c(1, 1);
}
template <class F, class S>
S mass(const DerivativeStates<S>& s, int k) {
  Mat3<S> M;
  pardyn::mass_matrix<typename F::Traits>(F::model(s), F::q(s, k), M, F::options(s, k));
  return M(0, 1) + M(2, 2);
}
template <class F, class S>
S mass_by_columns(const DerivativeStates<S>& s, int k) {
  Mat3<S> M;
  pardyn::mass_matrix_by_columns<typename F::Traits>(F::model(s), F::q(s, k), M, F::options(s, k));
  return M(0, 1) + M(2, 2);
}
template <class F, class S>
S mass_derivatives(const DerivativeStates<S>& s, int k) {
  Mat3<S> dM[3];
  pardyn::mass_matrix_derivatives<typename F::Traits>(F::model(s), F::q(s, k), dM, F::options(s, k));
  return dM[0](0, 1) + dM[2](2, 2);
}
template <class F, class S>
S coriolis(const DerivativeStates<S>& s, int k) {
  Mat3<S> C;
  pardyn::coriolis_matrix<typename F::Traits>(F::model(s), F::q(s, k), F::qd(s, k), C, F::options(s, k));
  return C(0, 1) + C(2, 0);
}
// The same with the family's DerivativeWorkspace in place of the model (no per-call cast).
template <class F, class S>
S id_joint_derivatives_ws(const DerivativeStates<S>& s, int k) {
  Mat3<S> a, b, c;
  pardyn::inverse_dynamics_joint_derivatives<typename F::Traits>(F::workspace(s), F::q(s, k), F::qd(s, k),
                                                                 F::qdd(s, k), a, b, c, F::options(s, k));
  return a(0, 1) + b(2, 0) + c(1, 1);
}
// The Delta's efforts Jacobians at a configured pose (configure included in both): the closed
// form the kernels use (DeltaTraits::efforts_jacobians) and the DualVec<S, 6> pass on the
// lifted pose it replaced (the fallback, the tests' oracle); "delta/configure" alone.
template <class S>
S delta_configure(const DerivativeStates<S>& s, int k) {
  using T = pardyn::delta::DeltaTraits<S>;
  typename T::Configuration cfg;
  pardyn::configure_checked<T>(s.delta.model, s.delta.th[k], cfg, typename T::Options{});
  return cfg.p(0) + cfg.rods_inv(1, 2);
}
template <class S, bool Dual>
S delta_efforts_jacobians(const DerivativeStates<S>& s, int k) {
  using T = pardyn::delta::DeltaTraits<S>;
  const typename T::Options opt{};
  typename T::Configuration cfg;
  Mat3<S> a, b;
  pardyn::configure_checked<T>(s.delta.model, s.delta.th[k], cfg, opt);
  if constexpr (Dual)
    pardyn::detail::efforts_jacobians<T>(s.delta_ws.rates(), s.delta.th[k], s.delta.thd[k], s.delta.thdd[k], opt, a,
                                         b, &cfg);
  else
    T::efforts_jacobians(s.delta.model, cfg, s.delta.thd[k], s.delta.thdd[k], opt, a, b);
  return a(0, 1) + b(2, 0);
}
template <class F, class S>
S fd_derivatives_ws(const DerivativeStates<S>& s, int k) {
  Mat3<S> a, b, c;
  pardyn::forward_dynamics_derivatives<typename F::Traits>(F::workspace(s), F::q(s, k), F::qd(s, k), F::qdd(s, k), a,
                                                           b, c, F::options(s, k));
  return a(0, 1) + b(2, 0) + c(1, 1);
}
template <class F, class S>
S coriolis_ws(const DerivativeStates<S>& s, int k) {
  Mat3<S> C;
  pardyn::coriolis_matrix<typename F::Traits>(F::workspace(s), F::q(s, k), F::qd(s, k), C, F::options(s, k));
  return C(0, 1) + C(2, 0);
}
template <class F, class S, pardyn::sim::Integrator I>
S transition_ws(const DerivativeStates<S>& s, int k) {
  pardyn::sim::StateMatrix<typename F::Traits> A;
  pardyn::sim::InputMatrix<typename F::Traits> B;
  pardyn::sim::transition_jacobians<typename F::Traits>(F::workspace(s), F::q(s, k), F::qd(s, k), F::qdd(s, k),
                                                        S(1e-3), I, A, B, F::options(s, k));
  return A(0, 3) + A(5, 1) + B(4, 2);
}

// One integrator step by forward dynamics alone (what the transition Jacobians differentiate):
// semi-implicit Euler is one forward_dynamics call, RK4 four.
template <class F, class S, pardyn::sim::Integrator I>
S step(const DerivativeStates<S>& s, int k) {
  using V = Vec3<S>;
  const S h = S(1e-3);
  const auto& m = F::model(s);
  const auto opt = F::options(s, k);
  const V& q = F::q(s, k);
  const V& qd = F::qd(s, k);
  const V& u = F::qdd(s, k);
  V a1, a2, a3, a4;
  pardyn::forward_dynamics<typename F::Traits>(m, q, qd, u, a1, opt);
  if (I == pardyn::sim::Integrator::SemiImplicitEuler) {
    const V qd1 = qd + h * a1;
    return (q + h * qd1)(0) + qd1(2);
  }
  const V q2 = q + h / 2 * qd, qd2 = qd + h / 2 * a1;
  pardyn::forward_dynamics<typename F::Traits>(m, q2, qd2, u, a2, opt);
  const V q3 = q + h / 2 * qd2, qd3 = qd + h / 2 * a2;
  pardyn::forward_dynamics<typename F::Traits>(m, q3, qd3, u, a3, opt);
  const V q4 = q + h * qd3, qd4 = qd + h * a3;
  pardyn::forward_dynamics<typename F::Traits>(m, q4, qd4, u, a4, opt);
  const V qn = q + h / 6 * (qd + 2 * qd2 + 2 * qd3 + qd4), qdn = qd + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
  return qn(0) + qdn(2);
}
template <class F, class S, pardyn::sim::Integrator I>
S transition(const DerivativeStates<S>& s, int k) {
  pardyn::sim::StateMatrix<typename F::Traits> A;
  pardyn::sim::InputMatrix<typename F::Traits> B;
  pardyn::sim::transition_jacobians<typename F::Traits>(F::model(s), F::q(s, k), F::qd(s, k), F::qdd(s, k), S(1e-3),
                                                        I, A, B, F::options(s, k));
  return A(0, 3) + A(5, 1) + B(4, 2);
}

// ---- task-space inverse dynamics and their derivatives, per family ----------------------

template <class S>
S delta_id(const DerivativeStates<S>& s, int k) {
  Vec3<S> tau;
  pardyn::delta::inverse_dynamics(s.delta.model, s.delta.p[k], s.delta.pd[k], s.delta.pdd[k], tau);
  return tau(0) + tau(2);
}
template <class S>
S delta_id_derivatives(const DerivativeStates<S>& s, int k) {
  Mat3<S> a, b, c;
  pardyn::delta::inverse_dynamics_derivatives(s.delta.model, s.delta.p[k], s.delta.pd[k], s.delta.pdd[k], a, b, c);
  return a(0, 1) + b(2, 0) + c(1, 1);
}
// The cast of the model to the dual scalars that a derivative call without a workspace pays.
template <class S, int N>
S delta_model_cast(const DerivativeStates<S>& s, int) {
  pardyn::delta::DeltaModel<pardyn::DualVec<S, N>> md;
  const pardyn::Status st = s.delta.model.cast(md);
  return S(static_cast<int>(st)) + pardyn::dual_value(md.arm_inertia()) + pardyn::dual_value(md.u(2)(0));
}
template <class S>
S rps3_id(const DerivativeStates<S>& s, int k) {
  Vec3<S> tau;
  pardyn::rps3::inverse_dynamics(s.rps3.model, pardyn::rps3::Actuation::Revolute, s.rps3.x[k], s.rps3.xd[k],
                                 s.rps3.xdd[k], tau);
  return tau(0) + tau(2);
}
template <class S>
S rps3_id_derivatives(const DerivativeStates<S>& s, int k) {
  Mat3<S> a, b, c;
  pardyn::rps3::inverse_dynamics_derivatives(s.rps3.model, pardyn::rps3::Actuation::Revolute, s.rps3.x[k],
                                             s.rps3.xd[k], s.rps3.xdd[k], a, b, c);
  return a(0, 1) + b(2, 0) + c(1, 1);
}
template <class S>
S carpal_id(const DerivativeStates<S>& s, int k) {
  Vec3<S> tau;
  pardyn::carpal::inverse_dynamics(s.carpal.full, s.carpal.x[k], s.carpal.xd[k], s.carpal.xdd[k], tau);
  return tau(0) + tau(2);
}
template <class S>
S carpal_id_derivatives(const DerivativeStates<S>& s, int k) {
  Mat3<S> a, b, c;
  pardyn::carpal::inverse_dynamics_derivatives(s.carpal.full, s.carpal.x[k], s.carpal.xd[k], s.carpal.xdd[k], a, b, c);
  return a(0, 1) + b(2, 0) + c(1, 1);
}

constexpr auto kEuler = pardyn::sim::Integrator::SemiImplicitEuler;
constexpr auto kRK4 = pardyn::sim::Integrator::RK4;

template <class S>
const Kernel<S>* kernels(int& count) {
  using D = DeltaFamily<S>;
  using R = RPS3Family<S>;
  using C = CarpalFamily<S>;
  static const Kernel<S> list[] = {
      {"delta/id", delta_id<S>},
      {"delta/id_derivatives", delta_id_derivatives<S>},
      {"delta/id_joint", id_joint<D, S>},
      {"delta/id_joint_derivatives", id_joint_derivatives<D, S>},
      {"delta/id_joint_derivatives_ws", id_joint_derivatives_ws<D, S>},
      {"delta/fd", fd<D, S>},
      {"delta/fd_derivatives", fd_derivatives<D, S>},
      {"delta/fd_derivatives_ws", fd_derivatives_ws<D, S>},
      {"delta/mass_matrix", mass<D, S>},
      {"delta/mass_matrix_by_columns", mass_by_columns<D, S>},
      {"delta/mass_matrix_derivatives", mass_derivatives<D, S>},
      {"delta/coriolis_matrix", coriolis<D, S>},
      {"delta/coriolis_matrix_ws", coriolis_ws<D, S>},
      {"delta/step_euler", step<D, S, kEuler>},
      {"delta/transition_euler", transition<D, S, kEuler>},
      {"delta/transition_euler_ws", transition_ws<D, S, kEuler>},
      {"delta/step_rk4", step<D, S, kRK4>},
      {"delta/transition_rk4", transition<D, S, kRK4>},
      {"delta/transition_rk4_ws", transition_ws<D, S, kRK4>},
      {"delta/configure", delta_configure<S>},
      {"delta/efforts_jacobians", delta_efforts_jacobians<S, false>},
      {"delta/efforts_jacobians_dual", delta_efforts_jacobians<S, true>},
      {"delta/model_cast_dual6", delta_model_cast<S, 6>},
      {"delta/model_cast_dual9", delta_model_cast<S, 9>},
      {"rps3/id", rps3_id<S>},
      {"rps3/id_derivatives", rps3_id_derivatives<S>},
      {"rps3/id_joint", id_joint<R, S>},
      {"rps3/id_joint_derivatives", id_joint_derivatives<R, S>},
      {"rps3/id_joint_derivatives_ws", id_joint_derivatives_ws<R, S>},
      {"rps3/fd", fd<R, S>},
      {"rps3/fd_derivatives", fd_derivatives<R, S>},
      {"rps3/fd_derivatives_ws", fd_derivatives_ws<R, S>},
      {"rps3/mass_matrix", mass<R, S>},
      {"rps3/mass_matrix_derivatives", mass_derivatives<R, S>},
      {"rps3/coriolis_matrix", coriolis<R, S>},
      {"rps3/coriolis_matrix_ws", coriolis_ws<R, S>},
      {"rps3/step_euler", step<R, S, kEuler>},
      {"rps3/transition_euler", transition<R, S, kEuler>},
      {"rps3/transition_euler_ws", transition_ws<R, S, kEuler>},
      {"rps3/step_rk4", step<R, S, kRK4>},
      {"rps3/transition_rk4", transition<R, S, kRK4>},
      {"rps3/transition_rk4_ws", transition_ws<R, S, kRK4>},
      {"carpal/id", carpal_id<S>},
      {"carpal/id_derivatives", carpal_id_derivatives<S>},
      {"carpal/id_joint", id_joint<C, S>},
      {"carpal/id_joint_derivatives", id_joint_derivatives<C, S>},
      {"carpal/id_joint_derivatives_ws", id_joint_derivatives_ws<C, S>},
      {"carpal/fd", fd<C, S>},
      {"carpal/fd_derivatives", fd_derivatives<C, S>},
      {"carpal/fd_derivatives_ws", fd_derivatives_ws<C, S>},
      {"carpal/mass_matrix", mass<C, S>},
      {"carpal/mass_matrix_derivatives", mass_derivatives<C, S>},
      {"carpal/coriolis_matrix", coriolis<C, S>},
      {"carpal/coriolis_matrix_ws", coriolis_ws<C, S>},
      {"carpal/step_euler", step<C, S, kEuler>},
      {"carpal/transition_euler", transition<C, S, kEuler>},
      {"carpal/transition_euler_ws", transition_ws<C, S, kEuler>},
      {"carpal/step_rk4", step<C, S, kRK4>},
      {"carpal/transition_rk4", transition<C, S, kRK4>},
      {"carpal/transition_rk4_ws", transition_ws<C, S, kRK4>},
  };
  count = static_cast<int>(sizeof(list) / sizeof(list[0]));
  return list;
}

}  // namespace pardyn_bench_derivatives
