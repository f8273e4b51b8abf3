#pragma once
// 3-RPS parallel robot parameters (docs/conventions.md, "3-RPS parallel robot"; Staicu,
// "Inverse dynamics of the spatial 3-RPS parallel robot"), validated once into an
// RPS3Model that every kernel takes by const reference.
#include <cmath>

#include "pardyn/core/math.hpp"
#include "pardyn/core/status.hpp"

namespace pardyn {
namespace rps3 {

// Which joints carry the motors: the three base revolutes (torques) or the three
// prismatic joints (forces). The same robot, two inverse dynamics.
enum class Actuation { Revolute = 0, Prismatic = 1 };

// Plain description, as a user writes it. The defaults are the paper's example robot
// (l0 = 1, r = 0.5, h = 1.2, lambda0 = 0.35, l1 = 0.7, l2 = h/cos(beta) - lambda0,
// m1 = m2 = 0.5, mp = 5) with the inertia tensors of docs/rps3.md, "Inertia": solid
// cylinders of radius 0.02 m for the legs, a thin triangular plate for the platform.
// After changing a length or a mass, call apply_default_inertia() to refresh them.
template <class S>
struct RPS3Params {
  // Geometry [m]
  S l0 = S(1.0);        // base circumradius: centre O to each base revolute A1_i
  S r = S(0.5);         // platform circumradius: centre G to each spherical joint A3_i
  S h = S(1.2);         // height of G in the central configuration (defines beta)
  S lambda0 = S(0.35);  // distance A1 -> A2 (piston origin) at zero actuator stroke
  S l1 = S(0.7);        // cylinder length
  S l2 = S(0.95);       // piston length A2 -> A3 (paper: h / cos(beta) - lambda0)
  S c1 = S(0.35);       // cylinder centre of mass from A1 along the leg (default l1/2)
  S c2 = S(0.475);      // piston centre of mass from A2 along the leg (default l2/2)
  // Inertia [kg, kg m^2]; tensors about the body's own centre of mass, in its body frame
  // (legs: x = revolute axis k_i, z = leg axis from base to platform; platform: x_G, y_G, z_G).
  S m1 = S(0.5);
  S m2 = S(0.5);
  S mp = S(5.0);
  Mat3<S> J1 = Mat3<S>::Zero();
  Mat3<S> J2 = Mat3<S>::Zero();
  Mat3<S> Jp = Mat3<S>::Zero();
  S g0 = S(9.81);  // gravity magnitude, along -z0

  RPS3Params() noexcept { apply_default_inertia(); }

  // c1 = l1/2, c2 = l2/2; legs: solid cylinders of radius leg_radius; platform: thin
  // equilateral plate of circumradius r (Jx = Jy = mp r^2/8, Jz = mp r^2/4).
  void apply_default_inertia(const S& leg_radius = S(0.02)) noexcept {
    c1 = l1 / S(2);
    c2 = l2 / S(2);
    const S a2 = leg_radius * leg_radius;
    J1 = Mat3<S>::Zero();
    J2 = Mat3<S>::Zero();
    Jp = Mat3<S>::Zero();
    J1(0, 0) = J1(1, 1) = m1 * (S(3) * a2 + l1 * l1) / S(12);
    J1(2, 2) = m1 * a2 / S(2);
    J2(0, 0) = J2(1, 1) = m2 * (S(3) * a2 + l2 * l2) / S(12);
    J2(2, 2) = m2 * a2 / S(2);
    Jp(0, 0) = Jp(1, 1) = mp * r * r / S(8);
    Jp(2, 2) = mp * r * r / S(4);
  }

  // l2 = h / cos(beta) - lambda0 with tan(beta) = (l0 - r)/h: the paper's choice, which
  // makes zero stroke the central configuration.
  void apply_paper_piston_length() noexcept {
    using std::sqrt;
    l2 = sqrt((l0 - r) * (l0 - r) + h * h) - lambda0;
  }
};

// The paper's example robot.
template <class S> RPS3Params<S> staicu_example() noexcept {
  RPS3Params<S> p;
  p.apply_paper_piston_length();
  p.apply_default_inertia();
  return p;
}

template <class S>
struct Tolerances {
  S min_constraint = S(1e-6);  // scaled det of the leg-plane constraint matrix (parasitic map)
  S min_actuation = S(1e-6);   // scaled det of the chosen scheme's Jacobian (parallel singularity)
  S min_leg_ratio = S(1e-6);   // |A1_i A3_i| / l0 below this is unreachable (in the robot's units)
  S min_pivot_ratio = S(1e-10);  // of the Lagrange multiplier system (9 x 9 LU)
};

// The robot's precision: 64 eps of its largest length (core/math.hpp). The base and platform
// circumradii, the central height and the piston must exceed it (create's resolvability rule):
// derivatives_fuzz (session 9, campaign seed 14) planted a platform of r = h = 2e-81 m on legs
// of 0.95 m, whose joint-space inertia (the platform's orientation moved through 1 / r) is
// 6e146, and whose dual-number dM/dq lost every digit (C qd 1e52 times h - g) below r ~ 1e-50.
template <class S>
S length_precision(const RPS3Params<S>& p) noexcept {
  S size = p.l0;
  for (const S& v : {p.r, p.h, p.lambda0, p.l1, p.l2})
    if (v > size) size = v;
  return detail::length_precision_of(size);
}

// Validated parameters with the per-leg constants every kernel needs.
template <class S>
class RPS3Model {
 public:
  using Scalar = S;
  RPS3Model() noexcept { (void)create(staicu_example<S>(), *this); }

  // Checks the description and fills `out`; `out` is left unchanged unless Ok.
  static Status create(const RPS3Params<S>& p, RPS3Model& out) noexcept {
    using std::atan2;
    using std::cos;
    using std::sin;
    using std::sqrt;
    const bool finite = detail::all_finite(Vec3<S>(p.l0, p.r, p.h)) && detail::all_finite(Vec3<S>(p.lambda0, p.l1, p.l2)) &&
                        detail::all_finite(Vec3<S>(p.c1, p.c2, p.g0)) && detail::all_finite(Vec3<S>(p.m1, p.m2, p.mp)) &&
                        detail::all_finite(p.J1) && detail::all_finite(p.J2) && detail::all_finite(p.Jp);
    if (!finite) return Status::NonFiniteInput;
    const S precision = length_precision(p);
    const bool lengths = p.l0 > precision && p.r > precision && p.h > precision && p.lambda0 >= S(0) && p.l1 > S(0) &&
                         p.l2 > precision;
    const bool masses = p.m1 >= S(0) && p.m2 >= S(0) && p.mp >= S(0) && p.g0 >= S(0);
    if (!lengths || !masses || !inertia_ok(p.J1) || !inertia_ok(p.J2) || !inertia_ok(p.Jp)) return Status::InvalidParameters;
    out.p_ = p;
    const S az[3] = {S(0), S(2.0943951023931953), S(-2.0943951023931953)};  // alpha_A, alpha_B, alpha_C (Eq. 3)
    for (int i = 0; i < 3; ++i) {
      const Vec3<S> e(cos(az[i]), sin(az[i]), S(0));
      out.e_[i] = e;
      out.u_[i] = Vec3<S>(-e.y(), e.x(), S(0));  // normal of leg plane i = direction of edge opposite A_i
      out.k_[i] = -out.u_[i];                    // revolute axis, right-handed for an inward leg tilt
      out.base_[i] = p.l0 * e;
      out.plat_[i] = p.r * e;  // A3_i in the platform frame
    }
    out.beta_ = atan2(p.l0 - p.r, p.h);
    out.rho0_ = p.lambda0 + p.l2;
    out.gravity_ = Vec3<S>(S(0), S(0), -p.g0);
    out.leg_axis_inertia_ = p.J1(0, 0) + p.m1 * p.c1 * p.c1 + p.J2(0, 0);
    return Status::Ok;
  }

  const RPS3Params<S>& params() const noexcept { return p_; }
  const Vec3<S>& e(int i) const noexcept { return e_[i]; }        // radial unit vector of leg i
  const Vec3<S>& u(int i) const noexcept { return u_[i]; }        // normal of the plane of leg i
  const Vec3<S>& k(int i) const noexcept { return k_[i]; }        // revolute axis of leg i (= e_i x z0)
  const Vec3<S>& base(int i) const noexcept { return base_[i]; }  // A1_i in the base frame
  const Vec3<S>& plat(int i) const noexcept { return plat_[i]; }  // A3_i in the platform frame
  const S& beta() const noexcept { return beta_; }   // leg inclination in the central configuration
  const S& rho0() const noexcept { return rho0_; }   // |A1 A3| at zero stroke = lambda0 + l2
  const Vec3<S>& gravity() const noexcept { return gravity_; }
  // J1xx + m1 c1^2 + J2xx: the leg's inertia about its revolute axis without the piston's
  // stroke-dependent m2 s^2.
  const S& leg_axis_inertia() const noexcept { return leg_axis_inertia_; }

  // The same robot in scalar T, validated again in T: a parameter that over- or underflows
  // there (a mass of 1e39 in float) is InvalidParameters and `out` is left unchanged, where
  // cast() below would silently give the default robot.
  template <class T>
  Status cast(RPS3Model<T>& out) const noexcept {
    RPS3Params<T> q;
    q.l0 = T(p_.l0); q.r = T(p_.r); q.h = T(p_.h); q.lambda0 = T(p_.lambda0); q.l1 = T(p_.l1); q.l2 = T(p_.l2);
    q.c1 = T(p_.c1); q.c2 = T(p_.c2); q.m1 = T(p_.m1); q.m2 = T(p_.m2); q.mp = T(p_.mp);
    q.J1 = p_.J1.template cast<T>(); q.J2 = p_.J2.template cast<T>(); q.Jp = p_.Jp.template cast<T>(); q.g0 = T(p_.g0);
    return RPS3Model<T>::create(q, out);
  }

  // Convenience form; prefer the Status overload unless the parameters are known to be
  // representable in T.
  template <class T>
  RPS3Model<T> cast() const noexcept {
    RPS3Model<T> out;
    (void)cast(out);
    return out;
  }

 private:
  // Symmetric with non-negative principal moments obeying the triangle inequality (checked
  // on the diagonal, which is what a body-frame tensor about the centre of mass lists).
  static bool inertia_ok(const Mat3<S>& J) noexcept {
    const S tol = S(1e-9) * (detail::abs_value(J(0, 0)) + detail::abs_value(J(1, 1)) + detail::abs_value(J(2, 2)) + S(1e-30));
    const bool sym = detail::abs_value(J(0, 1) - J(1, 0)) <= tol && detail::abs_value(J(0, 2) - J(2, 0)) <= tol &&
                     detail::abs_value(J(1, 2) - J(2, 1)) <= tol;
    const bool pos = J(0, 0) >= S(0) && J(1, 1) >= S(0) && J(2, 2) >= S(0);
    const bool tri = J(0, 0) + J(1, 1) >= J(2, 2) - tol && J(1, 1) + J(2, 2) >= J(0, 0) - tol &&
                     J(2, 2) + J(0, 0) >= J(1, 1) - tol;
    return sym && pos && tri;
  }

  RPS3Params<S> p_;
  Vec3<S> e_[3], u_[3], k_[3], base_[3], plat_[3], gravity_;
  S beta_ = S(0), rho0_ = S(0), leg_axis_inertia_ = S(0);
};

}  // namespace rps3
}  // namespace pardyn
