#pragma once
// Exact first derivatives of the Delta's joint-space torques, d tau / d theta and
// d tau / d thetad at (theta, thetad, thetadd), in closed form: lagrange() (lagrange.hpp) and
// the rate kinematics it calls, differentiated step by step in the plain scalar
// (docs/derivatives.md, "The Delta's closed-form Jacobians"). Every method shares them (the
// formulations agree; mass_matrix, gravity and path_terms are Lagrange's too). The dual-number
// pass through the efforts (core/derivatives.hpp) stays the fallback and the test oracle.
//
// Leg i moves with theta_i only: d t_i = -(E_i - A_i) d theta_i, d(E_i - A_i) = t_i d theta_i,
// d n_i = dp - t_i d theta_i with dp = J d theta, d d_i = t_i . dn_i + n_i . dt_i. Each solve with
// N = [n_0 n_1 n_2] is differentiated implicitly, without d(N^-1):
//   N^T x = r   ->  dx = N^-T (dr - [x . dn_i]_i),
//   N y = e     ->  dy = N^-1 (de - sum_i dn_i y_i).
#include "pardyn/delta/forearm_model.hpp"
#include "pardyn/delta/kinematics.hpp"
#include "pardyn/delta/lagrange.hpp"

namespace pardyn {
namespace delta {

// Each derivative is split into its theta part (suffix A, d/dtheta) and its thetad part
// (suffix R, d/dthetad), 3 x 3 each; the pose moves with theta only, and leg i's vectors with
// theta_i only (one column).
template <class S>
void lagrange_jacobians(const DeltaModel<S>& m, const DeltaPose<S>& pose, const In3<S>& thetad,
                        const In3<S>& thetadd, const ForearmModel<S>& f, Mat3<S>& dtau_dtheta,
                        Mat3<S>& dtau_dthetad) noexcept {
  using Row = Eigen::Matrix<S, 1, 3>;
  const detail::LagrangeCoefficients<S> c(m, f);
  const Mat3<S>& X = pose.rods_inv;
  const Vec3<S> g = m.gravity();
  Mat3<S> J;  // dp/dtheta
  jacobian(pose, J);

  // The pose's derivatives: dn_i = J - t_i e_i^T, dd_i = t_i^T J - (|t_i|^2 + n_i . a_i) e_i^T with
  // a_i = E_i - A_i; dt_i = -a_i e_i^T, da_i = t_i e_i^T.
  Row dd[3];
  S na[3];  // n_i . a_i
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    na[i] = leg.rod.dot(leg.arm);
    dd[i] = leg.tangent.transpose() * J;
    dd[i](i) -= leg.tangent.squaredNorm() + na[i];
  }
  // x^T dn_i for every leg at once: row i of x^T J, less (x . t_i) in column i.
  const auto minus_x_dn = [&](const Vec3<S>& x, Mat3<S>& rows) noexcept {
    const Row xJ = x.transpose() * J;
    for (int i = 0; i < 3; ++i) {
      rows.row(i) -= xJ;
      rows(i, i) += x.dot(pose.legs[i].tangent);
    }
  };

  // pd from N^T pd = d o thetad (platform_velocity): dpd = N^-T (d(d o thetad) - [pd . dn_i]_i);
  // its thetad part is J.
  Vec3<S> rv;
  for (int i = 0; i < 3; ++i) rv(i) = pose.legs[i].lever * thetad(i);
  const Vec3<S> pd = X.transpose() * rv;
  Mat3<S> ev;
  for (int i = 0; i < 3; ++i) ev.row(i) = dd[i] * thetad(i);
  minus_x_dn(pd, ev);
  const Mat3<S> dpdA = X.transpose() * ev;

  // pdd from N^T pdd = d o thetadd + b, b_i = -(|w_i|^2 + thetad_i^2 n_i . a_i), w_i = pd - t_i
  // thetad_i (platform_acceleration, closure_bias).
  Vec3<S> ra;
  Mat3<S> eaA, eaR;
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    const S w2 = thetad(i) * thetad(i);
    const Vec3<S> w = pd - leg.tangent * thetad(i);
    ra(i) = leg.lever * thetadd(i) - (w.squaredNorm() + w2 * na[i]);
    // dw = dpd - dt_i thetad_i - t_i e_i^T (thetad part); d(n . a) = a^T J + (d_i - a . t) e_i^T.
    Row wdwA = w.transpose() * dpdA, wdwR = w.transpose() * J;
    wdwA(i) += w.dot(leg.arm) * thetad(i);
    wdwR(i) -= w.dot(leg.tangent);
    Row dna = leg.arm.transpose() * J;
    dna(i) += leg.lever - leg.arm.dot(leg.tangent);
    eaA.row(i) = dd[i] * thetadd(i) - (S(2) * wdwA + w2 * dna);
    eaR.row(i) = -S(2) * wdwR;
    eaR(i, i) -= S(2) * thetad(i) * na[i];
  }
  const Vec3<S> pdd = X.transpose() * ra;
  minus_x_dn(pdd, eaA);
  const Mat3<S> dpddA = X.transpose() * eaA, dpddR = X.transpose() * eaR;

  // E_p, the elbows' load and E_theta (lagrange, lagrange_leg); a_E_i = t_i thetadd_i - a_i thetad_i^2.
  Vec3<S> Ep = c.platform_inertia * pdd - c.platform_weight * g;
  Mat3<S> dEpA = c.platform_inertia * dpddA, dEpR = c.platform_inertia * dpddR;
  const Vec3<S> load = c.cEP * pdd - c.leg_weight * g;
  Mat3<S> dEthA, dEthR;
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    const S w2 = thetad(i) * thetad(i);
    Ep += c.cEP * (leg.tangent * thetadd(i) - leg.arm * w2);
    dEpA.col(i) -= c.cEP * (leg.arm * thetadd(i) + leg.tangent * w2);
    dEpR.col(i) -= (c.cEP * S(2) * thetad(i)) * leg.arm;
    dEthA.row(i) = c.cEP * (leg.tangent.transpose() * dpddA);
    dEthA(i, i) -= load.dot(leg.arm);
    dEthR.row(i) = c.cEP * (leg.tangent.transpose() * dpddR);
  }

  // N (2 lambda) = E_p: d(2 lambda) = N^-1 (dE_p - sum_i dn_i (2 lambda)_i); tau_i = E_theta_i +
  // (2 lambda)_i d_i.
  const Vec3<S> two_lambda = X * Ep;
  dEpA -= two_lambda.sum() * J;
  for (int i = 0; i < 3; ++i) dEpA.col(i) += two_lambda(i) * pose.legs[i].tangent;
  const Mat3<S> dlA = X * dEpA, dlR = X * dEpR;
  for (int i = 0; i < 3; ++i) {
    const S d = pose.legs[i].lever;
    dtau_dtheta.row(i) = dEthA.row(i) + dlA.row(i) * d + two_lambda(i) * dd[i];
    dtau_dthetad.row(i) = dEthR.row(i) + dlR.row(i) * d;
  }
}

}  // namespace delta
}  // namespace pardyn
