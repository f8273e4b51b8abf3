#pragma once
// The Delta's dynamic regressor: tau = Y(state) pi, linear in the standard parameter vector
// pi (docs/identification.md, "Delta"). Per leg i (legs of a real robot differ):
//   J1_i   = I1 + m1 c1^2   [kg m^2]  upper arm's inertia about its actuated axis
//   m1c1_i = m1 c1          [kg m]    upper arm's first moment about the axis (along the arm)
//   Im_i                    [kg m^2]  rotor + reflected gearbox inertia
//   mE_i                    [kg]      lumped elbow mass
//   m2_i                    [kg]      forearm mass, distributed by opt.forearm (s, k)
// then the platform mass mP [kg] (translation only: its centre-of-mass offset and inertia
// never reach the torques), then per actuator j: viscous fv_j [N m s/rad], Coulomb fc_j [N m]
// and offset f0_j [N m], i.e. tau_j += fv_j thetad_j + fc_j sign(thetad_j) + f0_j.
// The columns are the terms of lagrange.hpp per body with unit parameters: with the elbow
// acceleration a_E, tangent t = dE/dtheta (|t| = L), gravity g and the rows w_i of
// J^T = diag(d) N^-1 (tau = E_theta + J^T E_p),
//   J1_i, Im_i: thetadd_i e_i        m1c1_i: -(t_i.g / L) e_i       mE_i: (L^2 thetadd_i - t_i.g) e_i
//   m2_i: (cEE L^2 thetadd_i + cEP t_i.pdd - (1 - s) t_i.g) e_i + J^T (cPP pdd - s g + cEP a_E,i)
//   mP:   J^T (pdd - g)
// The formulation (opt.method) is not a model: Lagrange, virtual work and Newton-Euler give
// the same torques, and Y pi reproduces each of them.
#include "pardyn/core/identification.hpp"
#include "pardyn/delta/dynamics.hpp"

namespace pardyn {
namespace delta {

constexpr int kLegParams = 5;                               // J1, m1c1, Im, mE, m2
constexpr int kPlatformBegin = 3 * kLegParams;              // 15: mP
constexpr int kPlatformParams = 1;
constexpr int kFrictionBegin = kPlatformBegin + kPlatformParams;  // 16: fv_0, fc_0, f0_0, fv_1, ...
constexpr int kInertialParams = kFrictionBegin;
constexpr int kParams = kFrictionBegin + 9;                 // 25

enum class LegParam : int { J1 = 0, m1c1 = 1, Im = 2, mE = 3, m2 = 4 };
constexpr int leg_param(int leg, LegParam k) noexcept { return kLegParams * leg + static_cast<int>(k); }
// Bits of parameter k of all three legs.
constexpr ParameterMask leg_bits(LegParam k) noexcept { return pardyn::detail::leg_bits<kLegParams>(static_cast<int>(k)); }

template <class S> using ParameterVector = Eigen::Matrix<S, kParams, 1>;
template <class S> using Regressor = Eigen::Matrix<S, 3, kParams>;

// Name of standard parameter i ("J1_0", ..., "mP", "fv_0", "fc_0", "f0_0", ...), nullptr
// outside [0, kParams). Static strings: safe in firmware.
inline const char* parameter_name(int i) noexcept {
  static constexpr const char* kNames[kParams] = {
      "J1_0", "m1c1_0", "Im_0", "mE_0", "m2_0", "J1_1", "m1c1_1", "Im_1", "mE_1", "m2_1",
      "J1_2", "m1c1_2", "Im_2", "mE_2", "m2_2", "mP",   "fv_0",   "fc_0", "f0_0", "fv_1",
      "fc_1", "f0_1",   "fv_2", "fc_2", "f0_2"};
  return i >= 0 && i < kParams ? kNames[i] : nullptr;
}

// SI unit of standard parameter i.
inline const char* parameter_unit(int i) noexcept {
  if (i < 0 || i >= kParams) return nullptr;
  if (i >= kFrictionBegin) {
    const int k = (i - kFrictionBegin) % 3;
    return k == 0 ? "N m s/rad" : "N m";
  }
  if (i == kPlatformBegin) return "kg";
  static constexpr const char* kLeg[kLegParams] = {"kg m^2", "kg m", "kg m^2", "kg", "kg"};
  return kLeg[i % kLegParams];
}

// The standard parameters of a (symmetric) model: every leg gets the model's values, the
// friction entries are zero (the kernels model none). NonFiniteInput, pi zeroed, where a
// product of valid values overflows (m1 c1^2 of a huge arm; identify_fuzz).
template <class S>
Status parameters(const DeltaModel<S>& m, ParameterVector<S>& pi) noexcept {
  const auto& q = m.params();
  pi.setZero();
  for (int i = 0; i < 3; ++i) {
    pi(leg_param(i, LegParam::J1)) = q.I1 + q.m1 * q.c1 * q.c1;
    pi(leg_param(i, LegParam::m1c1)) = q.m1 * q.c1;
    pi(leg_param(i, LegParam::Im)) = q.Im;
    pi(leg_param(i, LegParam::mE)) = q.mE;
    pi(leg_param(i, LegParam::m2)) = q.m2;
  }
  pi(kPlatformBegin) = q.mP;
  return pardyn::detail::finite_parameters_or_zero(pi);
}

// The model of a parameter vector, where it maps onto one: the three legs equal (within
// leg_tolerance, relative; their mean is taken), no friction, physical values. Geometry,
// gravity and what the torques do not contain (m1, the platform's rP, the rods' spacing w)
// come from `base`; c1 = m1c1 / m1 and I1 = J1 - m1 c1^2 with the base's m1, and a value
// equal to the base's own parameter keeps the base's c1 / I1 bit for bit, so that
// from_parameters(parameters(m), m) is m. Otherwise InvalidParameters (NonFiniteInput for a
// NaN), `out` unchanged, and the bits of the parameters that do not map set in *unmapped.
template <class S>
Status from_parameters(const ParameterVector<S>& pi, const DeltaModel<S>& base, DeltaModel<S>& out,
                       ParameterMask* unmapped = nullptr, const S& leg_tolerance = S(0)) noexcept {
  if (!pardyn::detail::finite_parameters(pi, unmapped)) return Status::NonFiniteInput;
  ParameterMask bad = pardyn::detail::nonzero_friction<S>(pi, kFrictionBegin);
  S v[kLegParams];
  bad |= pardyn::detail::common_leg_values(pi, leg_tolerance, v);
  DeltaParams<S> q = base.params();
  const S J1 = v[0], mc = v[1];
  // c1 and I1 with the base's m1 (m1 itself is not in the torques).
  const S base_mc = q.m1 * q.c1, base_J1 = q.I1 + q.m1 * q.c1 * q.c1;
  if (!(mc == base_mc)) {
    if (q.m1 > S(0)) q.c1 = mc / q.m1;
    else if (!(mc == S(0))) bad |= leg_bits(LegParam::m1c1);  // a first moment without mass
  }
  if (!(J1 == base_J1) || !(mc == base_mc)) q.I1 = J1 - q.m1 * q.c1 * q.c1;
  if (!(q.I1 >= S(0))) bad |= leg_bits(LegParam::J1);
  q.Im = v[2];
  q.mE = v[3];
  q.m2 = v[4];
  q.mP = pi(kPlatformBegin);
  if (!(q.Im >= S(0))) bad |= leg_bits(LegParam::Im);
  if (!(q.mE >= S(0))) bad |= leg_bits(LegParam::mE);
  if (!(q.m2 >= S(0))) bad |= leg_bits(LegParam::m2);
  if (!(q.mP >= S(0))) bad |= parameter_bit(kPlatformBegin);
  if (bad == 0) {
    if (pardyn::detail::create_mapped<ParameterVector<S>>(q, out)) return Status::Ok;
    bad = (parameter_bit(kInertialParams) - 1);  // the validated model refused the set as a whole, or its parameters overflow
  }
  if (unmapped) *unmapped = bad;
  return Status::InvalidParameters;
}

namespace detail {

// Y from the legs, the rows w_i of J^T (tau_i = w_i . F for a platform force F), the joint
// rates and accelerations and the platform acceleration.
template <class S>
PARDYN_INLINE void fill_regressor(const DeltaModel<S>& m, const LegPose<S> (&legs)[3], const Vec3<S> (&w)[3],
                                  const Vec3<S>& thetad, const Vec3<S>& thetadd, const Vec3<S>& pdd,
                                  const ForearmModel<S>& f, Regressor<S>& Y) noexcept {
  const auto& q = m.params();
  const Vec3<S>& g = m.gravity();
  const S L2 = q.L * q.L, inv_L = S(1) / q.L;
  const S cEE = f.cEE(), cEP = f.cEP(), cPP = f.cPP();
  Y.setZero();
  const Vec3<S> platform = pdd - g;                          // mP
  const Vec3<S> forearm_common = cPP * pdd - f.s * g;        // m2's platform share without a_E
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = legs[i];
    const int b = kLegParams * i;
    const S tg = leg.tangent.dot(g);
    const S tdd = thetadd(i);
    Y(i, b + 0) = tdd;
    Y(i, b + 1) = -tg * inv_L;
    Y(i, b + 2) = tdd;
    Y(i, b + 3) = L2 * tdd - tg;
    const Vec3<S> F = forearm_common + cEP * elbow_acceleration(leg, thetad(i), tdd);
    for (int k = 0; k < 3; ++k) Y(k, b + 4) = w[k].dot(F);
    Y(i, b + 4) += cEE * L2 * tdd + cEP * leg.tangent.dot(pdd) - (S(1) - f.s) * tg;
  }
  for (int k = 0; k < 3; ++k) Y(k, kPlatformBegin) = w[k].dot(platform);
  pardyn::detail::friction_columns(thetad, kFrictionBegin, Y);
}

}  // namespace detail

// Y at a platform state (p, pd, pdd): the statuses, their order and the tolerances of
// inverse_dynamics (the legs' closed form, Cramer's rule for N^-1); Y zeroed on failure.
template <class S>
Status regressor(const DeltaModel<S>& m, const In3<S>& p, const In3<S>& pd, const In3<S>& pdd, Regressor<S>& Y,
                 const DynamicsOptions<S>& opt = {}) noexcept {
  Y.setZero();
  if (!opt.forearm.valid()) return Status::InvalidParameters;
  if (!finite_state(p, pd, pdd)) return Status::NonFiniteInput;
  LegPose<S> legs[3];
  for (int i = 0; i < 3; ++i)
    if (!detail::solve_leg(m, i, p, legs[i])) return Status::Unreachable;
  if (!detail::legs_finite(legs)) return Status::NonFiniteInput;
  const Vec3<S> c0 = legs[1].rod.cross(legs[2].rod), c1 = legs[2].rod.cross(legs[0].rod),
                c2 = legs[0].rod.cross(legs[1].rod);
  const S det = legs[0].rod.dot(c0);
  const auto& q = m.params();
  const S abs_det = pardyn::detail::abs_value(det);
  if (!(abs_det >= opt.tol.min_parallel * (q.l * q.l * q.l)) || !(abs_det > S(0))) return Status::Singular;
  const S min_lever = opt.tol.min_serial * (q.l * q.L);
  for (const LegPose<S>& leg : legs) {
    const S d = pardyn::detail::abs_value(leg.lever);
    if (!(d >= min_lever) || !(d > S(0))) return Status::Singular;
  }
  const S inv_det = S(1) / det;
  if (!pardyn::detail::is_finite(inv_det)) return Status::Singular;
  Vec3<S> thetad, thetadd;
  for (int i = 0; i < 3; ++i) {
    const S inv_d = S(1) / legs[i].lever;
    thetad(i) = legs[i].rod.dot(pd) * inv_d;
    thetadd(i) = (legs[i].rod.dot(pdd) - closure_bias(legs[i], pd, thetad(i))) * inv_d;
  }
  const Vec3<S> w[3] = {c0 * (legs[0].lever * inv_det), c1 * (legs[1].lever * inv_det), c2 * (legs[2].lever * inv_det)};
  detail::fill_regressor(m, legs, w, thetad, thetadd, Vec3<S>(pdd), opt.forearm, Y);
  return pardyn::detail::finite_or_zero(Y);
}

// Y at a joint state (theta, thetad, thetadd): forward kinematics and the statuses of
// inverse_dynamics_joint; Y zeroed on failure.
template <class S>
Status regressor_joint(const DeltaModel<S>& m, const In3<S>& theta, const In3<S>& thetad, const In3<S>& thetadd,
                       Regressor<S>& Y, const DynamicsOptions<S>& opt = {}) noexcept {
  Y.setZero();
  DeltaPose<S> pose;
  Status st = configure_checked<DeltaTraits<S>>(m, theta, pose, opt);
  if (ok(st) && !(pardyn::detail::all_finite(thetad) && pardyn::detail::all_finite(thetadd))) st = Status::NonFiniteInput;
  if (!ok(st)) return st;
  Vec3<S> pd, pdd;
  platform_velocity(pose, thetad, pd);
  platform_acceleration(pose, pd, thetad, thetadd, pdd);
  Vec3<S> w[3];
  for (int i = 0; i < 3; ++i) w[i] = pose.rods_inv.row(i).transpose() * pose.legs[i].lever;
  detail::fill_regressor(m, pose.legs, w, Vec3<S>(thetad), Vec3<S>(thetadd), pdd, opt.forearm, Y);
  return pardyn::detail::finite_or_zero(Y);
}

// The family's identification entry points under one name, for generic code (bindings,
// the payload estimator).
template <class S>
struct IdentificationTraits {
  using Scalar = S;
  using Model = DeltaModel<S>;
  using Options = DynamicsOptions<S>;
  static constexpr int kParams = delta::kParams;
  static constexpr int kPlatformBegin = delta::kPlatformBegin;
  static constexpr int kPlatformParams = delta::kPlatformParams;
  static constexpr int kFrictionBegin = delta::kFrictionBegin;
  static Status regressor(const Model& m, const Vec3<S>& x, const Vec3<S>& xd, const Vec3<S>& xdd,
                          Regressor<S>& Y, const Options& opt) noexcept {
    return delta::regressor(m, x, xd, xdd, Y, opt);
  }
  static Status regressor_joint(const Model& m, const Vec3<S>& q, const Vec3<S>& qd, const Vec3<S>& qdd,
                                Regressor<S>& Y, const Options& opt) noexcept {
    return delta::regressor_joint(m, q, qd, qdd, Y, opt);
  }
  static Status parameters(const Model& m, ParameterVector<S>& pi) noexcept { return delta::parameters(m, pi); }
  static Status from_parameters(const ParameterVector<S>& pi, const Model& base, Model& out,
                                ParameterMask* unmapped = nullptr) noexcept {
    return delta::from_parameters(pi, base, out, unmapped);
  }
  static const char* parameter_name(int i) noexcept { return delta::parameter_name(i); }
  static const char* parameter_unit(int i) noexcept { return delta::parameter_unit(i); }
};

}  // namespace delta
}  // namespace pardyn
