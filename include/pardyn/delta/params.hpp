#pragma once
// Delta robot parameters (docs/conventions.md, "Delta robot"), validated once into a
// DeltaModel that every kernel takes by const reference.
#include <cmath>

#include "pardyn/core/math.hpp"
#include "pardyn/core/status.hpp"

namespace pardyn {
namespace delta {

// Plain description, as a user writes it. The defaults are the brinker2015 robot with
// the CONVENTIONS inertia defaults; after changing L, m1 or r call apply_default_inertia().
template <class S>
struct DeltaParams {
  // Geometry [m]
  S R = S(0.200);   // base radius, centre to actuator axis
  S r = S(0.070);   // platform radius, centre to forearm attachment
  S L = S(0.350);   // upper-arm length
  S l = S(0.900);   // forearm length
  Vec3<S> gamma = Vec3<S>(S(0), S(2.0943951023931953), S(4.1887902047863905));  // leg azimuths [rad]
  // Inertia [kg, m, kg m^2]
  S m1 = S(0.650);  // upper arm
  S m2 = S(0.375);  // one whole forearm (both rods)
  S mP = S(2.500);  // platform including payload
  S c1 = S(0.175);  // upper-arm centre of mass from the axis (default L/2; may be negative: counterweight)
  S I1 = S(0.65 * 0.35 * 0.35 / 12);  // upper-arm inertia about its centre of mass, axis direction (default m1 L^2/12)
  S Im = S(0);      // motor rotor + reflected gearbox inertia about the axis
  S mE = S(0);      // lumped mass at each elbow
  // Beyond the source: platform centre of mass offset from p (changes internal forces,
  // not torques, on a translating platform) and half the spacing of the parallelogram rods.
  Vec3<S> rP = Vec3<S>::Zero();
  S w = S(0.035);   // parallelogram half-width along u_i (default r/2)
  S g0 = S(9.81);   // gravity magnitude, along -z
};

// c1 = L/2, I1 = m1 L^2 / 12 (slender arm), w = r/2: the CONVENTIONS defaults.
template <class S> void apply_default_inertia(DeltaParams<S>& p) noexcept {
  p.c1 = p.L / S(2);
  p.I1 = p.m1 * p.L * p.L / S(12);
  p.w = p.r / S(2);
}

// The "brinker2015" reference set (Brinker, Corves, Wahle 2015, Table 1).
template <class S> DeltaParams<S> brinker2015() noexcept { return DeltaParams<S>{}; }

// The robot's precision for its arm and forearm: 64 eps of its largest length (create's
// resolvability rule, below). An arm or forearm at or under it is InvalidParameters.
template <class S>
S length_precision(const DeltaParams<S>& p) noexcept {
  S size = p.R;
  if (p.r > size) size = p.r;
  if (p.L > size) size = p.L;
  if (p.l > size) size = p.l;
  return detail::length_precision_of(size);
}

// Validated parameters with the per-leg constants every kernel needs.
template <class S>
class DeltaModel {
 public:
  DeltaModel() noexcept { (void)create(brinker2015<S>(), *this); }

  // Checks the description and fills `out`; `out` is left unchanged unless Ok.
  static Status create(const DeltaParams<S>& d, DeltaModel& out) noexcept {
    using std::cos;
    using std::sin;
    const DeltaParams<S>& p = d;
    const bool finite = detail::all_finite(Vec3<S>(p.R, p.r, p.L)) && detail::is_finite(p.l) &&
                        detail::all_finite(p.gamma) && detail::all_finite(Vec3<S>(p.m1, p.m2, p.mP)) &&
                        detail::all_finite(Vec3<S>(p.c1, p.I1, p.Im)) && detail::is_finite(p.mE) &&
                        detail::all_finite(p.rP) && detail::is_finite(p.w) && detail::is_finite(p.g0);
    if (!finite) return Status::NonFiniteInput;
    const bool lengths = p.R > S(0) && p.r > S(0) && p.L > S(0) && p.l > S(0) && p.w > S(0);
    const bool masses = p.m1 >= S(0) && p.m2 >= S(0) && p.mP >= S(0) && p.I1 >= S(0) && p.Im >= S(0) &&
                        p.mE >= S(0);
    // A workspace exists iff the three legs close for a platform on the base axis: there
    // the shifted platform point lies at distance rho >= |R - r| from each actuator axis
    // and the leg closes iff |L - l| <= rho <= L + l (docs/delta.md, "Workspace").
    const bool workspace = p.L + p.l > detail::abs_value(p.R - p.r);
    // Distinct azimuths (the three legs must not share an axis plane).
    const S s01 = sin(p.gamma(1) - p.gamma(0)), s12 = sin(p.gamma(2) - p.gamma(1)), s20 = sin(p.gamma(0) - p.gamma(2));
    const bool spread = detail::abs_value(s01) + detail::abs_value(s12) + detail::abs_value(s20) > S(1e-3);
    // The rods n_i = P_i - E_i are differences of points of the robot's size, rounded to
    // eps * size absolutely: a forearm below 64 eps of the largest length has fewer than six
    // correct bits left in them. delta_fuzz, float: R = L = 6e16 m, l = 4e-14 m gave rods
    // 3.8e11 m long and a parallel measure of inf. The same for the upper arm: the elbows are
    // the axes' points plus L times the arm's direction, and the arm's gravity lever is
    // m1 c1 / L (derivatives_fuzz seed 12, double: L = 5.0e-322 m, a subnormal, in a robot of
    // 1.9e185 m; its products rounded among the subnormals and the Lagrange route's gravity and
    // the closed form's were 3.8e-4 apart).
    const S precision = length_precision(p);
    const bool resolvable = p.l > precision && p.L > precision;
    if (!lengths || !masses || !workspace || !spread || !resolvable || !(p.g0 >= S(0))) return Status::InvalidParameters;
    out.p_ = p;
    for (int i = 0; i < 3; ++i) {
      const S c = cos(p.gamma(i)), s = sin(p.gamma(i));
      out.e_[i] = Vec3<S>(c, s, S(0));
      out.u_[i] = Vec3<S>(-s, c, S(0));
    }
    out.gravity_ = Vec3<S>(S(0), S(0), -p.g0);
    out.arm_inertia_ = p.I1 + p.m1 * p.c1 * p.c1 + p.Im + p.mE * p.L * p.L;
    out.arm_gravity_lever_ = p.m1 * p.c1 / p.L + p.mE;
    out.inv_two_L_ = S(1) / (S(2) * p.L);
    out.closure_offset_ = (p.L * p.L - p.l * p.l) * out.inv_two_L_;
    return Status::Ok;
  }

  const DeltaParams<S>& params() const noexcept { return p_; }
  const Vec3<S>& e(int i) const noexcept { return e_[i]; }  // radial unit vector of leg i
  const Vec3<S>& u(int i) const noexcept { return u_[i]; }  // actuator axis of leg i
  const Vec3<S>& gravity() const noexcept { return gravity_; }
  // Inertia of arm + rotor + elbow mass about the actuator axis.
  const S& arm_inertia() const noexcept { return arm_inertia_; }
  // (m1 c1 / L + mE): gravity on the arm acts like this mass placed at the elbow.
  const S& arm_gravity_lever() const noexcept { return arm_gravity_lever_; }
  // 1 / (2 L) and (L^2 - l^2) / (2 L): the constants of the leg closure a cos - c sin = K.
  const S& inv_two_L() const noexcept { return inv_two_L_; }
  const S& closure_offset() const noexcept { return closure_offset_; }

  // Copy with `mass` added to the platform (payload); `mass` must be finite and >= 0.
  Status with_payload(const S& mass, DeltaModel& out) const noexcept {
    DeltaParams<S> q = p_;
    q.mP = p_.mP + mass;
    if (!detail::is_finite(mass)) return Status::NonFiniteInput;
    if (!(mass >= S(0))) return Status::InvalidParameters;
    return create(q, out);
  }

  // The same robot in scalar T. A parameter can stop being valid in T (a length that
  // underflows to 0 or a mass that overflows in float): then this overload returns the
  // failure and leaves `out` unchanged, where cast() below would silently give brinker2015.
  template <class T>
  Status cast(DeltaModel<T>& out) const noexcept {
    DeltaParams<T> q;
    q.R = T(p_.R); q.r = T(p_.r); q.L = T(p_.L); q.l = T(p_.l); q.gamma = p_.gamma.template cast<T>();
    q.m1 = T(p_.m1); q.m2 = T(p_.m2); q.mP = T(p_.mP); q.c1 = T(p_.c1); q.I1 = T(p_.I1); q.Im = T(p_.Im);
    q.mE = T(p_.mE); q.rP = p_.rP.template cast<T>(); q.w = T(p_.w); q.g0 = T(p_.g0);
    return DeltaModel<T>::create(q, out);
  }

  // Convenience form; prefer the Status overload (see above) unless the parameters are
  // known to be representable in T.
  template <class T>
  DeltaModel<T> cast() const noexcept {
    DeltaModel<T> out;
    (void)cast(out);
    return out;
  }

 private:
  DeltaParams<S> p_;
  Vec3<S> e_[3], u_[3], gravity_;
  S arm_inertia_ = S(0), arm_gravity_lever_ = S(0), inv_two_L_ = S(0), closure_offset_ = S(0);
};

}  // namespace delta
}  // namespace pardyn
