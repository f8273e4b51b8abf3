#pragma once
// Principle of virtual work on the redundant velocities qd = (sd, thd) (docs/carpal.md,
// "Virtual work"). Every body's required wrench W = (m (a_G - g), I alpha + w x I w) is
// projected on its partial velocities, giving generalized forces E_s and E_th; the closure
// G_s sd + diag(lever) thd = 0 then gives tau = E_th + J^T E_s (core/closed_chain.hpp,
// virtual_work_efforts). Needs the motion (accelerations), not the energies.
#include "pardyn/carpal/kinematics.hpp"
#include "pardyn/core/closed_chain.hpp"

namespace pardyn {
namespace carpal {

namespace detail {

template <class S>
Mat3<S> triad_inertia(const Vec3<S>& I, const Vec3<S>& a0, const Vec3<S>& a1, const Vec3<S>& a2) noexcept {
  return I(0) * a0 * a0.transpose() + I(1) * a1 * a1.transpose() + I(2) * a2 * a2.transpose();
}

}  // namespace detail

// Generalized forces of inertia and gravity on s (E_s) and on th (E_th).
template <class S>
void generalized_forces(const CarpalModel<S>& m, const CarpalMotion<S>& mo, Vec3<S>& E_s, Vec3<S>& E_th) noexcept {
  const CarpalParams<S>& q = m.params();
  const CarpalPose<S>& P = mo.pose;
  const Vec3<S>& N = P.normal;
  const Vec3<S>& g = m.gravity();
  const S h = P.height;
  // Partial velocities of the midplane with respect to sd_k.
  Vec3<S> Nk[3], wk[3];
  for (int k = 0; k < 3; ++k) {
    Nk[k] = P.dN_ds.col(k);
    wk[k] = S(2) * N.cross(Nk[k]);
  }
  // Tool (Eqs. 5.6-5.7 with the mirror-image frame).
  {
    const Vec3<S> rho = P.R * q.tool_com;
    const Vec3<S>& w = mo.omega;
    const Vec3<S> aG = mo.centre_acc + mo.omegad.cross(rho) + w.cross(w.cross(rho));
    const Mat3<S> I = P.R * q.tool_inertia * P.R.transpose();
    const Vec3<S> F = q.tool_mass * (aG - g);
    const Vec3<S> n = I * mo.omegad + w.cross(I * w);
    for (int k = 0; k < 3; ++k) {
      const Vec3<S> vk = S(2) * (P.dh_ds(k) * N + h * Nk[k]) + wk[k].cross(rho);
      E_s(k) = vk.dot(F) + wk[k].dot(n);
    }
  }
  E_th.setZero();
  if (!m.has_legs()) return;
  const LegInertia<S>& B = q.base_leg;
  const LegInertia<S>& D = q.distal_leg;
  const Mat3<S> Q = Mat3<S>::Identity() - S(2) * N * N.transpose();
  const Mat3<S> Qd = -S(2) * (mo.Nd * N.transpose() + N * mo.Nd.transpose());
  const Mat3<S> Qdd = -S(2) * (mo.Ndd * N.transpose() + S(2) * mo.Nd * mo.Nd.transpose() + N * mo.Ndd.transpose());
  const Vec3<S>& ca = mo.centre_acc;  // acceleration of the mirror's translation 2 h N
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = P.legs[i];
    const S td = mo.thetad(i), tdd = mo.thetadd(i);
    const Vec3<S>& u = m.u(i);
    const Vec3<S> along = leg.arm / q.l;
    const Vec3<S> third = along.cross(u);
    const Vec3<S> node_acc = leg.tangent * tdd - leg.arm * (td * td);
    // Base leg about the fixed axis u_i, with the rotor.
    {
      const S k = B.com / q.l;
      const Vec3<S> F = B.mass * (k * node_acc - g);
      const Mat3<S> I = detail::triad_inertia(B.inertia, along, u, third);
      const Vec3<S> w = u * td;
      const Vec3<S> n = I * (u * tdd) + w.cross(I * w);
      E_th(i) += k * leg.tangent.dot(F) + u.dot(n) + q.rotor_inertia * tdd;
    }
    // Midplane bearing.
    E_th(i) += leg.tangent.dot(q.node_mass * (node_acc - g));
    // Distal leg: r' = Q r + 2 h N for the base-side point r at D.com along the leg.
    {
      const S k = D.com / q.l;
      const Vec3<S> r = m.joint(i) + along * D.com;
      const Vec3<S> rd = leg.tangent * (k * td);
      const Vec3<S> rdd = node_acc * k;
      const Vec3<S> a = Qdd * r + S(2) * (Qd * rd) + Q * rdd + ca;
      const Vec3<S> Qu = Q * u;
      const Vec3<S> w = mo.omega - Qu * td;
      const Vec3<S> alpha = mo.omegad - (Qd * u) * td - Qu * tdd;
      const Mat3<S> I = detail::triad_inertia<S>(D.inertia, Q * along, Qu, Q * third);
      const Vec3<S> F = D.mass * (a - g);
      const Vec3<S> n = I * alpha + w.cross(I * w);
      for (int kk = 0; kk < 3; ++kk) {
        const Vec3<S> vk = -S(2) * (Nk[kk] * N.dot(r) + N * Nk[kk].dot(r)) +
                           S(2) * (P.dh_ds(kk) * N + h * Nk[kk]);
        E_s(kk) += vk.dot(F) + wk[kk].dot(n);
      }
      E_th(i) += (Q * leg.tangent * k).dot(F) - Qu.dot(n);
    }
  }
}

template <class S>
Status virtual_work(const CarpalModel<S>& m, const CarpalMotion<S>& mo, Vec3<S>& tau) noexcept {
  Vec3<S> E_s, E_th;
  generalized_forces(m, mo, E_s, E_th);
  return virtual_work_efforts<S, 3, 3>(mo.pose.J, E_s, E_th, tau);
}

}  // namespace carpal
}  // namespace pardyn
