#pragma once
// Discrete-time transition Jacobians of one integrator step (sim/integrators.hpp) of the
// joint-space dynamics qdd = f(q, qd, tau) = M^-1 (tau - h) with tau held over the step:
// x = (q, qd), u = tau, A = dx_{k+1}/dx_k (2n x 2n), B = dx_{k+1}/du_k (2n x n). Exact: the
// chain rule through the step with the derivatives of core/derivatives.hpp at each stage
// (docs/derivatives.md, "Transition Jacobians"). The family's derivative header
// (delta/, rps3/ or carpal/derivatives.hpp) must be included for its ScalarRebind.
#include "pardyn/core/derivatives.hpp"
#include "pardyn/sim/integrators.hpp"

namespace pardyn {
namespace sim {

template <class Traits>
using StateMatrix = Eigen::Matrix<typename Traits::Scalar, 2 * Traits::kDof, 2 * Traits::kDof>;
template <class Traits>
using InputMatrix = Eigen::Matrix<typename Traits::Scalar, 2 * Traits::kDof, Traits::kDof>;

namespace detail {

// One stage: the rate k = (qd, f(q, qd, u)) at z = (q, qd) and its Jacobians
// dk/dz = [[0, I], [f_q, f_qd]] and dk/du = [[0], [f_u]].
template <class Traits>
struct Stage {
  using S = typename Traits::Scalar;
  static constexpr int n = Traits::kDof;
  Eigen::Matrix<S, 2 * n, 1> k;
  StateMatrix<Traits> G;
  InputMatrix<Traits> Gu;

  template <class Source>  // the model or a DerivativeWorkspace<Traits>
  Status evaluate(const Source& model, const Eigen::Matrix<S, 2 * n, 1>& z,
                  const JointVectorOf<Traits>& u, const typename Traits::Options& opt) noexcept {
    JointMatrix<Traits> fq, fqd, fu;
    JointVectorOf<Traits> qdd;
    const JointVectorOf<Traits> q = z.template head<n>(), qd = z.template tail<n>();
    const Status st = pardyn::forward_dynamics_derivatives<Traits>(model, q, qd, u, fq, fqd, fu, opt, &qdd);
    if (!ok(st)) return st;
    // Halves by fixed-size blocks, not `k << qd, qdd`: the comma initializer assigns through
    // dynamic-size blocks, whose 4-wide packet path GCC 12 -O3 flags as reading past a float
    // 3-vector (-Warray-bounds, a false positive that -Werror turns into a build failure).
    k.template head<n>() = qd;
    k.template tail<n>() = qdd;
    G.setZero();
    G.template topRightCorner<n, n>().setIdentity();
    G.template bottomLeftCorner<n, n>() = fq;
    G.template bottomRightCorner<n, n>() = fqd;
    Gu.setZero();
    Gu.template bottomRows<n>() = fu;
    return Status::Ok;
  }
};

template <class Traits, class Source>
Status transition_jacobians_from(const Source& model, const JointVectorOf<Traits>& q, const JointVectorOf<Traits>& qd,
                                 const JointVectorOf<Traits>& tau, const typename Traits::Scalar& dt,
                                 Integrator integrator, StateMatrix<Traits>& A, InputMatrix<Traits>& B,
                                 const typename Traits::Options& opt, JointVectorOf<Traits>* q_next,
                                 JointVectorOf<Traits>* qd_next) noexcept {
  using S = typename Traits::Scalar;
  constexpr int n = Traits::kDof;
  using Z = Eigen::Matrix<S, 2 * n, 1>;
  Z x, next;
  x.template head<n>() = q;  // fixed-size halves (see Stage::evaluate)
  x.template tail<n>() = qd;
  Status st = dt > S(0) && pardyn::detail::is_finite(dt) ? Status::Ok : Status::InvalidParameters;
  if (ok(st) && integrator != Integrator::SemiImplicitEuler && integrator != Integrator::RK4)
    st = Status::InvalidParameters;
  Stage<Traits> s1, s2, s3, s4;
  if (ok(st)) st = s1.evaluate(model, x, tau, opt);
  if (ok(st) && integrator == Integrator::SemiImplicitEuler) {
    // qd' = qd + dt f, q' = q + dt qd': rows of qd' first, then q' = [I 0] x + dt qd'.
    const auto F = s1.G.template bottomRows<n>();  // [f_q f_qd]
    A.template bottomRows<n>() = dt * F;
    A.template bottomRightCorner<n, n>().diagonal().array() += S(1);
    A.template topRows<n>() = dt * A.template bottomRows<n>();
    A.template topLeftCorner<n, n>().diagonal().array() += S(1);
    B.template bottomRows<n>() = dt * s1.Gu.template bottomRows<n>();
    B.template topRows<n>() = dt * B.template bottomRows<n>();
    next.template tail<n>() = qd + dt * s1.k.template tail<n>();
    next.template head<n>() = q + dt * next.template tail<n>();
  } else if (ok(st)) {
    // k_i = F(z_i), z_1 = x, z_2 = x + h/2 k_1, z_3 = x + h/2 k_2, z_4 = x + h k_3; with
    // K_i = dk_i/dx = G_i (I + c_i K_{i-1}) and Ku_i = G_i c_i Ku_{i-1} + Gu_i.
    const S half = dt / S(2);
    const StateMatrix<Traits> I = StateMatrix<Traits>::Identity();
    const StateMatrix<Traits> K1 = s1.G;
    const InputMatrix<Traits> U1 = s1.Gu;
    st = s2.evaluate(model, x + half * s1.k, tau, opt);
    StateMatrix<Traits> K2, K3, K4;
    InputMatrix<Traits> U2, U3, U4;
    if (ok(st)) {
      K2 = s2.G * (I + half * K1);
      U2 = s2.G * (half * U1) + s2.Gu;
      st = s3.evaluate(model, x + half * s2.k, tau, opt);
    }
    if (ok(st)) {
      K3 = s3.G * (I + half * K2);
      U3 = s3.G * (half * U2) + s3.Gu;
      st = s4.evaluate(model, x + dt * s3.k, tau, opt);
    }
    if (ok(st)) {
      K4 = s4.G * (I + dt * K3);
      U4 = s4.G * (dt * U3) + s4.Gu;
      const S w = dt / S(6);
      A = I + w * (K1 + S(2) * K2 + S(2) * K3 + K4);
      B = w * (U1 + S(2) * U2 + S(2) * U3 + U4);
      next = x + w * (s1.k + S(2) * s2.k + S(2) * s3.k + s4.k);
    }
  }
  if (ok(st) && !pardyn::detail::finite_all(A, B, next)) st = Status::NonFiniteInput;
  if (!ok(st)) {
    A.setZero();
    B.setZero();
    next.setZero();
  }
  if (q_next) *q_next = next.template head<n>();
  if (qd_next) *qd_next = next.template tail<n>();
  return st;
}

}  // namespace detail

// A and B of one step of `integrator` from (q, qd) under tau, step dt > 0; q_next and qd_next
// (optional) receive the step's result, equal to integrate_step's with the same rates.
template <class Traits>
Status transition_jacobians(const typename Traits::Model& model, const JointVectorOf<Traits>& q,
                            const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& tau,
                            const typename Traits::Scalar& dt, Integrator integrator, StateMatrix<Traits>& A,
                            InputMatrix<Traits>& B, const typename Traits::Options& opt = {},
                            JointVectorOf<Traits>* q_next = nullptr,
                            JointVectorOf<Traits>* qd_next = nullptr) noexcept {
  return detail::transition_jacobians_from<Traits>(model, q, qd, tau, dt, integrator, A, B, opt, q_next, qd_next);
}
// The same with the model cast to the dual scalar once, in `ws` (core/derivatives.hpp): an
// RK4 step evaluates four stages.
template <class Traits>
Status transition_jacobians(const DerivativeWorkspace<Traits>& ws, const JointVectorOf<Traits>& q,
                            const JointVectorOf<Traits>& qd, const JointVectorOf<Traits>& tau,
                            const typename Traits::Scalar& dt, Integrator integrator, StateMatrix<Traits>& A,
                            InputMatrix<Traits>& B, const typename Traits::Options& opt = {},
                            JointVectorOf<Traits>* q_next = nullptr,
                            JointVectorOf<Traits>* qd_next = nullptr) noexcept {
  return detail::transition_jacobians_from<Traits>(ws, q, qd, tau, dt, integrator, A, B, opt, q_next, qd_next);
}

}  // namespace sim
}  // namespace pardyn
