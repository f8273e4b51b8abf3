#pragma once
// Carpal Wrist position, velocity and acceleration analysis in closed form (docs/carpal.md).
// Leg i's midplane node m_i = b_i + l (-cos th e_i + sin th z) lies on the midplane
// N . x = h; the distal plate is the mirror image of the base through that plane. The
// independent "normal coordinates" s = (N_1, N_2, p_d) are the outputs of the source's
// Eq. 5.1; with h = p_d N_3 the closure of leg i is g_i(s, th_i) = N(s) . m_i(th_i) - h(s) = 0.
#include <cmath>

#include "pardyn/carpal/constraint_singularity.hpp"
#include "pardyn/carpal/params.hpp"
#include "pardyn/core/linear_solve.hpp"

namespace pardyn {
namespace carpal {

// max(1e-6, sqrt(eps)) (Tolerances::min_parallel): 1e-6 in double, sqrt(2^-23) = 3.45e-4 in
// float and its duals; a constant, no sqrt per default-constructed Tolerances.
template <class S>
S default_min_parallel() noexcept {
  return Eigen::NumTraits<S>::epsilon() > S(1e-12) ? S(3.4526698e-4) : S(1e-6);
}

// Thresholds below which a configuration is reported Singular.
template <class S>
struct Tolerances {
  S min_serial = S(1e-4);    // min_i |N . dm_i/dth_i| / l: a node moving within the midplane
  // Scale-free |det| of dg/ds: midplane nodes (nearly) collinear. At least sqrt(eps): the
  // virtual-work route solves with G_s for the rates and again for the acceleration bias, and
  // loses digits in h as the measure falls (docs/carpal.md, "Singularities"; derivatives_fuzz,
  // session 10, seed 16: the float prototype at a measure of 4.5e-6, accepted by 1e-6, gave
  // h - g 2.5 times too large; double keeps 1e-8 there, the Lagrangian 3e-6 in float).
  S min_parallel = default_min_parallel<S>();
  S min_normal_z = S(1e-6);  // N_3 (plunge undefined when the midplane contains the base normal)
  S min_constraint = S(1e-6);  // constraint_measure: the plate not held with the actuators locked
};

// Position-level quantities of one leg.
template <class S>
struct LegPose {
  S cos_theta = S(1), sin_theta = S(0);
  Vec3<S> node = Vec3<S>::Zero();     // m_i
  Vec3<S> arm = Vec3<S>::Zero();      // m_i - b_i, |arm| = l
  Vec3<S> tangent = Vec3<S>::Zero();  // dm_i/dth_i = u_i x arm
  S lever = S(0);                     // dg_i/dth_i = N . tangent (< 0 on the documented branch)
};

// A configuration. Tool-space coordinates (alpha, beta, plunge) of Eqs. 5.3-5.4, the
// midplane (normal, height), the distal plate, and the closure Jacobians.
template <class S>
struct CarpalPose {
  Vec3<S> theta = Vec3<S>::Zero();
  Vec3<S> normal = Vec3<S>::UnitZ();  // N, N_3 > 0
  S plunge = S(0);                    // p_d: the midplane meets the base normal at p_d z_B
  S height = S(0);                    // h = N . m_i = p_d N_3
  S alpha = S(0), beta = S(0);        // Eqs. 5.3-5.4; beta in [0, pi), alpha = 0 when beta = 0
  Vec3<S> centre = Vec3<S>::Zero();   // distal-plate centre 2 h N = p_d (z_B + z_D)
  Mat3<S> R = Mat3<S>::Identity();    // {D} in {B}: (I - 2 N N^T) diag(1, 1, -1)
  Vec3<S> distal_joints[3] = {Vec3<S>::Zero(), Vec3<S>::Zero(), Vec3<S>::Zero()};  // d_i, mirror of b_i
  LegPose<S> legs[3];
  Mat3<S> dN_ds = Mat3<S>::Zero();    // columns dN/ds_k
  Vec3<S> dh_ds = Vec3<S>::Zero();    // dh/ds
  Mat3<S> G_s = Mat3<S>::Zero();      // dg/ds, row i = leg i
  Mat3<S> G_s_inv = Mat3<S>::Zero();  // filled by factorize
  Mat3<S> J = Mat3<S>::Zero();        // ds/dth, the Jacobian of Eqs. 5.1-5.2 (filled by factorize)
  S serial_measure = S(0);            // min_i |lever_i| / l, in [0, 1]
  S parallel_measure = S(0);          // |det G_s| / prod of its column norms, in [0, 1]
  S constraint_measure = S(0);        // locked-actuator singularity (constraint_singularity.hpp), in [0, 1]
};

// Velocities and accelerations of the joints, of s, of the midplane and of the distal plate.
template <class S>
struct CarpalMotion {
  CarpalPose<S> pose;
  Vec3<S> thetad = Vec3<S>::Zero(), thetadd = Vec3<S>::Zero();
  Vec3<S> sd = Vec3<S>::Zero(), sdd = Vec3<S>::Zero();   // (N_1, N_2, p_d) rates
  Vec3<S> Nd = Vec3<S>::Zero(), Ndd = Vec3<S>::Zero();   // midplane normal
  S hd = S(0), hdd = S(0);                               // midplane height
  Vec3<S> omega = Vec3<S>::Zero(), omegad = Vec3<S>::Zero();          // distal plate: 2 N x Nd, 2 N x Ndd
  Vec3<S> centre_vel = Vec3<S>::Zero(), centre_acc = Vec3<S>::Zero();  // distal-plate centre
};

namespace detail {

template <class S> void zero_pose(CarpalPose<S>& pose) noexcept { pose = CarpalPose<S>(); }

// Leg vectors for a known angle (cos, sin) and midplane normal.
template <class S>
void fill_leg(const CarpalModel<S>& m, int i, const S& c, const S& s, const In3<S>& N, LegPose<S>& leg) noexcept {
  const S l = m.params().l;
  const In3<S>& e = m.e(i);
  leg.cos_theta = c;
  leg.sin_theta = s;
  leg.arm = Vec3<S>(-l * c * e.x(), -l * c * e.y(), l * s);
  leg.node = m.joint(i) + leg.arm;
  leg.tangent = Vec3<S>(l * s * e.x(), l * s * e.y(), l * c);
  leg.lever = N.dot(leg.tangent);
}

// Everything that follows from the midplane (N, p_d): tool-space angles, distal plate,
// derivatives with respect to s.
template <class S>
void fill_midplane(const CarpalModel<S>& m, const In3<S>& N, const S& plunge, CarpalPose<S>& pose) noexcept {
  using std::atan2;
  using std::sqrt;
  pose.normal = N;
  pose.plunge = plunge;
  pose.height = plunge * N.z();
  const S sigma = sqrt(N.x() * N.x() + N.y() * N.y());
  pose.alpha = sigma > S(0) ? atan2(N.y(), N.x()) : S(0);  // Eq. 5.3
  pose.beta = S(2) * atan2(sigma, N.z());                  // Eq. 5.4: sin(beta/2) = |(N_1, N_2)|
  const Mat3<S> Q = Mat3<S>::Identity() - S(2) * N * N.transpose();
  pose.R = Q;
  pose.R.col(2) = -Q.col(2);
  pose.centre = S(2) * pose.height * N;
  for (int i = 0; i < 3; ++i) pose.distal_joints[i] = pose.centre + Q * m.joint(i);
  const S r1 = N.x() / N.z(), r2 = N.y() / N.z();
  pose.dN_ds << S(1), S(0), S(0), S(0), S(1), S(0), -r1, -r2, S(0);
  pose.dh_ds = Vec3<S>(-plunge * r1, -plunge * r2, N.z());
}

template <class S>
void fill_closure(CarpalPose<S>& pose) noexcept {
  for (int i = 0; i < 3; ++i)
    pose.G_s.row(i) = (pose.legs[i].node.transpose() * pose.dN_ds) - pose.dh_ds.transpose();
}

// The last step of every Ok path of the position kernels, whatever the tolerances say (a
// negative min_normal_z switches the N_3 test off, not this one): p_d = h / N_3 and
// dN/ds = -N_{1,2} / N_3 overflow as N_3 -> 0, and a robot near the scalar's largest value
// overflows b + l. A pose that is not finite is reset and reported Singular (carpal_fuzz,
// docs/robustness.md).
template <class S>
Status finite_pose_or_reset(CarpalPose<S>& pose) noexcept {
  using pardyn::detail::all_finite;
  const bool finite = all_finite(pose.G_s) && all_finite(pose.dN_ds) && all_finite(pose.dh_ds) &&
                      all_finite(pose.centre) && all_finite(Vec3<S>(pose.plunge, pose.height, pose.alpha + pose.beta)) &&
                      all_finite(pose.distal_joints[0]) && all_finite(pose.distal_joints[1]) &&
                      all_finite(pose.distal_joints[2]) &&
                      all_finite(Vec3<S>(pose.legs[0].lever, pose.legs[1].lever, pose.legs[2].lever));
  if (finite) return Status::Ok;
  zero_pose(pose);
  return Status::Singular;
}

// Velocity-product term of the second time derivative of g_i (docs/carpal.md, "Accelerations"),
// in units of l: every length over l and the plunge rate as p_d' / l. Formed in metres, a tiny
// wrist's terms l thd^2 underflowed (derivatives_fuzz seed 13: a float wrist of l = 3.4e-38 m at
// thd ~ 3e-10 rad/s, l thd^2 ~ 3e-57, below float's subnormals), and with them the rotation of
// the distal plate that dominates its bias: h - g came out 1e6 times too small.
template <class S>
S closure_bias_per_length(const CarpalPose<S>& pose, int i, const In3<S>& Nd, const S& pd_per_l, const S& thetad,
                          const S& inv_l) noexcept {
  const LegPose<S>& leg = pose.legs[i];
  const S kappa = -Nd.squaredNorm() / pose.normal.z();  // d^2 N_3/dt^2 at zero s acceleration
  return kappa * ((leg.node.z() - pose.plunge) * inv_l) + S(2) * thetad * Nd.dot(leg.tangent * inv_l) -
         thetad * thetad * pose.normal.dot(leg.arm * inv_l) - S(2) * pd_per_l * Nd.z();
}

}  // namespace detail

// Midplane normal of tool-space pointing angles: N = (c_a sin(b/2), s_a sin(b/2), cos(b/2)).
template <class S>
Vec3<S> normal_from_pointing(const S& alpha, const S& beta) noexcept {
  using std::cos;
  using std::sin;
  const S sh = sin(beta / S(2));
  return Vec3<S>(cos(alpha) * sh, sin(alpha) * sh, cos(beta / S(2)));
}

// Inverse kinematics from the midplane normal N (normalized here; N_3 > 0 required) and
// the plunge. Leg i: A cos th + B sin th = C with A = -l N.e_i, B = l N_3, C = h - b N.e_i;
// the branch th = atan2(B, A) + atan2(D, C), D = sqrt(A^2 + B^2 - C^2) >= 0, puts the
// node outside the base joint circle at the home pose (th > 90 deg) and gives th in (0, 2 pi).
template <class S>
Status inverse_kinematics_normal(const CarpalModel<S>& m, const In3<S>& normal, const S& plunge,
                                 CarpalPose<S>& pose) noexcept {
  using std::atan2;
  using std::sqrt;
  if (!pardyn::detail::all_finite(normal) || !pardyn::detail::is_finite(plunge)) {
    detail::zero_pose(pose);
    return Status::NonFiniteInput;
  }
  const S n = normal.norm();
  if (!(n > S(0)) || !(normal.z() > S(0))) { detail::zero_pose(pose); return Status::Unreachable; }
  const Vec3<S> N = normal / n;
  const auto& q = m.params();
  // In units of l (A, B, C divided by l): A^2 + B^2 = (N.e_i)^2 + N_3^2 <= 1, where l^2
  // overflowed for a float leg above ~1e19 m (a NaN leg returned Ok).
  // (Divisions: 1 / l overflows for a denormal l.)
  const S b_l = q.b / q.l, h_l = plunge * N.z() / q.l;
  for (int i = 0; i < 3; ++i) {
    const S ne = N.dot(m.e(i));
    const S A = -ne, B = N.z(), C = h_l - b_l * ne;
    const S rho2 = A * A + B * B;
    const S disc = rho2 - C * C;
    if (!(disc >= S(0))) { detail::zero_pose(pose); return Status::Unreachable; }
    const S D = sqrt(disc);
    pose.theta(i) = atan2(B, A) + atan2(D, C);
    detail::fill_leg(m, i, (A * C - B * D) / rho2, (B * C + A * D) / rho2, N, pose.legs[i]);
  }
  detail::fill_midplane(m, N, plunge, pose);
  detail::fill_closure(pose);
  return detail::finite_pose_or_reset(pose);
}

// Inverse kinematics from tool-space coordinates x = (alpha, beta, p_d); beta may be signed.
template <class S>
Status inverse_kinematics(const CarpalModel<S>& m, const In3<S>& x, CarpalPose<S>& pose) noexcept {
  if (!pardyn::detail::all_finite(x)) { detail::zero_pose(pose); return Status::NonFiniteInput; }
  return inverse_kinematics_normal(m, normal_from_pointing(x(0), x(1)), x(2), pose);
}

template <class S>
Status inverse_kinematics(const CarpalModel<S>& m, const In3<S>& x, Vec3<S>& theta) noexcept {
  CarpalPose<S> pose;
  const Status st = inverse_kinematics(m, x, pose);
  theta = pose.theta;
  return st;
}

// Forward kinematics: the midplane through the three nodes, N = (m_2 - m_1) x (m_3 - m_2)
// normalized with N_3 > 0, h = N . m_1, p_d = h / N_3.
template <class S>
Status forward_kinematics(const CarpalModel<S>& m, const In3<S>& theta, CarpalPose<S>& pose,
                          const Tolerances<S>& tol = {}) noexcept {
  using std::cos;
  using std::sin;
  using std::sqrt;
  if (!pardyn::detail::all_finite(theta)) { detail::zero_pose(pose); return Status::NonFiniteInput; }
  S c[3], s[3];
  Vec3<S> node[3];
  // The nodes in units of u = max(l, b), as the Delta's FK works in units of its triangle:
  // |a|^2 |b|^2 is a fourth power of lengths and overflowed for a float leg of 1.6e19 m
  // (carpal_fuzz); in units of u every term is O(1) whatever the robot's size.
  const auto& q = m.params();
  const S u = q.l > q.b ? q.l : q.b, l_u = q.l / u, b_u = q.b / u;  // (1 / u overflows for a denormal u)
  for (int i = 0; i < 3; ++i) {
    c[i] = cos(theta(i));
    s[i] = sin(theta(i));
    node[i] = Vec3<S>((b_u - l_u * c[i]) * m.e(i).x(), (b_u - l_u * c[i]) * m.e(i).y(), l_u * s[i]);
  }
  const Vec3<S> a = node[1] - node[0], b = node[2] - node[1];
  Vec3<S> n = a.cross(b);
  const S a2 = a.squaredNorm(), b2 = b.squaredNorm(), c2 = (a + b).squaredNorm();
  const S n2 = n.squaredNorm(), scale = a2 * b2;
  // Two nodes that coincide to rounding (an edge within 8 eps of the robot's size: e.g.
  // every node on the base normal) span no plane; otherwise the nodes must not be collinear.
  // Collinear: sin^2 of the angle between the edges below max(1e-12, eps). The normal's
  // relative error is about eps / sin, so in float the double's 1e-6 would let a normal off by
  // 10 % through (campaign of 2026-12-17: float l = 1.6e19, theta_2 = -7.5e35, midplane residual
  // 5e-3 of the robot's size); sqrt(eps) keeps it near 3e-4.
  const S eps = S(Eigen::NumTraits<S>::epsilon()), min_edge2 = S(64) * eps * eps;
  const S min_sin2 = eps > S(1e-12) ? eps : S(1e-12);
  if (!(a2 > min_edge2) || !(b2 > min_edge2) || !(c2 > min_edge2) || !(n2 > min_sin2 * scale)) {
    detail::zero_pose(pose);
    return Status::Singular;
  }
  n /= sqrt(n2);
  if (n.z() < S(0)) n = -n;
  if (!(n.z() > tol.min_normal_z)) { detail::zero_pose(pose); return Status::Singular; }
  const S h = u * ((n.dot(node[0]) + n.dot(node[1]) + n.dot(node[2])) / S(3));
  for (int i = 0; i < 3; ++i) detail::fill_leg(m, i, c[i], s[i], n, pose.legs[i]);
  detail::fill_midplane(m, n, h / n.z(), pose);
  detail::fill_closure(pose);
  pose.theta = theta;
  // Ok ends in the finite test whatever the tolerances: with min_normal_z < 0 a midplane
  // containing the base normal (N_3 = 0) gave Ok with p_d = h / 0 and a NaN centre.
  return detail::finite_pose_or_reset(pose);
}

template <class S>
Status forward_kinematics(const CarpalModel<S>& m, const In3<S>& theta, Vec3<S>& x) noexcept {
  CarpalPose<S> pose;
  const Status st = forward_kinematics(m, theta, pose);
  x = Vec3<S>(pose.alpha, pose.beta, pose.plunge);
  if (!ok(st)) x.setZero();
  return st;
}

// Singularity measures, G_s^-1 and the Jacobian J = ds/dth = -G_s^-1 diag(lever) (Eq. 5.2).
template <class S>
Status factorize(const CarpalModel<S>& m, CarpalPose<S>& pose, const Tolerances<S>& tol = {}) noexcept {
  S lo = S(1);
  for (int i = 0; i < 3; ++i) {
    const S v = pardyn::detail::abs_value(pose.legs[i].lever) / m.params().l;
    if (v < lo) lo = v;
  }
  pose.serial_measure = lo;
  pose.constraint_measure = constraint_measure(pose, m.params().l);
  S scaled_det = S(0);
  const Status par = pardyn::detail::inverse3(pose.G_s, tol.min_parallel, pose.G_s_inv, scaled_det);
  pose.parallel_measure = pardyn::detail::abs_value(scaled_det);
  if (!ok(par)) { pose.J.setZero(); return par; }
  for (int i = 0; i < 3; ++i) pose.J.col(i) = -pose.G_s_inv.col(i) * pose.legs[i].lever;
  // A finite G_s^-1 times a lever of a huge robot can still overflow.
  if (!pardyn::detail::all_finite(pose.J)) { pose.J.setZero(); return Status::Singular; }
  // !(x >= tol) also refuses a NaN measure or tolerance.
  if (!(lo >= tol.min_serial) || !(pose.normal.z() > tol.min_normal_z) ||
      !(pose.constraint_measure >= tol.min_constraint))
    return Status::Singular;
  return Status::Ok;
}

// The one number to watch near singular poses: min(serial, parallel, constraint) in [0, 1].
template <class S>
S singularity_measure(const CarpalPose<S>& pose) noexcept {
  const S sp = pose.serial_measure < pose.parallel_measure ? pose.serial_measure : pose.parallel_measure;
  return sp < pose.constraint_measure ? sp : pose.constraint_measure;
}

template <class S>
Status jacobian(const CarpalModel<S>& m, const In3<S>& theta, Mat3<S>& J, const Tolerances<S>& tol = {}) noexcept {
  CarpalPose<S> pose;
  Status st = forward_kinematics(m, theta, pose, tol);
  if (ok(st)) st = factorize(m, pose, tol);
  if (!ok(st)) { J.setZero(); return st; }
  J = pose.J;
  return Status::Ok;
}

// sd = J thd (Eq. 5.1).
template <class S>
void normal_velocity(const CarpalPose<S>& pose, const In3<S>& thetad, Vec3<S>& sd) noexcept {
  sd = pose.J * thetad;
}

// thd_i = -(G_s sd)_i / lever_i: the inverse velocity problem is diagonal. In units of l, as
// normal_acceleration: G_s sd ~ l thd underflowed in float for a wrist of 3.4e-38 m.
template <class S>
void joint_velocity(const CarpalPose<S>& pose, const S& l, const In3<S>& sd, Vec3<S>& thetad) noexcept {
  const S inv_l = S(1) / l;
  const Vec3<S> r = (pose.G_s * inv_l) * sd;
  for (int i = 0; i < 3; ++i) thetad(i) = -r(i) / (pose.legs[i].lever * inv_l);
}

// G_s sdd + diag(lever) thdd + gamma = 0, gamma the velocity-product term, solved in units of
// the leg length l (closure_bias_per_length): sdd = -(l G_s^-1) (rhs / l). sd must be J thd; its
// plunge rate p_d' = l (J / l) thd is taken from thd as p_d' / l, which does not underflow where
// p_d' itself does (a wrist of 3.4e-38 m in float).
template <class S>
void normal_acceleration(const CarpalPose<S>& pose, const S& l, const In3<S>& sd, const In3<S>& thetad,
                         const In3<S>& thetadd, Vec3<S>& sdd) noexcept {
  const S inv_l = S(1) / l;
  const Vec3<S> Nd = pose.dN_ds * sd;
  Vec3<S> lever_per_l;
  S pd_per_l = S(0);
  for (int i = 0; i < 3; ++i) {
    lever_per_l(i) = pose.legs[i].lever * inv_l;
    pd_per_l -= pose.G_s_inv(2, i) * lever_per_l(i) * thetad(i);  // (J / l) thd, J = -G_s^-1 diag(lever)
  }
  Vec3<S> rhs;
  for (int i = 0; i < 3; ++i)
    rhs(i) = lever_per_l(i) * thetadd(i) + detail::closure_bias_per_length(pose, i, Nd, pd_per_l, thetad(i), inv_l);
  sdd = -((pose.G_s_inv * l) * rhs);
}

// The inverse problem, in units of l as above: thdd_i = -((G_s / l) sdd + gamma / l)_i / (lever_i / l).
template <class S>
void joint_acceleration(const CarpalPose<S>& pose, const S& l, const In3<S>& sd, const In3<S>& sdd,
                        const In3<S>& thetad, Vec3<S>& thetadd) noexcept {
  const S inv_l = S(1) / l;
  const Vec3<S> Nd = pose.dN_ds * sd;
  const Vec3<S> r = (pose.G_s * inv_l) * sdd;
  const S pd_per_l = sd.z() * inv_l;
  for (int i = 0; i < 3; ++i)
    thetadd(i) = -(r(i) + detail::closure_bias_per_length(pose, i, Nd, pd_per_l, thetad(i), inv_l)) /
                 (pose.legs[i].lever * inv_l);
}

// Tool-space rates (alpha, beta, p_d) to s rates; defined for every beta (signed).
template <class S>
void normal_rates_from_tool(const In3<S>& x, const In3<S>& xd, const In3<S>& xdd, Vec3<S>& sd,
                            Vec3<S>& sdd) noexcept {
  using std::cos;
  using std::sin;
  const S ca = cos(x(0)), sa = sin(x(0)), sh = sin(x(1) / S(2)), ch = cos(x(1) / S(2));
  const S ad = xd(0), bd = xd(1);
  sd = Vec3<S>(-sa * sh * ad + ca * ch * bd / S(2), ca * sh * ad + sa * ch * bd / S(2), xd(2));
  const S w = ad * ad + bd * bd / S(4);
  sdd = Vec3<S>(-sa * sh * xdd(0) + ca * ch * xdd(1) / S(2) - ca * sh * w - sa * ch * ad * bd,
                ca * sh * xdd(0) + sa * ch * xdd(1) / S(2) - sa * sh * w + ca * ch * ad * bd, xdd(2));
}

// The inverse: Singular at beta = 0 where alpha is undefined (Eqs. 5.22-5.23, corrected).
template <class S>
Status tool_rates_from_normal(const CarpalPose<S>& pose, const In3<S>& sd, const In3<S>& sdd, Vec3<S>& xd,
                              Vec3<S>& xdd, const S& min_sin_half_beta = S(1e-6)) noexcept {
  using std::cos;
  using std::sin;
  const S ca = cos(pose.alpha), sa = sin(pose.alpha), sh = sin(pose.beta / S(2)), ch = cos(pose.beta / S(2));
  if (!(sh > min_sin_half_beta) || !(ch > S(0))) { xd.setZero(); xdd.setZero(); return Status::Singular; }
  // [N1d; N2d] = A [ad; bd], A = [[-sa sh, ca ch/2], [ca sh, sa ch/2]], det A = -sh ch / 2.
  const S ad = (-sa * sd(0) + ca * sd(1)) / sh;
  const S bd = S(2) * (ca * sd(0) + sa * sd(1)) / ch;
  const S w = ad * ad + bd * bd / S(4);
  const S r1 = sdd(0) + ca * sh * w + sa * ch * ad * bd;
  const S r2 = sdd(1) + sa * sh * w - ca * ch * ad * bd;
  xd = Vec3<S>(ad, bd, sd(2));
  xdd = Vec3<S>((-sa * r1 + ca * r2) / sh, S(2) * (ca * r1 + sa * r2) / ch, sdd(2));
  return Status::Ok;
}

// Midplane and distal-plate motion once s, sd, sdd are known (docs/carpal.md, "Distal plate").
template <class S>
void plate_motion(CarpalMotion<S>& mo) noexcept {
  const CarpalPose<S>& P = mo.pose;
  const In3<S>& N = P.normal;
  mo.Nd = P.dN_ds * mo.sd;
  const S kappa = -mo.Nd.squaredNorm() / N.z();
  mo.Ndd = P.dN_ds * mo.sdd + Vec3<S>(S(0), S(0), kappa);
  mo.hd = P.dh_ds.dot(mo.sd);
  mo.hdd = P.dh_ds.dot(mo.sdd) + S(2) * mo.sd.z() * mo.Nd.z() + P.plunge * kappa;
  mo.omega = S(2) * N.cross(mo.Nd);
  mo.omegad = S(2) * N.cross(mo.Ndd);
  mo.centre_vel = S(2) * (mo.hd * N + P.height * mo.Nd);
  mo.centre_acc = S(2) * (mo.hdd * N + S(2) * mo.hd * mo.Nd + P.height * mo.Ndd);
}

template <class S>
bool finite_state(const Vec3<S>& a, const Vec3<S>& b, const Vec3<S>& c) noexcept {
  return pardyn::detail::all_finite(a) && pardyn::detail::all_finite(b) && pardyn::detail::all_finite(c);
}

// Full motion from a joint state (th, thd, thdd).
// Finite inputs can still overflow (huge rates): a non-finite motion is reset and reported
// as NonFiniteInput, never returned as Ok (docs/robustness.md).
template <class S>
Status finite_or_reset(CarpalMotion<S>& mo) noexcept {
  const S sum = mo.thetad.sum() + mo.thetadd.sum() + mo.sd.sum() + mo.sdd.sum() + mo.Nd.sum() + mo.Ndd.sum() + mo.hd +
                mo.hdd + mo.omega.sum() + mo.omegad.sum() + mo.centre_vel.sum() + mo.centre_acc.sum();
  if (pardyn::detail::is_finite(sum)) return Status::Ok;
  mo = CarpalMotion<S>();
  return Status::NonFiniteInput;
}

template <class S>
Status motion_from_joints(const CarpalModel<S>& m, const In3<S>& theta, const In3<S>& thetad,
                          const In3<S>& thetadd, CarpalMotion<S>& mo, const Tolerances<S>& tol = {}) noexcept {
  mo = CarpalMotion<S>();
  if (!finite_state(theta, thetad, thetadd)) return Status::NonFiniteInput;
  Status st = forward_kinematics(m, theta, mo.pose, tol);
  if (ok(st)) st = factorize(m, mo.pose, tol);
  if (!ok(st)) { mo = CarpalMotion<S>(); return st; }
  mo.thetad = thetad;
  mo.thetadd = thetadd;
  normal_velocity(mo.pose, thetad, mo.sd);
  normal_acceleration(mo.pose, m.params().l, mo.sd, thetad, thetadd, mo.sdd);
  plate_motion(mo);
  return finite_or_reset(mo);
}

// Full motion from a tool-space state x = (alpha, beta, p_d) and its rates.
template <class S>
Status motion_from_tool(const CarpalModel<S>& m, const In3<S>& x, const In3<S>& xd, const In3<S>& xdd,
                        CarpalMotion<S>& mo, const Tolerances<S>& tol = {}) noexcept {
  mo = CarpalMotion<S>();
  if (!finite_state(x, xd, xdd)) return Status::NonFiniteInput;
  Status st = inverse_kinematics(m, x, mo.pose);
  if (ok(st)) st = factorize(m, mo.pose, tol);
  if (!ok(st)) { mo = CarpalMotion<S>(); return st; }
  normal_rates_from_tool(x, xd, xdd, mo.sd, mo.sdd);
  joint_velocity(mo.pose, m.params().l, mo.sd, mo.thetad);
  joint_acceleration(mo.pose, m.params().l, mo.sd, mo.sdd, mo.thetad, mo.thetadd);
  plate_motion(mo);
  return finite_or_reset(mo);
}

}  // namespace carpal
}  // namespace pardyn
