#pragma once
// The 3-RPS's dynamic regressor: tau = Y(state) pi for either actuation scheme, linear in the
// standard parameter vector pi (docs/identification.md, "3-RPS"). Per leg i:
//   Jc_i  = J1xx + m1 c1^2       [kg m^2]  cylinder's inertia about its revolute axis k_i
//   mc1_i = m1 c1                [kg m]    cylinder's first moment along the leg from A1
//   m2_i                         [kg]      piston mass
//   m2b_i = m2 (l2 - c2)         [kg m]    piston's first moment about the spherical joint A3
//                                          (its centre of mass lies l2 - c2 below A3)
//   J2_i  = J2xx + m2 (l2-c2)^2  [kg m^2]  piston's inertia about the axis through A3 along k_i
//   Ia_i                         [kg m^2 or kg]  inertia of actuator i reflected to its joint
//                                          (a rotor for revolute actuation, a moving mass for prismatic)
// then the platform as a rigid body about its centre G, in the platform frame: mp [kg], the
// first moments mp c = (mpx, mpy, mpz) [kg m] of a centre-of-mass offset c (a payload), and
// the inertia about G, (Ixx, Ixy, Ixz, Iyy, Iyz, Izz) [kg m^2]; then per actuator j viscous
// fv_j, Coulomb fc_j and offset f0_j: tau_j += fv_j qd_j + fc_j sign(qd_j) + f0_j.
// The columns are virtual_work.hpp's wrenches with unit parameters, with the leg's rates
// (w, wd) = (psid, psidd), (rd, rdd) = (rhod, rhodd) and the piston's centre at s = rho - b:
//   Jc, J2:  Q_psi = wd                 mc1: Q_psi = -t.g
//   m2:      Q_psi = rho^2 wd + 2 rho rd w - rho t.g,   Q_rho = rdd - rho w^2 - d.g
//   m2b:     Q_psi = -2 rho wd - 2 rd w + t.g,          Q_rho = w^2
// mapped by tau = J^-T (J_phi^T Q_psi + J_lambda^T Q_rho) (J = dq/dx of the scheme), and the
// platform's wrench about G (f, n) by tau = J^-T (Gv^T f + Gw^T n):
//   mp: f = pdd - g;   m c: f = wd x Qc + w x (w x Qc), n = Qc x (pdd - g);   I: n = I wd + w x I w.
// Jc and J2 (and, for revolute actuation, Ia) share a column: see the base-parameter counts.
#include "pardyn/core/identification.hpp"
#include "pardyn/rps3/dynamics.hpp"

namespace pardyn {
namespace rps3 {

constexpr int kLegParams = 6;                                     // Jc, mc1, m2, m2b, J2, Ia
constexpr int kPlatformBegin = 3 * kLegParams;                    // 18: mp, mpx, mpy, mpz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz
constexpr int kPlatformParams = 10;
constexpr int kFrictionBegin = kPlatformBegin + kPlatformParams;  // 28
constexpr int kInertialParams = kFrictionBegin;
constexpr int kParams = kFrictionBegin + 9;                       // 37

enum class LegParam : int { Jc = 0, mc1 = 1, m2 = 2, m2b = 3, J2 = 4, Ia = 5 };
constexpr int leg_param(int leg, LegParam k) noexcept { return kLegParams * leg + static_cast<int>(k); }
// Bits of parameter k of all three legs.
constexpr ParameterMask leg_bits(LegParam k) noexcept { return pardyn::detail::leg_bits<kLegParams>(static_cast<int>(k)); }

template <class S> using ParameterVector = Eigen::Matrix<S, kParams, 1>;
template <class S> using Regressor = Eigen::Matrix<S, 3, kParams>;

inline const char* parameter_name(int i) noexcept {
  static constexpr const char* kNames[kParams] = {
      "Jc_0", "mc1_0", "m2_0", "m2b_0", "J2_0", "Ia_0", "Jc_1", "mc1_1", "m2_1", "m2b_1", "J2_1", "Ia_1", "Jc_2",
      "mc1_2", "m2_2", "m2b_2", "J2_2", "Ia_2", "mp", "mpx", "mpy", "mpz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz",
      "fv_0", "fc_0", "f0_0", "fv_1", "fc_1", "f0_1", "fv_2", "fc_2", "f0_2"};
  return i >= 0 && i < kParams ? kNames[i] : nullptr;
}

// SI unit of parameter i; the actuator entries (Ia, friction) for the revolute scheme,
// with "(m)" forms for the prismatic one in docs/identification.md.
inline const char* parameter_unit(int i) noexcept {
  if (i < 0 || i >= kParams) return nullptr;
  if (i >= kFrictionBegin) return (i - kFrictionBegin) % 3 == 0 ? "N m s/rad" : "N m";
  if (i >= kPlatformBegin) {
    const int k = i - kPlatformBegin;
    return k == 0 ? "kg" : (k < 4 ? "kg m" : "kg m^2");
  }
  static constexpr const char* kLeg[kLegParams] = {"kg m^2", "kg m", "kg", "kg m", "kg m^2", "kg m^2"};
  return kLeg[i % kLegParams];
}

template <class S>
Status parameters(const RPS3Model<S>& m, ParameterVector<S>& pi) noexcept {
  const auto& q = m.params();
  pi.setZero();
  const S b = q.l2 - q.c2;
  for (int i = 0; i < 3; ++i) {
    pi(leg_param(i, LegParam::Jc)) = q.J1(0, 0) + q.m1 * q.c1 * q.c1;
    pi(leg_param(i, LegParam::mc1)) = q.m1 * q.c1;
    pi(leg_param(i, LegParam::m2)) = q.m2;
    pi(leg_param(i, LegParam::m2b)) = q.m2 * b;
    pi(leg_param(i, LegParam::J2)) = q.J2(0, 0) + q.m2 * b * b;
  }
  pi(kPlatformBegin) = q.mp;
  const Mat3<S>& J = q.Jp;
  pi(kPlatformBegin + 4) = J(0, 0);
  pi(kPlatformBegin + 5) = (J(0, 1) + J(1, 0)) / S(2);
  pi(kPlatformBegin + 6) = (J(0, 2) + J(2, 0)) / S(2);
  pi(kPlatformBegin + 7) = J(1, 1);
  pi(kPlatformBegin + 8) = (J(1, 2) + J(2, 1)) / S(2);
  pi(kPlatformBegin + 9) = J(2, 2);
  return pardyn::detail::finite_parameters_or_zero(pi);
}

// The model of a parameter vector where it maps onto one: equal legs (within leg_tolerance,
// relative; their mean), no actuator inertia and no friction (the model has neither), no
// platform centre-of-mass offset (G is the platform's centre in the model), physical values.
// m1 and the tensors' other moments come from `base` (the torques do not contain them; a
// leg's J(1, 1) follows its J(0, 0) where the base's leg is round, J(0, 0) = J(1, 1));
// c1 = mc1 / m1, J1xx = Jc - m1 c1^2, c2 = l2 - m2b / m2, J2xx = J2 - m2 (l2 - c2)^2, and a
// value equal to the base's own keeps the base's numbers bit for bit. Otherwise
// InvalidParameters (NonFiniteInput for a NaN), `out` unchanged, the bits in *unmapped.
template <class S>
Status from_parameters(const ParameterVector<S>& pi, const RPS3Model<S>& base, RPS3Model<S>& out,
                       ParameterMask* unmapped = nullptr, const S& leg_tolerance = S(0)) noexcept {
  if (!pardyn::detail::finite_parameters(pi, unmapped)) return Status::NonFiniteInput;
  ParameterMask bad = pardyn::detail::nonzero_friction<S>(pi, kFrictionBegin);
  S v[kLegParams];
  bad |= pardyn::detail::common_leg_values(pi, leg_tolerance, v);
  for (int i = 0; i < 3; ++i)
    if (!(pi(leg_param(i, LegParam::Ia)) == S(0))) bad |= parameter_bit(leg_param(i, LegParam::Ia));
  for (int k = 1; k < 4; ++k)
    if (!(pi(kPlatformBegin + k) == S(0))) bad |= parameter_bit(kPlatformBegin + k);
  RPS3Params<S> q = base.params();
  ParameterVector<S> own;
  parameters(base, own);
  // Cylinder: c1 and J1xx with the base's m1.
  const S Jc = v[0], mc1 = v[1];
  if (!(mc1 == own(1))) {
    if (q.m1 > S(0)) q.c1 = mc1 / q.m1;
    else if (!(mc1 == S(0))) bad |= leg_bits(LegParam::mc1);
  }
  // A leg is a body of revolution about its axis: where the base's transverse moments are
  // equal, J(1, 1) follows J(0, 0) (the torques contain only J(0, 0)).
  const bool round1 = q.J1(0, 0) == q.J1(1, 1), round2 = q.J2(0, 0) == q.J2(1, 1);
  if (!(Jc == own(0)) || !(mc1 == own(1))) q.J1(0, 0) = Jc - q.m1 * q.c1 * q.c1;
  if (round1) q.J1(1, 1) = q.J1(0, 0);
  // Piston.
  const S m2 = v[2], m2b = v[3], J2 = v[4];
  if (!(m2 >= S(0))) bad |= leg_bits(LegParam::m2);
  q.m2 = m2;
  if (!(m2b == own(3)) || !(m2 == own(2))) {
    if (m2 > S(0)) q.c2 = q.l2 - m2b / m2;
    else if (!(m2b == S(0))) bad |= leg_bits(LegParam::m2b);
  }
  const S b = q.l2 - q.c2;
  if (!(J2 == own(4)) || !(m2b == own(3)) || !(m2 == own(2))) q.J2(0, 0) = J2 - q.m2 * b * b;
  if (round2) q.J2(1, 1) = q.J2(0, 0);
  // Platform.
  q.mp = pi(kPlatformBegin);
  const int P = kPlatformBegin;
  q.Jp << pi(P + 4), pi(P + 5), pi(P + 6), pi(P + 5), pi(P + 7), pi(P + 8), pi(P + 6), pi(P + 8), pi(P + 9);
  if (bad == 0) {
    if (pardyn::detail::create_mapped<ParameterVector<S>>(q, out)) return Status::Ok;
    bad = parameter_bit(kInertialParams) - 1;  // the model refused the set as a whole (e.g. a non-physical tensor), or its parameters overflow
  }
  if (unmapped) *unmapped = bad;
  return Status::InvalidParameters;
}

namespace detail {

// Y from a motion whose pose is factorized with scheme `a` regular.
template <class S>
void fill_regressor(const RPS3Model<S>& m, const RPS3Motion<S>& mo, Actuation a, Regressor<S>& Y) noexcept {
  const RPS3Pose<S>& pose = mo.pose;
  const Vec3<S>& g = m.gravity();
  const auto JinvT = jacobian_inverse(pose, a).transpose();  // an expression: no copy (and no GCC maybe-uninitialized)
  const Mat3<S> A_psi = JinvT * pose.J_phi.transpose(), A_rho = JinvT * pose.J_lambda.transpose();
  Y.setZero();
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    const S w = mo.phid(i), wd = mo.phidd(i), rd = mo.lambdad(i), rdd = mo.lambdadd(i), rho = leg.rho;
    const S tg = leg.tangent.dot(g), dg = leg.dir.dot(g);
    const int b = kLegParams * i;
    const Vec3<S> ap = A_psi.col(i), ar = A_rho.col(i);
    Y.col(b + 0) = ap * wd;
    Y.col(b + 1) = ap * (-tg);
    Y.col(b + 2) = ap * (rho * rho * wd + S(2) * rho * rd * w - rho * tg) + ar * (rdd - rho * w * w - dg);
    Y.col(b + 3) = ap * (tg - S(2) * (rho * wd + rd * w)) + ar * (w * w);
    Y.col(b + 4) = ap * wd;
    Y(i, b + 5) = joint_accelerations(mo, a)(i);
  }
  // Platform: maps of a force and of a moment about G (world frame) to the efforts, and in
  // the platform frame for the body-fixed parameters.
  const Mat3<S> Bv = JinvT * pose.Gv.transpose(), Bw = JinvT * pose.Gw.transpose();
  const Mat3<S> Bv_b = Bv * pose.Q, Bw_b = Bw * pose.Q;
  const Vec3<S> acc = mo.pdd - g, acc_b = pose.Q.transpose() * acc;
  const Vec3<S> w_b = pose.Q.transpose() * mo.omega, wd_b = pose.Q.transpose() * mo.omegad;
  const int P = kPlatformBegin;
  Y.col(P) = Bv * acc;
  for (int k = 0; k < 3; ++k) {
    const Vec3<S> e = Vec3<S>::Unit(k);
    Y.col(P + 1 + k) = Bv_b * Vec3<S>(wd_b.cross(e) + w_b.cross(w_b.cross(e))) + Bw_b * Vec3<S>(e.cross(acc_b));
  }
  // n_b = E wd_b + w_b x E w_b for the unit symmetric tensors E of (xx, xy, xz, yy, yz, zz).
  const int rows[6] = {0, 0, 0, 1, 1, 2}, cols[6] = {0, 1, 2, 1, 2, 2};
  for (int k = 0; k < 6; ++k) {
    const int r = rows[k], c = cols[k];
    Vec3<S> Ewd = Vec3<S>::Zero(), Ew = Vec3<S>::Zero();
    Ewd(r) += wd_b(c);
    Ew(r) += w_b(c);
    if (r != c) {
      Ewd(c) += wd_b(r);
      Ew(c) += w_b(r);
    }
    Y.col(P + 4 + k) = Bw_b * Vec3<S>(Ewd + w_b.cross(Ew));
  }
  pardyn::detail::friction_columns(joint_rates(mo, a), kFrictionBegin, Y);
}

}  // namespace detail

// Y at a task state (x, xd, xdd), x = (z, alpha1, alpha2), for scheme `a`: the statuses of
// inverse_dynamics (motion_from_platform, then the scheme's singularity); Y zeroed on failure.
template <class S>
Status regressor(const RPS3Model<S>& m, Actuation a, const In3<S>& x, const In3<S>& xd, const In3<S>& xdd,
                 Regressor<S>& Y, const DynamicsOptions<S>& opt = {}) noexcept {
  Y.setZero();
  RPS3Motion<S> mo;
  Status st = motion_from_platform(m, x, xd, xdd, mo, opt.tol);
  if (ok(st)) st = actuation_status(mo.pose, a);
  if (!ok(st)) return st;
  detail::fill_regressor(m, mo, a, Y);
  return pardyn::detail::finite_or_zero(Y);
}

// Y at a joint state (q, qd, qdd) of scheme `a`: forward kinematics from start_pose(opt) (set
// opt.seed to the previous cycle's pose) and the statuses of inverse_dynamics_joint.
template <class S>
Status regressor_joint(const RPS3Model<S>& m, Actuation a, const In3<S>& q, const In3<S>& qd, const In3<S>& qdd,
                       Regressor<S>& Y, const DynamicsOptions<S>& opt = {}) noexcept {
  Y.setZero();
  RPS3Motion<S> mo;
  Status st = pardyn::detail::all_finite(q) ? forward_kinematics(m, a, q, start_pose(m, opt), mo.pose, opt.fk, opt.tol)
                                            : Status::NonFiniteInput;
  if (ok(st) && !(pardyn::detail::all_finite(qd) && pardyn::detail::all_finite(qdd))) st = Status::NonFiniteInput;
  if (!ok(st)) return st;
  const Mat3<S>& Jinv = jacobian_inverse(mo.pose, a);
  const Vec3<S> xd = Jinv * qd;
  st = platform_motion(m, xd, Vec3<S>(Vec3<S>::Zero()), mo);
  if (ok(st)) st = platform_motion(m, xd, Vec3<S>(Jinv * (qdd - joint_accelerations(mo, a))), mo);
  if (!ok(st)) return st;
  detail::fill_regressor(m, mo, a, Y);
  return pardyn::detail::finite_or_zero(Y);
}

// The identification entry points of one actuation scheme under the names generic code
// (bindings, the payload estimator) uses: regressor(model, x, xd, xdd, Y, opt).
template <class S, Actuation A>
struct IdentificationTraits {
  using Scalar = S;
  using Model = RPS3Model<S>;
  using Options = DynamicsOptions<S>;
  static constexpr Actuation kActuation = A;
  static constexpr int kParams = rps3::kParams;
  static constexpr int kPlatformBegin = rps3::kPlatformBegin;
  static constexpr int kPlatformParams = rps3::kPlatformParams;
  static constexpr int kFrictionBegin = rps3::kFrictionBegin;
  static Status regressor(const Model& m, const Vec3<S>& x, const Vec3<S>& xd, const Vec3<S>& xdd, Regressor<S>& Y,
                          const Options& opt) noexcept {
    return rps3::regressor(m, A, x, xd, xdd, Y, opt);
  }
  static Status regressor_joint(const Model& m, const Vec3<S>& q, const Vec3<S>& qd, const Vec3<S>& qdd,
                                Regressor<S>& Y, const Options& opt) noexcept {
    return rps3::regressor_joint(m, A, q, qd, qdd, Y, opt);
  }
  static Status parameters(const Model& m, ParameterVector<S>& pi) noexcept { return rps3::parameters(m, pi); }
  static Status from_parameters(const ParameterVector<S>& pi, const Model& base, Model& out,
                                ParameterMask* unmapped = nullptr) noexcept {
    return rps3::from_parameters(pi, base, out, unmapped);
  }
  static const char* parameter_name(int i) noexcept { return rps3::parameter_name(i); }
  static const char* parameter_unit(int i) noexcept { return rps3::parameter_unit(i); }
};

}  // namespace rps3
}  // namespace pardyn
