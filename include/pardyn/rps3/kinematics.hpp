#pragma once
// 3-RPS position, velocity and acceleration analysis (Staicu, Sec. 2; derivations in
// docs/rps3.md). Task coordinates x = (z, alpha1, alpha2); the parasitic motions
// u = (x0, y0, alpha3) follow in closed form from the leg-plane constraints
// Phi_i = u_i . (p + Q b_i) = 0 (Eqs. 9-11, corrected: r where the text prints l0).
// Rates and accelerations of u come from the generic closed-chain maps (core/closed_chain.hpp).
#include <cmath>

#include "pardyn/core/closed_chain.hpp"
#include "pardyn/core/linear_solve.hpp"
#include "pardyn/rps3/params.hpp"

namespace pardyn {
namespace rps3 {

// Position-level quantities of one leg A1_i -> A3_i.
template <class S>
struct LegPose {
  Vec3<S> offset = Vec3<S>::Zero();   // Q b_i: G -> A3_i in the base frame
  Vec3<S> joint = Vec3<S>::Zero();    // A3_i in the base frame
  Vec3<S> dir = Vec3<S>::UnitZ();     // unit leg direction d_i (in the leg plane)
  Vec3<S> tangent = Vec3<S>::Zero();  // t_i = k_i x d_i = d d_i / d psi_i
  S rho = S(0);                       // |A1_i A3_i|
  S psi = S(0);                       // inclination from z0, > 0 leaning towards the centre
};

// A configuration: the six pose variables, the legs, and (after factorize) the Jacobians.
template <class S>
struct RPS3Pose {
  Vec3<S> x = Vec3<S>::Zero();      // task coordinates (z, alpha1, alpha2)
  Vec3<S> p = Vec3<S>::Zero();      // G = (x0, y0, z0) in the base frame
  Vec3<S> alpha = Vec3<S>::Zero();  // Euler angles x-y'-z'': Q = Rx(a1) Ry(a2) Rz(a3)
  Mat3<S> Q = Mat3<S>::Identity();  // platform orientation (the paper's R^T)
  Mat3<S> E = Mat3<S>::Identity();  // omega = E alphad (columns x0, Rx y0, Rx Ry z0; Eq. 15)
  LegPose<S> legs[3];
  Vec3<S> phi = Vec3<S>::Zero();     // revolute joint variables psi_i - beta (the paper's phi_10^i)
  Vec3<S> lambda = Vec3<S>::Zero();  // prismatic joint variables rho_i - rho0 (the paper's lambda_21^i)
  // Filled by factorize():
  // d Phi / d(x0, y0, alpha3), d Phi / d(z, alpha1, alpha2); zero, not indeterminate, in a reset pose
  ClosedChainJacobian<S, 3, 3> planes = {Mat3<S>::Zero(), Mat3<S>::Zero()};
  Mat3<S> du_dx = Mat3<S>::Zero();      // d(x0, y0, alpha3) / dx
  Mat3<S> Gv = Mat3<S>::Zero();         // d pdot / d xdot
  Mat3<S> Gw = Mat3<S>::Zero();         // d omega / d xdot
  Mat3<S> J_phi = Mat3<S>::Zero(), J_lambda = Mat3<S>::Zero();          // dq/dx of each scheme
  Mat3<S> J_phi_inv = Mat3<S>::Zero(), J_lambda_inv = Mat3<S>::Zero();  // dx/dq (zero when singular)
  S constraint_measure = S(0), revolute_measure = S(0), prismatic_measure = S(0);  // in [0, 1]
  Status revolute_status = Status::Singular, prismatic_status = Status::Singular;
};

// Velocities and accelerations of every joint and body.
template <class S>
struct RPS3Motion {
  RPS3Pose<S> pose;
  Vec3<S> xd = Vec3<S>::Zero(), xdd = Vec3<S>::Zero();          // task rates
  Vec3<S> pd = Vec3<S>::Zero(), pdd = Vec3<S>::Zero();          // of G
  Vec3<S> alphad = Vec3<S>::Zero(), alphadd = Vec3<S>::Zero();  // Euler rates
  Vec3<S> omega = Vec3<S>::Zero(), omegad = Vec3<S>::Zero();    // platform, base frame
  Vec3<S> phid = Vec3<S>::Zero(), phidd = Vec3<S>::Zero();      // = psid, psidd (leg angular rate about k_i)
  Vec3<S> lambdad = Vec3<S>::Zero(), lambdadd = Vec3<S>::Zero();  // = rhod, rhodd
  Vec3<S> joint_vel[3], joint_acc[3];  // of the spherical joints A3_i
};

template <class S>
const Vec3<S>& joints(const RPS3Pose<S>& pose, Actuation a) noexcept {
  return a == Actuation::Revolute ? pose.phi : pose.lambda;
}
template <class S>
const Mat3<S>& jacobian(const RPS3Pose<S>& pose, Actuation a) noexcept {
  return a == Actuation::Revolute ? pose.J_phi : pose.J_lambda;
}
template <class S>
const Mat3<S>& jacobian_inverse(const RPS3Pose<S>& pose, Actuation a) noexcept {
  return a == Actuation::Revolute ? pose.J_phi_inv : pose.J_lambda_inv;
}
template <class S>
Status actuation_status(const RPS3Pose<S>& pose, Actuation a) noexcept {
  return a == Actuation::Revolute ? pose.revolute_status : pose.prismatic_status;
}
template <class S>
const Vec3<S>& joint_rates(const RPS3Motion<S>& mo, Actuation a) noexcept {
  return a == Actuation::Revolute ? mo.phid : mo.lambdad;
}
template <class S>
const Vec3<S>& joint_accelerations(const RPS3Motion<S>& mo, Actuation a) noexcept {
  return a == Actuation::Revolute ? mo.phidd : mo.lambdadd;
}

// Platform orientation and the Euler-rate matrix for alpha = (a1, a2, a3).
template <class S>
void orientation(const Vec3<S>& alpha, Mat3<S>& Q, Mat3<S>& E) noexcept {
  using std::cos;
  using std::sin;
  const S c1 = cos(alpha(0)), s1 = sin(alpha(0)), c2 = cos(alpha(1)), s2 = sin(alpha(1));
  const S c3 = cos(alpha(2)), s3 = sin(alpha(2));
  Q << c2 * c3, -c2 * s3, s2,                                 //
      s1 * s2 * c3 + c1 * s3, -s1 * s2 * s3 + c1 * c3, -s1 * c2,  // (the q_j^i of Eq. 10)
      -c1 * s2 * c3 + s1 * s3, c1 * s2 * s3 + s1 * c3, c1 * c2;
  E << S(1), S(0), s2,  //
      S(0), c1, -s1 * c2,  //
      S(0), s1, c1 * c2;
}

// Parasitic motions (x0, y0, alpha3) of a tilt (a1, a2), Eq. (11) with r for l0:
// tan a3 = -s1 s2 / (c1 + c2), x0 = r/2 (s1 s2 s3 - c1 c3 + c2 c3), y0 = r c2 s3.
// Unreachable when c1 + c2 <= 0 (combined tilt beyond a right angle).
template <class S>
Status parasitic_motion(const S& r, const S& a1, const S& a2, Vec3<S>& u) noexcept {
  using std::atan;
  using std::cos;
  using std::sin;
  const S c1 = cos(a1), s1 = sin(a1), c2 = cos(a2), s2 = sin(a2);
  if (!(c1 + c2 > S(0))) { u.setZero(); return Status::Unreachable; }
  const S a3 = atan(-s1 * s2 / (c1 + c2));
  const S c3 = cos(a3), s3 = sin(a3);
  u = Vec3<S>(r / S(2) * (s1 * s2 * s3 - c1 * c3 + c2 * c3), r * c2 * s3, a3);
  return Status::Ok;
}

namespace detail {

template <class S>
void zero_pose(RPS3Pose<S>& pose) noexcept { pose = RPS3Pose<S>(); }

// |det M| / prod of row norms, in [0, 1] (Hadamard); 0 for a zero row.
template <class S>
S scaled_row_det(const Mat3<S>& M) noexcept {
  const S norms = M.row(0).norm() * M.row(1).norm() * M.row(2).norm();
  return norms > S(0) ? pardyn::detail::abs_value(M.determinant()) / norms : S(0);
}

// Inverse and scale-free measure of a scheme Jacobian J = dq/dx. Columns made
// commensurate first (angles times r), rows normalized by the cofactor test of inverse3.
template <class S>
Status invert_jacobian(const Mat3<S>& J, const S& r, const S& min_measure, Mat3<S>& Jinv, S& measure) noexcept {
  Mat3<S> Jt;  // (J D)^T with D = diag(1, 1/r, 1/r)
  Jt.row(0) = J.col(0).transpose();
  Jt.row(1) = J.col(1).transpose() / r;
  Jt.row(2) = J.col(2).transpose() / r;
  Mat3<S> inv;
  const Status st = pardyn::detail::inverse3(Jt, min_measure, inv, measure);
  measure = pardyn::detail::abs_value(measure);
  // inv = (D J^T)^-1 = J^-T D^-1, so J^-1 = D inv^T.
  Jinv = inv.transpose();
  Jinv.row(1) /= r;
  Jinv.row(2) /= r;
  // A finite inverse divided by a tiny r can overflow: never an Ok scheme with inf in J^-1.
  if (ok(st) && !pardyn::detail::all_finite(Jinv)) {
    Jinv.setZero();
    return Status::Singular;
  }
  return st;
}

}  // namespace detail

// Inverse kinematics: full pose, leg lengths and angles from the task coordinates.
// Unreachable when the tilt has no parasitic solution, a leg is shorter than
// tol.min_leg_ratio times the base circumradius l0, or a spherical joint is not above its
// base pivot.
template <class S>
Status inverse_kinematics(const RPS3Model<S>& m, const Vec3<S>& x, RPS3Pose<S>& pose,
                          const Tolerances<S>& tol = {}) noexcept {
  using std::atan2;
  using std::sqrt;
  if (!pardyn::detail::all_finite(x)) { detail::zero_pose(pose); return Status::NonFiniteInput; }
  Vec3<S> u;
  if (!ok(parasitic_motion(m.params().r, x(1), x(2), u))) { detail::zero_pose(pose); return Status::Unreachable; }
  pose.x = x;
  pose.p = Vec3<S>(u(0), u(1), x(0));
  pose.alpha = Vec3<S>(x(1), x(2), u(2));
  orientation(pose.alpha, pose.Q, pose.E);
  for (int i = 0; i < 3; ++i) {
    LegPose<S>& leg = pose.legs[i];
    leg.offset = pose.Q * m.plat(i);
    leg.joint = pose.p + leg.offset;
    const Vec3<S> d = leg.joint - m.base(i);
    const S radial = d.dot(m.e(i)), vertical = d.z();  // components in the leg plane (Eq. 9)
    if (!(vertical > S(0))) { detail::zero_pose(pose); return Status::Unreachable; }
    // The leg in units of its larger component: squares of lengths in metres overflowed
    // above ~1e154 m (1e19 m in float) and underflowed to a zero rho (a NaN direction once
    // min_leg_ratio <= 0) below ~1e-154 m. n is in [1, sqrt 2].
    // (Divisions: 1 / big overflows for a denormal big.)
    const S ar = pardyn::detail::abs_value(radial), big = ar > vertical ? ar : vertical;
    const S ru = radial / big, vu = vertical / big, n = sqrt(ru * ru + vu * vu);
    leg.rho = big * n;
    // A height far beyond the robot's size overflows the leg length: no leg reaches that far.
    // The shortest leg is in the robot's units (a tolerance in metres made every pose of a
    // robot below 1e-6 m unreachable).
    if (!(leg.rho >= tol.min_leg_ratio * m.params().l0) || !pardyn::detail::is_finite(leg.rho)) {
      detail::zero_pose(pose);
      return Status::Unreachable;
    }
    leg.psi = atan2(-radial, vertical);
    leg.dir = (ru * m.e(i) + Vec3<S>(S(0), S(0), vu)) / n;
    leg.tangent = m.k(i).cross(leg.dir);
    pose.phi(i) = leg.psi - m.beta();
    pose.lambda(i) = leg.rho - m.rho0();
  }
  // Ok ends in the finite test (a joint near the scalar's largest value overflows p + Q b).
  if (!(pardyn::detail::all_finite(pose.legs[0].joint) && pardyn::detail::all_finite(pose.legs[1].joint) &&
        pardyn::detail::all_finite(pose.legs[2].joint) && pardyn::detail::all_finite(pose.lambda))) {
    detail::zero_pose(pose);
    return Status::Unreachable;
  }
  return Status::Ok;
}

// Jacobians of the leg-plane constraints, the parasitic velocity map, the platform and
// scheme Jacobians, and the singularity measures. Singular when the constraint matrix
// is; a singular actuation scheme is flagged in pose.<scheme>_status only.
template <class S>
Status factorize(const RPS3Model<S>& m, RPS3Pose<S>& pose, const Tolerances<S>& tol = {}) noexcept {
  const S r = m.params().r;
  // dPhi_i = u_i . (pd + omega x Q b_i) = u_i . pd + (Q b_i x u_i) . E alphad (Eq. 14).
  for (int i = 0; i < 3; ++i) {
    const Vec3<S> c = pose.legs[i].offset.cross(m.u(i));
    pose.planes.Phi_u.row(i) << m.u(i).x(), m.u(i).y(), c.dot(pose.E.col(2));
    pose.planes.Phi_a.row(i) << S(0), c.dot(pose.E.col(0)), c.dot(pose.E.col(1));
  }
  Mat3<S> scaled = pose.planes.Phi_u;
  scaled.col(2) /= r;
  pose.constraint_measure = detail::scaled_row_det(scaled);
  Status st = pose.constraint_measure >= tol.min_constraint ? Status::Ok : Status::Singular;
  if (ok(st)) st = passive_velocity_map<S, 3, 3>(pose.planes, S(0), pose.du_dx);
  if (!ok(st)) {
    pose.du_dx.setZero();
    pose.revolute_status = pose.prismatic_status = Status::Singular;
    pose.revolute_measure = pose.prismatic_measure = S(0);
    return Status::Singular;
  }
  pose.Gv.row(0) = pose.du_dx.row(0);
  pose.Gv.row(1) = pose.du_dx.row(1);
  pose.Gv.row(2) << S(1), S(0), S(0);
  Mat3<S> Dalpha;
  Dalpha << S(0), S(1), S(0), S(0), S(0), S(1), pose.du_dx(2, 0), pose.du_dx(2, 1), pose.du_dx(2, 2);
  pose.Gw = pose.E * Dalpha;
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    const Mat3<S> dP = pose.Gv - pardyn::detail::skew(leg.offset) * pose.Gw;  // d(A3_i)dot / d xdot
    pose.J_phi.row(i) = leg.tangent.transpose() * dP / leg.rho;
    pose.J_lambda.row(i) = leg.dir.transpose() * dP;
  }
  pose.revolute_status = detail::invert_jacobian(pose.J_phi, r, tol.min_actuation, pose.J_phi_inv, pose.revolute_measure);
  pose.prismatic_status =
      detail::invert_jacobian(pose.J_lambda, r, tol.min_actuation, pose.J_lambda_inv, pose.prismatic_measure);
  // Ok ends in the finite test whatever the tolerances (a negative min_constraint lets a
  // degenerate constraint matrix through; 1 / rho of a denormal leg overflows J_phi).
  if (!(pardyn::detail::all_finite(pose.Gv) && pardyn::detail::all_finite(pose.Gw) &&
        pardyn::detail::all_finite(pose.J_phi) && pardyn::detail::all_finite(pose.J_lambda))) {
    pose.du_dx.setZero();
    pose.Gv.setZero();
    pose.Gw.setZero();
    pose.J_phi.setZero();
    pose.J_lambda.setZero();
    pose.J_phi_inv.setZero();
    pose.J_lambda_inv.setZero();
    pose.revolute_status = pose.prismatic_status = Status::Singular;
    pose.revolute_measure = pose.prismatic_measure = S(0);
    return Status::Singular;
  }
  return Status::Ok;
}

// Inverse kinematics and factorization in one call; Singular when scheme `a` is.
template <class S>
Status configure_pose(const RPS3Model<S>& m, const Vec3<S>& x, Actuation a, RPS3Pose<S>& pose,
                      const Tolerances<S>& tol = {}) noexcept {
  Status st = inverse_kinematics(m, x, pose, tol);
  if (ok(st)) st = factorize(m, pose, tol);
  if (ok(st)) st = actuation_status(pose, a);
  return st;
}

// Spherical-joint velocity / acceleration to leg rates: rhod = d . v, psid = t . v / rho,
// rhodd = d . a + rho psid^2, psidd = (t . a - 2 rhod psid) / rho.
template <class S>
void leg_rates(const LegPose<S>& leg, const Vec3<S>& v, const Vec3<S>& acc, S& rhod, S& psid, S& rhodd,
               S& psidd) noexcept {
  rhod = leg.dir.dot(v);
  psid = leg.tangent.dot(v) / leg.rho;
  rhodd = leg.dir.dot(acc) + leg.rho * psid * psid;
  psidd = (leg.tangent.dot(acc) - S(2) * rhod * psid) / leg.rho;
}

// Finite inputs can still overflow (huge rates): a non-finite motion is reported as
// NonFiniteInput, never returned as Ok (docs/robustness.md). The sum of the rates is
// non-finite iff one of them is (or it overflows, which is as bad).
template <class S>
Status finite_motion(const RPS3Motion<S>& mo) noexcept {
  const S sum = mo.xd.sum() + mo.xdd.sum() + mo.pd.sum() + mo.pdd.sum() + mo.alphad.sum() + mo.alphadd.sum() +
                mo.omega.sum() + mo.omegad.sum() + mo.phid.sum() + mo.phidd.sum() + mo.lambdad.sum() +
                mo.lambdadd.sum() + mo.pose.lambda.sum() + mo.pose.phi.sum();
  return pardyn::detail::is_finite(sum) ? Status::Ok : Status::NonFiniteInput;  // the caller resets mo
}

// All rates and accelerations of a factorized pose from the task rates (Eqs. 12-18).
template <class S>
Status platform_motion(const RPS3Model<S>& m, const Vec3<S>& xd, const Vec3<S>& xdd, RPS3Motion<S>& mo) noexcept {
  const RPS3Pose<S>& pose = mo.pose;
  mo.xd = xd;
  mo.xdd = xdd;
  const Vec3<S> ud = pose.du_dx * xd;
  mo.pd = Vec3<S>(ud(0), ud(1), xd(0));
  mo.alphad = Vec3<S>(xd(1), xd(2), ud(2));
  mo.omega = pose.E * mo.alphad;
  // Velocity-product part of omegadot: (d/dt E) alphad.
  const Vec3<S> x0 = Vec3<S>::UnitX();
  const Vec3<S> w12 = mo.alphad(0) * x0 + mo.alphad(1) * pose.E.col(1);
  const Vec3<S> Edot_ad = mo.alphad(0) * mo.alphad(1) * x0.cross(pose.E.col(1)) + mo.alphad(2) * w12.cross(pose.E.col(2));
  Vec3<S> gamma;
  for (int i = 0; i < 3; ++i) {
    const Vec3<S>& b = pose.legs[i].offset;
    gamma(i) = m.u(i).dot(Edot_ad.cross(b) + mo.omega.cross(mo.omega.cross(b)));
  }
  Vec3<S> udd;
  const Status st = passive_acceleration<S, 3, 3>(pose.planes, xdd, gamma, S(0), udd);
  if (!ok(st)) return st;
  mo.pdd = Vec3<S>(udd(0), udd(1), xdd(0));
  mo.alphadd = Vec3<S>(xdd(1), xdd(2), udd(2));
  mo.omegad = pose.E * mo.alphadd + Edot_ad;
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = pose.legs[i];
    mo.joint_vel[i] = mo.pd + mo.omega.cross(leg.offset);
    mo.joint_acc[i] = mo.pdd + mo.omegad.cross(leg.offset) + mo.omega.cross(mo.omega.cross(leg.offset));
    leg_rates(leg, mo.joint_vel[i], mo.joint_acc[i], mo.lambdad(i), mo.phid(i), mo.lambdadd(i), mo.phidd(i));
  }
  return finite_motion(mo);  // the caller resets mo
}

template <class S>
bool finite_state(const Vec3<S>& a, const Vec3<S>& b, const Vec3<S>& c) noexcept {
  return pardyn::detail::all_finite(a) && pardyn::detail::all_finite(b) && pardyn::detail::all_finite(c);
}

// Full motion from a task state (x, xd, xdd): the inverse kinematic problem. Only the
// constraint matrix must be regular; both schemes' Jacobians are filled when they are.
template <class S>
Status motion_from_platform(const RPS3Model<S>& m, const Vec3<S>& x, const Vec3<S>& xd, const Vec3<S>& xdd,
                            RPS3Motion<S>& mo, const Tolerances<S>& tol = {}) noexcept {
  mo = RPS3Motion<S>();
  if (!finite_state(x, xd, xdd)) return Status::NonFiniteInput;
  Status st = inverse_kinematics(m, x, mo.pose, tol);
  if (ok(st)) st = factorize(m, mo.pose, tol);
  if (ok(st)) st = platform_motion(m, xd, xdd, mo);  // ends in the finite test
  if (!ok(st)) mo = RPS3Motion<S>();
  return st;
}

template <class S>
struct ForwardOptions {
  int max_iterations = 12;  // Newton steps
  int max_halvings = 4;     // backtracking per step when the residual grows
  // max |q(x) - q*| in rad (revolute) or in units of the base circumradius l0 (prismatic): an
  // absolute tolerance in metres was unreachable for a robot of 1e8 m (NotConverged in double)
  // and loose for one of 1e-8 m (its torques 5e-7 off in double, 16 % in float).
  S tolerance = S(100) * Eigen::NumTraits<S>::epsilon();
};

// Forward kinematics from the actuated joints q of scheme `a` by Newton's method on
// q(x) = q*, x <- x - s J^-1 (q(x) - q*), started from `seed` (e.g. the previous cycle's
// task pose); the step s = 1, 1/2, 1/4, ... is halved while the residual grows, which
// keeps the iteration on the solution next to the seed (the revolute scheme has several
// close ones). Stops after opt.max_iterations steps: NotConverged then, Singular when the
// scheme's Jacobian is, Unreachable when the seed leaves the workspace.
template <class S>
Status forward_kinematics(const RPS3Model<S>& m, Actuation a, const Vec3<S>& q, const Vec3<S>& seed,
                          RPS3Pose<S>& pose, const ForwardOptions<S>& opt = {}, const Tolerances<S>& tol = {},
                          int* iterations = nullptr) noexcept {
  if (iterations) *iterations = 0;
  if (!pardyn::detail::all_finite(q) || !pardyn::detail::all_finite(seed)) {
    detail::zero_pose(pose);
    return Status::NonFiniteInput;
  }
  Vec3<S> x = seed;
  Status st = configure_pose(m, x, a, pose, tol);
  if (!ok(st)) { detail::zero_pose(pose); return st; }
  Vec3<S> res = joints(pose, a) - q;
  const S inv_unit = a == Actuation::Prismatic ? S(1) / m.params().l0 : S(1);  // the residual in the joints' units
  S err = res.cwiseAbs().maxCoeff() * inv_unit;
  for (int it = 0; it < opt.max_iterations && err > opt.tolerance; ++it) {
    const Vec3<S> dx = jacobian_inverse(pose, a) * res;
    S step = S(1);
    for (int k = 0;; ++k) {
      const Vec3<S> trial = x - step * dx;
      st = inverse_kinematics(m, trial, pose, tol);
      const S trial_err = ok(st) ? Vec3<S>(joints(pose, a) - q).cwiseAbs().maxCoeff() * inv_unit : err;
      // k >= max_halvings: a negative cap (a caller's) looped for ever when no step helped.
      if ((ok(st) && trial_err < err) || k >= opt.max_halvings) {
        if (!ok(st)) { detail::zero_pose(pose); return st; }
        x = trial;
        break;
      }
      step /= S(2);
    }
    st = factorize(m, pose, tol);
    if (ok(st)) st = actuation_status(pose, a);
    if (!ok(st)) { detail::zero_pose(pose); return st; }
    res = joints(pose, a) - q;
    err = res.cwiseAbs().maxCoeff() * inv_unit;
    if (iterations) *iterations = it + 1;
  }
  if (!(err <= opt.tolerance)) { detail::zero_pose(pose); return Status::NotConverged; }
  return Status::Ok;
}

// Full motion from a joint state of scheme `a`: FK from `seed`, xd = J^-1 qd and
// xdd = J^-1 (qdd - qdd0) with qdd0 the joint accelerations of (xd, xdd = 0).
template <class S>
Status motion_from_joints(const RPS3Model<S>& m, Actuation a, const Vec3<S>& q, const Vec3<S>& qd,
                          const Vec3<S>& qdd, const Vec3<S>& seed, RPS3Motion<S>& mo,
                          const ForwardOptions<S>& opt = {}, const Tolerances<S>& tol = {}) noexcept {
  mo = RPS3Motion<S>();
  if (!finite_state(q, qd, qdd)) return Status::NonFiniteInput;
  Status st = forward_kinematics(m, a, q, seed, mo.pose, opt, tol);
  if (!ok(st)) { mo = RPS3Motion<S>(); return st; }
  const Mat3<S>& Jinv = jacobian_inverse(mo.pose, a);
  const Vec3<S> xd = Jinv * qd;
  st = platform_motion(m, xd, Vec3<S>(Vec3<S>::Zero()), mo);
  if (ok(st)) {
    const Vec3<S> xdd = Jinv * (qdd - joint_accelerations(mo, a));
    st = platform_motion(m, xd, xdd, mo);  // ends in the finite test
  }
  if (!ok(st)) mo = RPS3Motion<S>();
  return st;
}

}  // namespace rps3
}  // namespace pardyn
