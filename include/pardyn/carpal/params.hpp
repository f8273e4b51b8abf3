#pragma once
// Carpal Wrist parameters (docs/conventions.md, "Carpal Wrist"), validated once into a
// CarpalModel that every kernel takes by const reference. Defaults: the source's
// prototype (Canfield 1997, Table 5.1) with massless legs, i.e. the source's tool-mass model.
#include <cmath>

#include "pardyn/core/math.hpp"
#include "pardyn/core/status.hpp"

namespace pardyn {
namespace carpal {

// Inertia of one leg (base or distal): a rigid body with its centre of mass on the leg line
// at distance `com` from its plate joint, principal inertia about the centre of mass in the
// leg triad (along the leg from plate joint to midplane node, along the plate revolute axis,
// and their cross product). Defaults: massless.
template <class S>
struct LegInertia {
  S mass = S(0);
  S com = S(0.035);                     // [m] from the plate joint along the leg
  Vec3<S> inertia = Vec3<S>::Zero();    // [kg m^2] (along, axis, normal) about the centre of mass
};

// A uniform slender rod of mass m and length l: com = l/2, inertia (0, m l^2/12, m l^2/12).
template <class S> LegInertia<S> slender_leg(const S& mass, const S& length) noexcept {
  LegInertia<S> leg;
  leg.mass = mass;
  leg.com = length / S(2);
  const S I = mass * length * length / S(12);
  leg.inertia = Vec3<S>(S(0), I, I);
  return leg;
}

template <class S>
struct CarpalParams {
  // Geometry [m, rad]
  S l = S(0.07);   // leg length (base and distal legs are equal)
  S b = S(0.03);   // base centre to each actuated base revolute joint
  Vec3<S> psi = Vec3<S>(S(0), S(2.0943951023931953), S(4.1887902047863905));  // leg azimuths
  // Tool, including distal plate and fixturing (the source's model, Eq. 5.11)
  S tool_mass = S(1.24);
  Mat3<S> tool_inertia = (Vec3<S>(S(1.546e-3), S(0.814e-3), S(0.814e-3))).asDiagonal();  // about G, in {D}
  Vec3<S> tool_com = Vec3<S>(S(0), S(0), S(0.02));  // ^D G: from the distal-plate centre, in {D}
  // Beyond the source (Sec. 5.5's improvement): legs, midplane bearings, rotors
  LegInertia<S> base_leg = {};
  LegInertia<S> distal_leg = {};
  S node_mass = S(0);    // point mass at each midplane node (the three-revolute bearing)
  S rotor_inertia = S(0);  // motor rotor + reflected gearbox inertia about each actuated axis
  // Gravity in {B}; a wrist rides on an arm, so any direction
  Vec3<S> gravity = Vec3<S>(S(0), S(0), S(-9.81));
};

template <class S> CarpalParams<S> canfield1997_prototype() noexcept { return CarpalParams<S>{}; }

// The robot's precision: 64 eps of the larger of l and b (core/math.hpp). Both must exceed it
// (create's resolvability rule, as the Delta's and the 3-RPS's): a base radius of eps l puts the
// three legs on one axis.
template <class S>
S length_precision(const CarpalParams<S>& p) noexcept {
  return detail::length_precision_of(p.l > p.b ? p.l : p.b);
}

// Validated parameters and the per-leg constants.
template <class S>
class CarpalModel {
 public:
  CarpalModel() noexcept { (void)create(canfield1997_prototype<S>(), *this); }

  // Checks the description and fills `out`; `out` is left unchanged unless Ok.
  static Status create(const CarpalParams<S>& p, CarpalModel& out) noexcept {
    using std::cos;
    using std::sin;
    const bool finite = detail::all_finite(Vec3<S>(p.l, p.b, p.tool_mass)) && detail::all_finite(p.psi) &&
                        detail::all_finite(p.tool_inertia) && detail::all_finite(p.tool_com) &&
                        leg_finite(p.base_leg) && leg_finite(p.distal_leg) &&
                        detail::all_finite(Vec3<S>(p.node_mass, p.rotor_inertia, S(0))) &&
                        detail::all_finite(p.gravity);
    if (!finite) return Status::NonFiniteInput;
    const S precision = length_precision(p);
    const bool lengths = p.l > precision && p.b > precision;
    const Mat3<S> Isym = (p.tool_inertia + p.tool_inertia.transpose()) / S(2);
    const bool symmetric = (p.tool_inertia - Isym).cwiseAbs().maxCoeff() <= S(1e-6) * (S(1e-12) + Isym.cwiseAbs().maxCoeff());
    const bool masses = p.tool_mass >= S(0) && p.node_mass >= S(0) && p.rotor_inertia >= S(0) &&
                        leg_valid(p.base_leg) && leg_valid(p.distal_leg) && symmetric && inertia_valid(Isym);
    const S s01 = sin(p.psi(1) - p.psi(0)), s12 = sin(p.psi(2) - p.psi(1)), s20 = sin(p.psi(0) - p.psi(2));
    const bool spread = detail::abs_value(s01) + detail::abs_value(s12) + detail::abs_value(s20) > S(1e-3);
    if (!lengths || !masses || !spread) return Status::InvalidParameters;
    out.p_ = p;
    out.p_.tool_inertia = Isym;
    for (int i = 0; i < 3; ++i) {
      const S c = cos(p.psi(i)), s = sin(p.psi(i));
      out.e_[i] = Vec3<S>(c, s, S(0));
      out.u_[i] = Vec3<S>(-s, c, S(0));
      out.joint_[i] = p.b * out.e_[i];
    }
    out.has_legs_ = p.base_leg.mass > S(0) || p.base_leg.inertia.sum() > S(0) || p.distal_leg.mass > S(0) ||
                    p.distal_leg.inertia.sum() > S(0) || p.node_mass > S(0) || p.rotor_inertia > S(0);
    return Status::Ok;
  }

  const CarpalParams<S>& params() const noexcept { return p_; }
  const Vec3<S>& e(int i) const noexcept { return e_[i]; }          // radial unit vector of leg i
  const Vec3<S>& u(int i) const noexcept { return u_[i]; }          // actuated axis of leg i, z x e_i
  const Vec3<S>& joint(int i) const noexcept { return joint_[i]; }  // base revolute joint b_i = b e_i
  const Vec3<S>& gravity() const noexcept { return p_.gravity; }
  // False for the source's tool-mass model (legs, nodes, rotors all massless).
  bool has_legs() const noexcept { return has_legs_; }

  // The same robot in scalar T, validated again in T: a parameter that over- or underflows
  // there is InvalidParameters and `out` is left unchanged, where cast() below would
  // silently give the default robot.
  template <class T>
  Status cast(CarpalModel<T>& out) const noexcept {
    CarpalParams<T> q;
    q.l = T(p_.l); q.b = T(p_.b); q.psi = p_.psi.template cast<T>();
    q.tool_mass = T(p_.tool_mass); q.tool_inertia = p_.tool_inertia.template cast<T>();
    q.tool_com = p_.tool_com.template cast<T>();
    q.base_leg = cast_leg<T>(p_.base_leg); q.distal_leg = cast_leg<T>(p_.distal_leg);
    q.node_mass = T(p_.node_mass); q.rotor_inertia = T(p_.rotor_inertia); q.gravity = p_.gravity.template cast<T>();
    return CarpalModel<T>::create(q, out);
  }

  // Convenience form; prefer the Status overload unless the parameters are known to be
  // representable in T.
  template <class T>
  CarpalModel<T> cast() const noexcept {
    CarpalModel<T> out;
    (void)cast(out);
    return out;
  }

 private:
  template <class T> static LegInertia<T> cast_leg(const LegInertia<S>& a) noexcept {
    LegInertia<T> o;
    o.mass = T(a.mass); o.com = T(a.com); o.inertia = a.inertia.template cast<T>();
    return o;
  }
  static bool leg_finite(const LegInertia<S>& a) noexcept {
    return detail::all_finite(a.inertia) && detail::is_finite(a.mass) && detail::is_finite(a.com);
  }
  // Principal moments of a rigid body: non-negative and obeying the triangle inequality.
  static bool moments_valid(const Vec3<S>& d) noexcept {
    const S tol = S(1e-9) * (d.cwiseAbs().sum() + S(1e-30));
    return d.minCoeff() >= S(0) && d(0) + d(1) + tol >= d(2) && d(1) + d(2) + tol >= d(0) && d(2) + d(0) + tol >= d(1);
  }
  static bool leg_valid(const LegInertia<S>& a) noexcept { return a.mass >= S(0) && moments_valid(a.inertia); }
  // A symmetric tensor is a physical inertia iff C = tr/2 Id - I (the mass's second-moment
  // matrix) is positive semidefinite: every principal minor of C non-negative.
  static bool inertia_valid(const Mat3<S>& I) noexcept {
    const S tr = I.trace();
    const S tol = S(1e-9) * (detail::abs_value(tr) + S(1e-30));
    const Mat3<S> C = (tr / S(2)) * Mat3<S>::Identity() - I;
    const S m01 = C(0, 0) * C(1, 1) - C(0, 1) * C(1, 0);
    const S m12 = C(1, 1) * C(2, 2) - C(1, 2) * C(2, 1);
    const S m02 = C(0, 0) * C(2, 2) - C(0, 2) * C(2, 0);
    return C(0, 0) >= -tol && C(1, 1) >= -tol && C(2, 2) >= -tol && m01 >= -tol * tr && m12 >= -tol * tr &&
           m02 >= -tol * tr && C.determinant() >= -tol * tr * tr;
  }

  CarpalParams<S> p_;
  Vec3<S> e_[3], u_[3], joint_[3];
  bool has_legs_ = false;
};

}  // namespace carpal
}  // namespace pardyn
