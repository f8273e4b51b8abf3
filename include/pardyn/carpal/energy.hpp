#pragma once
// Kinetic and potential energy of the whole wrist as functions of (th, thd), computed
// straight from the forward construction and its time derivative by the product rule
// (no closure Jacobian, no accelerations): the input of the Lagrangian formulation
// (carpal/lagrange.hpp) and of the power-balance tests. Generic in the scalar T (dual
// numbers for exact derivatives); the model's constants are lifted with T(.).
// Energies (Eq. 5.11 for the tool, docs/carpal.md "Full model" for the rest):
//   tool:        T = 1/2 m |v_G|^2 + 1/2 w . R I R^T w,  V = -m g . r_G
//   base leg:    rotation about u_i;  node: point mass;  distal leg: mirror image of a base leg.
#include "pardyn/carpal/params.hpp"

namespace pardyn {
namespace carpal {

template <class T>
struct Energy {
  T kinetic = T(0);
  T potential = T(0);
};

namespace detail {

template <class T, class S> Vec3<T> lift(const Vec3<S>& v) noexcept { return Vec3<T>(T(v.x()), T(v.y()), T(v.z())); }

// Inertia tensor sum_k I_k a_k a_k^T applied to w, for an orthonormal triad (a_0, a_1, a_2).
template <class T>
Vec3<T> triad_inertia_times(const Vec3<T>& I, const Vec3<T> (&a)[3], const Vec3<T>& w) noexcept {
  return a[0] * (I(0) * a[0].dot(w)) + a[1] * (I(1) * a[1].dot(w)) + a[2] * (I(2) * a[2].dot(w));
}

}  // namespace detail

template <class T, class S>
Energy<T> energy(const CarpalModel<S>& m, const Vec3<T>& th, const Vec3<T>& thd) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const CarpalParams<S>& q = m.params();
  const T l = T(q.l), two = T(2), half = T(0.5);
  const Vec3<T> g = detail::lift<T>(q.gravity);
  // The midplane in units of l: its normal from the node triangle's edges over l. Formed in
  // metres, |a x b|^2 ~ l^4 underflowed (overflowed) in float for l below (above) ~1e-9.5 m and
  // the Lagrangian was refused as non-finite (a wrist of 7e-22 m, round2_fuzz_test).
  const T inv_l = T(S(1) / q.l);
  Vec3<T> node[3], noded[3], arm[3], armd[3], unit_arm[3], unit_armd[3], joint[3], axis[3];
  for (int i = 0; i < 3; ++i) {
    const Vec3<T> e = detail::lift<T>(m.e(i));
    joint[i] = detail::lift<T>(m.joint(i));
    axis[i] = detail::lift<T>(m.u(i));
    const T c = cos(th(i)), s = sin(th(i));
    unit_arm[i] = Vec3<T>(-c * e.x(), -c * e.y(), s);
    unit_armd[i] = Vec3<T>(s * e.x(), s * e.y(), c) * thd(i);
    arm[i] = unit_arm[i] * l;
    armd[i] = unit_armd[i] * l;
    node[i] = joint[i] + arm[i];
    noded[i] = armd[i];
  }
  // Midplane: normal, its rate, height and its rate.
  const Vec3<T> a = (joint[1] - joint[0]) * inv_l + (unit_arm[1] - unit_arm[0]);
  const Vec3<T> b = (joint[2] - joint[1]) * inv_l + (unit_arm[2] - unit_arm[1]);
  const Vec3<T> ad = unit_armd[1] - unit_armd[0], bd = unit_armd[2] - unit_armd[1];
  Vec3<T> n = a.cross(b), nd = ad.cross(b) + a.cross(bd);
  if (n.z() < T(0)) { n = -n; nd = -nd; }
  const T len = sqrt(n.squaredNorm());
  const Vec3<T> N = n / len;
  const Vec3<T> Nd = (nd - N * N.dot(nd)) / len;
  const T h = N.dot(node[0]), hd = Nd.dot(node[0]) + N.dot(noded[0]);
  // Mirror x -> Q x + 2 h N with Q = I - 2 N N^T, and its rate Qd = -2 (Nd N^T + N Nd^T).
  const auto mirror = [&](const Vec3<T>& x) -> Vec3<T> { return x - two * N * N.dot(x) + two * h * N; };
  const auto mirror_rate = [&](const Vec3<T>& x, const Vec3<T>& xd) -> Vec3<T> {
    return xd - two * N * N.dot(xd) - two * (Nd * N.dot(x) + N * Nd.dot(x)) + two * (hd * N + h * Nd);
  };
  const auto reflect = [&](const Vec3<T>& x) -> Vec3<T> { return x - two * N * N.dot(x); };
  const Vec3<T> w_plate = two * N.cross(Nd);
  // 1/2 m |v|^2 as (m |v / l|^2) l^2: |v|^2 ~ l^2 thd^2 leaves float's range for a similar wrist
  // of l ~ 1e-15 m (1e15 m) at 1e-10 rad/s (1e5 rad/s), where m |v|^2 does not.
  const auto translational = [&](const T& mass, const Vec3<T>& v) -> T {
    return half * (mass * l) * ((v * inv_l).squaredNorm() * l);
  };
  Energy<T> E;
  // Tool: r_G = 2 h N + R G with R = Q diag(1, 1, -1), so R G = Q (G_1, G_2, -G_3).
  {
    const Vec3<T> G = detail::lift<T>(q.tool_com);
    const Vec3<T> Gf(G.x(), G.y(), -G.z());
    const Vec3<T> rho = reflect(Gf);
    const Vec3<T> r = two * h * N + rho;
    const Vec3<T> v = two * (hd * N + h * Nd) + w_plate.cross(rho);
    // w . R I R^T w with R^T w = diag(1, 1, -1) Q w.
    Vec3<T> wD = reflect(w_plate);
    wD.z() = -wD.z();
    Mat3<T> I;
    for (int r0 = 0; r0 < 3; ++r0)
      for (int c0 = 0; c0 < 3; ++c0) I(r0, c0) = T(q.tool_inertia(r0, c0));
    const T mt = T(q.tool_mass);
    E.kinetic += translational(mt, v) + half * wD.dot(I * wD);
    E.potential -= mt * g.dot(r);
  }
  if (!m.has_legs()) return E;
  const LegInertia<S>& B = q.base_leg;
  const LegInertia<S>& D = q.distal_leg;
  const Vec3<T> IB = detail::lift<T>(B.inertia), ID = detail::lift<T>(D.inertia);
  for (int i = 0; i < 3; ++i) {
    const Vec3<T>& along = unit_arm[i];
    const Vec3<T> triad[3] = {along, axis[i], along.cross(axis[i])};
    // Base leg: rotates about u_i at rate thd_i; rotor on the same axis.
    const Vec3<T> rB = joint[i] + along * T(B.com);
    const Vec3<T> vB = armd[i] * (T(B.com) / l);
    const Vec3<T> wB = axis[i] * thd(i);
    E.kinetic += translational(T(B.mass), vB) + half * wB.dot(detail::triad_inertia_times(IB, triad, wB)) +
                 half * T(q.rotor_inertia) * thd(i) * thd(i);
    E.potential -= T(B.mass) * g.dot(rB);
    // Midplane bearing.
    E.kinetic += translational(T(q.node_mass), noded[i]);
    E.potential -= T(q.node_mass) * g.dot(node[i]);
    // Distal leg: the mirror image of a base-side body with the distal inertia.
    const Vec3<T> rd = joint[i] + along * T(D.com);
    const Vec3<T> rdd = armd[i] * (T(D.com) / l);
    const Vec3<T> rD = mirror(rd);
    const Vec3<T> vD = mirror_rate(rd, rdd);
    const Vec3<T> wD = w_plate - reflect(wB);
    const Vec3<T> mtriad[3] = {reflect(triad[0]), reflect(triad[1]), reflect(triad[2])};
    E.kinetic += translational(T(D.mass), vD) + half * wD.dot(detail::triad_inertia_times(ID, mtriad, wD));
    E.potential -= T(D.mass) * g.dot(rD);
  }
  return E;
}

}  // namespace carpal
}  // namespace pardyn
