#pragma once
// Lagrange's equations of the first kind on the redundant coordinates (p, theta) with the
// closure constraints Gamma_i = |P_i - E_i|^2 - l^2 = 0 (Brinker Sec. IV.C, Eqs. 58-89;
// docs/delta.md, "Lagrange"). With E(q) = d/dt dT/dqdot - dT/dq + dU/dq:
//   p rows:     E_p = sum_i lambda_i dGamma_i/dp = sum_i 2 lambda_i n_i     (solve for lambda)
//   theta rows: tau_i = E_theta_i - lambda_i dGamma_i/dtheta_i = E_theta_i + 2 lambda_i d_i
#include "pardyn/delta/forearm_model.hpp"
#include "pardyn/delta/kinematics.hpp"

namespace pardyn {
namespace delta {
namespace detail {

// The mass coefficients of E(q), once per call.
template <class S>
struct LagrangeCoefficients {
  S cEP;                // m2 times the forearm's kinetic-energy coefficient of vE.vP
  S leg_inertia;        // J + m2 cEE L^2: the arm's inertia and the forearm's share at the elbow
  S platform_inertia;   // dT/dp of platform and forearms: mP + 3 m2 cPP (times pdd)
  S platform_weight;    // mass lifted with p: mP + 3 s m2
  S leg_weight;         // lifted with the elbow: m1 c1 / L + mE + (1 - s) m2

  LagrangeCoefficients(const DeltaModel<S>& m, const ForearmModel<S>& f) noexcept {
    const auto& q = m.params();
    cEP = q.m2 * f.cEP();
    leg_inertia = m.arm_inertia() + q.m2 * f.cEE() * q.L * q.L;
    platform_inertia = q.mP + S(3) * q.m2 * f.cPP();
    platform_weight = q.mP + S(3) * q.m2 * f.s;
    leg_weight = m.arm_gravity_lever() + q.m2 * (S(1) - f.s);
  }
};

// Leg i's share: adds cEP a_E to E_p and returns E_theta_i = J thetadd - weight g.t (arm)
// + t.(cEE a_E + cEP pdd) (forearm), where t.a_E = L^2 thetadd since t is normal to E - A.
// `elbow_load` = cEP pdd - weight g is the same for every leg.
template <class S>
PARDYN_INLINE S lagrange_leg(const LagrangeCoefficients<S>& c, const LegPose<S>& leg, const Vec3<S>& elbow_acc,
                             const S& thetadd, const Vec3<S>& elbow_load, Vec3<S>& Ep) noexcept {
  Ep += c.cEP * elbow_acc;
  return c.leg_inertia * thetadd + leg.tangent.dot(elbow_load);
}

}  // namespace detail

// Torques of a factorized pose from the joint rates and accelerations and the platform's
// acceleration (the elbows' accelerations follow).
template <class S>
void lagrange(const DeltaModel<S>& m, const DeltaPose<S>& pose, const In3<S>& thetad, const In3<S>& thetadd,
              const In3<S>& pdd, const ForearmModel<S>& f, Vec3<S>& tau, Vec3<S>* multipliers = nullptr) noexcept {
  const detail::LagrangeCoefficients<S> c(m, f);
  Vec3<S> Ep = c.platform_inertia * pdd - c.platform_weight * m.gravity();
  const Vec3<S> elbow_load = c.cEP * pdd - c.leg_weight * m.gravity();
  Vec3<S> Eth;
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    Eth(i) = detail::lagrange_leg(c, leg, elbow_acceleration(leg, thetad(i), thetadd(i)), thetadd(i), elbow_load, Ep);
  }
  const Vec3<S> two_lambda = pose.rods_inv * Ep;  // N (2 lambda) = E_p
  for (int i = 0; i < 3; ++i) tau(i) = Eth(i) + two_lambda(i) * pose.legs[i].lever;
  if (multipliers) *multipliers = two_lambda / S(2);
}

template <class S>
void lagrange(const DeltaModel<S>& m, const DeltaMotion<S>& mo, const ForearmModel<S>& f, Vec3<S>& tau,
              Vec3<S>* multipliers = nullptr) noexcept {
  lagrange(m, mo.pose, mo.thetad, mo.thetadd, mo.pdd, f, tau, multipliers);
}

// The torques at rest: lagrange() at zero rates and accelerations, where the elbow
// accelerations and every inertia term vanish: E_p = -(platform weight) g, E_theta_i =
// -(leg weight) t_i . g, tau_i = E_theta_i + d_i (N^-1 E_p)_i. The same for every method (the
// formulations agree) and forearm model (f.s splits the forearm's weight).
template <class S>
void lagrange_gravity(const DeltaModel<S>& m, const DeltaPose<S>& pose, const ForearmModel<S>& f, Vec3<S>& tau) noexcept {
  const detail::LagrangeCoefficients<S> c(m, f);  // only the two weights are read
  const Vec3<S> two_lambda = pose.rods_inv * (-c.platform_weight * m.gravity());
  for (int i = 0; i < 3; ++i)
    tau(i) = two_lambda(i) * pose.legs[i].lever - c.leg_weight * pose.legs[i].tangent.dot(m.gravity());
}

// The torque's terms along a joint path q(s) (timing/coefficients.hpp): a = M(q) q' and
// b = M(q) q'' + C(q, q') q', i.e. lagrange() at (thetad, thetadd) = (0, q') and (q', q'')
// without the weights, in one pass over the legs. At (0, q') the platform's acceleration is
// J q' = p' itself (the closure bias vanishes with the rates) and the elbows' are t_i q'_i.
// Two efforts calls minus g(q) cost the Delta's gate plan 17 % of its time (docs/performance.md).
template <class S>
void lagrange_path_terms(const DeltaModel<S>& m, const DeltaPose<S>& pose, const In3<S>& dq, const In3<S>& ddq,
                         const ForearmModel<S>& f, Vec3<S>& a, Vec3<S>& b) noexcept {
  const detail::LagrangeCoefficients<S> c(m, f);
  Vec3<S> pd;
  platform_velocity(pose, dq, pd);  // p' = J q'
  Vec3<S> pdd;
  platform_acceleration(pose, pd, dq, ddq, pdd);  // p'' = J q'' + the closure's velocity products
  Vec3<S> Ep_a = c.platform_inertia * pd, Ep_b = c.platform_inertia * pdd;
  const Vec3<S> load_a = c.cEP * pd, load_b = c.cEP * pdd;
  Vec3<S> Eth_a, Eth_b;
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    Eth_a(i) = detail::lagrange_leg(c, leg, Vec3<S>(leg.tangent * dq(i)), dq(i), load_a, Ep_a);
    Eth_b(i) = detail::lagrange_leg(c, leg, elbow_acceleration(leg, dq(i), ddq(i)), ddq(i), load_b, Ep_b);
  }
  const Vec3<S> two_lambda_a = pose.rods_inv * Ep_a, two_lambda_b = pose.rods_inv * Ep_b;
  for (int i = 0; i < 3; ++i) {
    a(i) = Eth_a(i) + two_lambda_a(i) * pose.legs[i].lever;
    b(i) = Eth_b(i) + two_lambda_b(i) * pose.legs[i].lever;
  }
}

// The same torques from a platform state (p, pd, pdd) straight from the legs' closed form,
// without the inverse of N or the full DeltaMotion: the inverse-dynamics path of a servo loop.
// Two passes over the legs: positions and every check, then the rates (docs/performance.md:
// one pass needs fewer instructions but runs slower).
// Statuses and their order are those of motion_from_platform + lagrange; N (2 lambda) = E_p
// is solved by Cramer's rule, 2 lambda_i = E_p . (n_j x n_k) / det N.
template <class S>
Status lagrange_from_platform(const DeltaModel<S>& m, const In3<S>& p, const In3<S>& pd, const In3<S>& pdd,
                              const ForearmModel<S>& f, const Tolerances<S>& tol, Vec3<S>& tau) noexcept {
  tau.setZero();
  if (!finite_state(p, pd, pdd)) return Status::NonFiniteInput;
  LegPose<S> legs[3];
  for (int i = 0; i < 3; ++i)
    if (!detail::solve_leg(m, i, p, legs[i])) return Status::Unreachable;
  if (!detail::legs_finite(legs)) return Status::NonFiniteInput;
  // The parallel measure |det N| / l^3 (every column has the forearm's length) and the
  // serial measure min_i |d_i| / (l L), tested as factorize() tests them.
  const Vec3<S> c0 = legs[1].rod.cross(legs[2].rod), c1 = legs[2].rod.cross(legs[0].rod),
                c2 = legs[0].rod.cross(legs[1].rod);
  const S det = legs[0].rod.dot(c0);
  const auto& q = m.params();
  const S abs_det = pardyn::detail::abs_value(det);
  if (!(abs_det >= tol.min_parallel * (q.l * q.l * q.l)) || !(abs_det > S(0))) return Status::Singular;
  const S min_lever = tol.min_serial * (q.l * q.L);
  for (const LegPose<S>& leg : legs) {
    const S d = pardyn::detail::abs_value(leg.lever);
    if (!(d >= min_lever) || !(d > S(0))) return Status::Singular;
  }
  const S inv_det = S(1) / det;
  if (!pardyn::detail::is_finite(inv_det)) return Status::Singular;  // tiny columns: 1/det overflows

  const detail::LagrangeCoefficients<S> c(m, f);
  Vec3<S> Ep = c.platform_inertia * pdd - c.platform_weight * m.gravity();
  const Vec3<S> elbow_load = c.cEP * pdd - c.leg_weight * m.gravity();
  S Eth[3];
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = legs[i];
    const S inv_d = S(1) / leg.lever;
    const S thetad = leg.rod.dot(pd) * inv_d;
    const S thetadd = (leg.rod.dot(pdd) - closure_bias(leg, pd, thetad)) * inv_d;
    Eth[i] = detail::lagrange_leg(c, leg, elbow_acceleration(leg, thetad, thetadd), thetadd, elbow_load, Ep);
  }
  tau = Vec3<S>(Eth[0] + Ep.dot(c0) * inv_det * legs[0].lever, Eth[1] + Ep.dot(c1) * inv_det * legs[1].lever,
                Eth[2] + Ep.dot(c2) * inv_det * legs[2].lever);
  if (pardyn::detail::all_finite(tau)) return Status::Ok;
  tau.setZero();
  return Status::NonFiniteInput;
}

}  // namespace delta
}  // namespace pardyn
