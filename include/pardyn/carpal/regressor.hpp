#pragma once
// The Carpal Wrist's dynamic regressor: tau = Y(state) pi, linear in the standard parameter
// vector pi (docs/identification.md, "Carpal Wrist"). Per leg i:
//   Jb_i  = I_axis + m com^2 (base leg)     [kg m^2] base leg's inertia about its actuated axis u_i
//   mcb_i = m com (base leg)                [kg m]   its first moment along the leg from b_i
//   mn_i                                    [kg]     midplane bearing (node) mass
//   md_i                                    [kg]     distal leg mass
//   mcd_i = m com (distal leg)              [kg m]   its first moment along the leg from d_i
//   Jda_i = I_along (distal)                [kg m^2] its inertia about the leg line
//   Jdu_i = I_axis + m com^2 (distal)       [kg m^2] about its plate revolute axis through d_i
//   Jdn_i = I_normal + m com^2 (distal)     [kg m^2] about the third triad axis through d_i
//   Ir_i                                    [kg m^2] rotor + reflected gearbox inertia of actuator i
// then the tool (distal plate and payload) as a rigid body about the distal-plate centre, in
// {D}: mt [kg], first moments mt c = (mtx, mty, mtz) [kg m], inertia about the plate centre
// (Ixx, Ixy, Ixz, Iyy, Iyz, Izz) [kg m^2] = tool_inertia + mt (|c|^2 I - c c^T); then per
// actuator j: fv_j [N m s/rad], fc_j [N m], f0_j [N m].
// The columns are virtual_work.hpp's generalized forces with unit parameters, split by the
// power of the distance along the leg (a body point at c along the leg moves linearly in c),
// and mapped by tau = E_th + J^T E_s.
#include "pardyn/carpal/dynamics.hpp"
#include "pardyn/core/identification.hpp"

namespace pardyn {
namespace carpal {

constexpr int kLegParams = 9;                                     // Jb, mcb, mn, md, mcd, Jda, Jdu, Jdn, Ir
constexpr int kPlatformBegin = 3 * kLegParams;                    // 27: mt, mtx, mty, mtz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz
constexpr int kPlatformParams = 10;
constexpr int kFrictionBegin = kPlatformBegin + kPlatformParams;  // 37
constexpr int kInertialParams = kFrictionBegin;
constexpr int kParams = kFrictionBegin + 9;                       // 46

enum class LegParam : int { Jb = 0, mcb = 1, mn = 2, md = 3, mcd = 4, Jda = 5, Jdu = 6, Jdn = 7, Ir = 8 };
constexpr int leg_param(int leg, LegParam k) noexcept { return kLegParams * leg + static_cast<int>(k); }
// Bits of parameter k of all three legs.
constexpr ParameterMask leg_bits(LegParam k) noexcept { return pardyn::detail::leg_bits<kLegParams>(static_cast<int>(k)); }

template <class S> using ParameterVector = Eigen::Matrix<S, kParams, 1>;
template <class S> using Regressor = Eigen::Matrix<S, 3, kParams>;

inline const char* parameter_name(int i) noexcept {
  static constexpr const char* kNames[kParams] = {
      "Jb_0", "mcb_0", "mn_0", "md_0", "mcd_0", "Jda_0", "Jdu_0", "Jdn_0", "Ir_0",
      "Jb_1", "mcb_1", "mn_1", "md_1", "mcd_1", "Jda_1", "Jdu_1", "Jdn_1", "Ir_1",
      "Jb_2", "mcb_2", "mn_2", "md_2", "mcd_2", "Jda_2", "Jdu_2", "Jdn_2", "Ir_2",
      "mt", "mtx", "mty", "mtz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz",
      "fv_0", "fc_0", "f0_0", "fv_1", "fc_1", "f0_1", "fv_2", "fc_2", "f0_2"};
  return i >= 0 && i < kParams ? kNames[i] : nullptr;
}

inline const char* parameter_unit(int i) noexcept {
  if (i < 0 || i >= kParams) return nullptr;
  if (i >= kFrictionBegin) return (i - kFrictionBegin) % 3 == 0 ? "N m s/rad" : "N m";
  if (i >= kPlatformBegin) {
    const int k = i - kPlatformBegin;
    return k == 0 ? "kg" : (k < 4 ? "kg m" : "kg m^2");
  }
  static constexpr const char* kLeg[kLegParams] = {"kg m^2", "kg m", "kg", "kg", "kg m", "kg m^2", "kg m^2", "kg m^2", "kg m^2"};
  return kLeg[i % kLegParams];
}

namespace detail {
// (xx, xy, xz, yy, yz, zz) of a symmetric tensor.
constexpr int kTensorRow[6] = {0, 0, 0, 1, 1, 2}, kTensorCol[6] = {0, 1, 2, 1, 2, 2};
}  // namespace detail

template <class S>
Status parameters(const CarpalModel<S>& m, ParameterVector<S>& pi) noexcept {
  const auto& q = m.params();
  pi.setZero();
  const LegInertia<S>&B = q.base_leg, &D = q.distal_leg;
  for (int i = 0; i < 3; ++i) {
    pi(leg_param(i, LegParam::Jb)) = B.inertia(1) + B.mass * B.com * B.com;
    pi(leg_param(i, LegParam::mcb)) = B.mass * B.com;
    pi(leg_param(i, LegParam::mn)) = q.node_mass;
    pi(leg_param(i, LegParam::md)) = D.mass;
    pi(leg_param(i, LegParam::mcd)) = D.mass * D.com;
    pi(leg_param(i, LegParam::Jda)) = D.inertia(0);
    pi(leg_param(i, LegParam::Jdu)) = D.inertia(1) + D.mass * D.com * D.com;
    pi(leg_param(i, LegParam::Jdn)) = D.inertia(2) + D.mass * D.com * D.com;
    pi(leg_param(i, LegParam::Ir)) = q.rotor_inertia;
  }
  const S mt = q.tool_mass;
  const Vec3<S>& c = q.tool_com;
  const Mat3<S> Io = q.tool_inertia + mt * (c.squaredNorm() * Mat3<S>::Identity() - c * c.transpose());
  pi(kPlatformBegin) = mt;
  for (int k = 0; k < 3; ++k) pi(kPlatformBegin + 1 + k) = mt * c(k);
  for (int k = 0; k < 6; ++k) pi(kPlatformBegin + 4 + k) = Io(detail::kTensorRow[k], detail::kTensorCol[k]);
  return pardyn::detail::finite_parameters_or_zero(pi);
}

// The model of a parameter vector where it maps onto one: equal legs (within leg_tolerance,
// relative; their mean), no friction, physical values. The base leg's mass and its moments
// about the leg line and the normal (not in the torques) come from `base`; com = mcb / mass,
// I_axis = Jb - mass com^2; the distal leg: com = mcd / md, inertia (Jda, Jdu - md com^2,
// Jdn - md com^2); the tool: tool_com = (mt c) / mt, tool_inertia = I - mt (|c|^2 I - c c^T).
// A group equal to the base's own parameters keeps the base's numbers bit for bit. Otherwise
// InvalidParameters (NonFiniteInput for a NaN), `out` unchanged, the bits in *unmapped.
template <class S>
Status from_parameters(const ParameterVector<S>& pi, const CarpalModel<S>& base, CarpalModel<S>& out,
                       ParameterMask* unmapped = nullptr, const S& leg_tolerance = S(0)) noexcept {
  if (!pardyn::detail::finite_parameters(pi, unmapped)) return Status::NonFiniteInput;
  ParameterMask bad = pardyn::detail::nonzero_friction<S>(pi, kFrictionBegin);
  S v[kLegParams];
  bad |= pardyn::detail::common_leg_values(pi, leg_tolerance, v);
  CarpalParams<S> q = base.params();
  ParameterVector<S> own;
  parameters(base, own);
  auto same = [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k)
      if (!(v[k] == own(k))) return false;
    return true;
  };
  // Base leg (group Jb, mcb) with the base's mass.
  if (!same(0, 2)) {
    LegInertia<S>& B = q.base_leg;
    if (B.mass > S(0)) B.com = v[1] / B.mass;
    else if (!(v[1] == S(0))) bad |= leg_bits(LegParam::mcb);
    B.inertia(1) = v[0] - B.mass * B.com * B.com;
  }
  q.node_mass = v[2];
  // Distal leg (group md, mcd, Jda, Jdu, Jdn).
  if (!same(3, 8)) {
    LegInertia<S>& D = q.distal_leg;
    D.mass = v[3];
    if (v[3] > S(0)) D.com = v[4] / v[3];
    else if (!(v[4] == S(0))) bad |= leg_bits(LegParam::mcd);
    const S mc2 = D.mass * D.com * D.com;
    D.inertia = Vec3<S>(v[5], v[6] - mc2, v[7] - mc2);
  }
  q.rotor_inertia = v[8];
  // Tool.
  const int P = kPlatformBegin;
  bool tool_same = true;
  for (int k = P; k < P + kPlatformParams; ++k) tool_same = tool_same && pi(k) == own(k);
  if (!tool_same) {
    const S mt = pi(P);
    const Vec3<S> mc(pi(P + 1), pi(P + 2), pi(P + 3));
    q.tool_mass = mt;
    if (mt > S(0)) q.tool_com = mc / mt;
    else if (!mc.isZero(S(0))) bad |= parameter_bit(P + 1) | parameter_bit(P + 2) | parameter_bit(P + 3);
    else q.tool_com.setZero();
    Mat3<S> Io;
    for (int k = 0; k < 6; ++k) {
      Io(detail::kTensorRow[k], detail::kTensorCol[k]) = pi(P + 4 + k);
      Io(detail::kTensorCol[k], detail::kTensorRow[k]) = pi(P + 4 + k);
    }
    const Vec3<S>& c = q.tool_com;
    q.tool_inertia = Io - mt * (c.squaredNorm() * Mat3<S>::Identity() - c * c.transpose());
  }
  if (bad == 0) {
    if (pardyn::detail::create_mapped<ParameterVector<S>>(q, out)) return Status::Ok;
    bad = parameter_bit(kInertialParams) - 1;  // the model refused the set as a whole (a mass < 0, a non-physical tensor), or its parameters overflow
  }
  if (unmapped) *unmapped = bad;
  return Status::InvalidParameters;
}

namespace detail {

template <class S>
void fill_regressor(const CarpalModel<S>& m, const CarpalMotion<S>& mo, Regressor<S>& Y) noexcept {
  const CarpalParams<S>& q = m.params();
  const CarpalPose<S>& P = mo.pose;
  const Vec3<S>& N = P.normal;
  const Vec3<S>& g = m.gravity();
  const S h = P.height, l = q.l, inv_l = S(1) / q.l;
  const auto JT = P.J.transpose();  // an expression on the pose's J: no copy
  Vec3<S> Nk[3], wk[3], vk0[3];
  for (int k = 0; k < 3; ++k) {
    Nk[k] = P.dN_ds.col(k);
    wk[k] = S(2) * N.cross(Nk[k]);
    vk0[k] = S(2) * (P.dh_ds(k) * N + h * Nk[k]);  // partial velocity of the plate centre
  }
  // E_s of a force F at a point moving with partials v_k and a moment n on the plate's w_k.
  auto Es = [&](const Vec3<S> (&v)[3], const Vec3<S>& F, const Vec3<S>& n) {
    return Vec3<S>(v[0].dot(F) + wk[0].dot(n), v[1].dot(F) + wk[1].dot(n), v[2].dot(F) + wk[2].dot(n));
  };
  Y.setZero();
  // Tool, about the plate centre in {D}.
  {
    const Vec3<S>& w = mo.omega;
    const Vec3<S>& wd = mo.omegad;
    const Vec3<S> acc = mo.centre_acc - g;
    const int B = kPlatformBegin;
    const Vec3<S> zero = Vec3<S>::Zero();
    Y.col(B) = JT * Es(vk0, acc, zero);
    for (int k = 0; k < 3; ++k) {
      const Vec3<S> rho = P.R.col(k);  // unit first moment along {D}'s axis k
      const Vec3<S> F = wd.cross(rho) + w.cross(w.cross(rho));
      const Vec3<S> n = rho.cross(acc);
      Y.col(B + 1 + k) = JT * Es(vk0, F, n);
    }
    const Vec3<S> w_D = P.R.transpose() * w, wd_D = P.R.transpose() * wd;
    for (int k = 0; k < 6; ++k) {
      const int r = kTensorRow[k], c = kTensorCol[k];
      Vec3<S> Ewd = Vec3<S>::Zero(), Ew = Vec3<S>::Zero();
      Ewd(r) += wd_D(c);
      Ew(r) += w_D(c);
      if (r != c) {
        Ewd(c) += wd_D(r);
        Ew(c) += w_D(r);
      }
      const Vec3<S> n = P.R * Vec3<S>(Ewd + w_D.cross(Ew));
      Y.col(B + 4 + k) = JT * Es(vk0, zero, n);
    }
  }
  const Mat3<S> Q = Mat3<S>::Identity() - S(2) * N * N.transpose();
  const Mat3<S> Qd = -S(2) * (mo.Nd * N.transpose() + N * mo.Nd.transpose());
  const Mat3<S> Qdd = -S(2) * (mo.Ndd * N.transpose() + S(2) * mo.Nd * mo.Nd.transpose() + N * mo.Ndd.transpose());
  for (int i = 0; i < 3; ++i) {
    const LegPose<S>& leg = P.legs[i];
    const S td = mo.thetad(i), tdd = mo.thetadd(i);
    const Vec3<S>& u = m.u(i);
    const Vec3<S> along = leg.arm * inv_l;
    const Vec3<S> third = along.cross(u);
    const Vec3<S> node_acc = leg.tangent * tdd - leg.arm * (td * td);
    const S tg = leg.tangent.dot(g);
    const int b = kLegParams * i;
    // Base leg, node and rotor act on E_th(i) only.
    Y(i, b + 0) = tdd;
    Y(i, b + 1) = -tg * inv_l;
    Y(i, b + 2) = l * l * tdd - tg;
    Y(i, b + 8) = tdd;
    // Distal leg: the point at c along the leg, r(c) = b_i + c along, mirrored: its
    // acceleration a0 + c a1, partials vk0 + c vk1 (s) and c Q t / l (th).
    const Vec3<S>& r0 = m.joint(i);
    const Vec3<S> a0 = Qdd * r0 + mo.centre_acc - g;
    const Vec3<S> a1 = Qdd * along + S(2) * (Qd * leg.tangent) * (td * inv_l) + Q * node_acc * inv_l;
    Vec3<S> vd0[3], vd1[3];
    for (int k = 0; k < 3; ++k) {
      vd0[k] = -S(2) * (Nk[k] * N.dot(r0) + N * Nk[k].dot(r0)) + vk0[k];
      vd1[k] = -S(2) * (Nk[k] * N.dot(along) + N * Nk[k].dot(along));
    }
    const Vec3<S> Qt = Q * leg.tangent * inv_l;
    const Vec3<S> zero = Vec3<S>::Zero();
    // md: the c^0 terms; mcd: the c^1 terms (the c^2 terms belong to Jdu + Jdn).
    Vec3<S> col = JT * Es(vd0, a0, zero);
    Y.col(b + 3) = col;
    col = JT * Vec3<S>(vd1[0].dot(a0) + vd0[0].dot(a1), vd1[1].dot(a0) + vd0[1].dot(a1), vd1[2].dot(a0) + vd0[2].dot(a1));
    col(i) += Qt.dot(a0);
    Y.col(b + 4) = col;
    // Rotation: w = omega - Q u td, alpha = omegad - Qd u td - Q u tdd; unit moments about each
    // mirrored triad axis.
    const Vec3<S> Qu = Q * u;
    const Vec3<S> w = mo.omega - Qu * td;
    const Vec3<S> alpha = mo.omegad - (Qd * u) * td - Qu * tdd;
    const Vec3<S> axes[3] = {Q * along, Qu, Q * third};
    for (int k = 0; k < 3; ++k) {
      const Vec3<S>& e = axes[k];
      const Vec3<S> n = e * e.dot(alpha) + w.cross(e * e.dot(w));
      col = JT * Es(vd0, zero, n);
      col(i) -= Qu.dot(n);
      Y.col(b + 5 + k) = col;
    }
  }
  pardyn::detail::friction_columns(mo.thetad, kFrictionBegin, Y);
}

}  // namespace detail

// Y at a tool-space state x = (alpha, beta, p_d) and its rates: the statuses of
// inverse_dynamics (motion_from_tool); Y zeroed on failure.
template <class S>
Status regressor(const CarpalModel<S>& m, const In3<S>& x, const In3<S>& xd, const In3<S>& xdd, Regressor<S>& Y,
                 const DynamicsOptions<S>& opt = {}) noexcept {
  Y.setZero();
  CarpalMotion<S> mo;
  const Status st = motion_from_tool(m, x, xd, xdd, mo, opt.tol);
  if (!ok(st)) return st;
  detail::fill_regressor(m, mo, Y);
  return pardyn::detail::finite_or_zero(Y);
}

// Y at a joint state: forward kinematics + factorize and the statuses of inverse_dynamics_joint.
template <class S>
Status regressor_joint(const CarpalModel<S>& m, const In3<S>& theta, const In3<S>& thetad, const In3<S>& thetadd,
                       Regressor<S>& Y, const DynamicsOptions<S>& opt = {}) noexcept {
  Y.setZero();
  CarpalMotion<S> mo;
  Status st = configure_checked<CarpalTraits<S>>(m, theta, mo.pose, opt);
  if (ok(st) && !(pardyn::detail::all_finite(thetad) && pardyn::detail::all_finite(thetadd))) st = Status::NonFiniteInput;
  if (!ok(st)) return st;
  mo.thetad = thetad;
  mo.thetadd = thetadd;
  normal_velocity(mo.pose, thetad, mo.sd);
  normal_acceleration(mo.pose, m.params().l, mo.sd, thetad, thetadd, mo.sdd);
  plate_motion(mo);
  detail::fill_regressor(m, mo, Y);
  return pardyn::detail::finite_or_zero(Y);
}

template <class S>
struct IdentificationTraits {
  using Scalar = S;
  using Model = CarpalModel<S>;
  using Options = DynamicsOptions<S>;
  static constexpr int kParams = carpal::kParams;
  static constexpr int kPlatformBegin = carpal::kPlatformBegin;
  static constexpr int kPlatformParams = carpal::kPlatformParams;
  static constexpr int kFrictionBegin = carpal::kFrictionBegin;
  static Status regressor(const Model& m, const Vec3<S>& x, const Vec3<S>& xd, const Vec3<S>& xdd, Regressor<S>& Y,
                          const Options& opt) noexcept {
    return carpal::regressor(m, x, xd, xdd, Y, opt);
  }
  static Status regressor_joint(const Model& m, const Vec3<S>& q, const Vec3<S>& qd, const Vec3<S>& qdd,
                                Regressor<S>& Y, const Options& opt) noexcept {
    return carpal::regressor_joint(m, q, qd, qdd, Y, opt);
  }
  static Status parameters(const Model& m, ParameterVector<S>& pi) noexcept { return carpal::parameters(m, pi); }
  static Status from_parameters(const ParameterVector<S>& pi, const Model& base, Model& out,
                                ParameterMask* unmapped = nullptr) noexcept {
    return carpal::from_parameters(pi, base, out, unmapped);
  }
  static const char* parameter_name(int i) noexcept { return carpal::parameter_name(i); }
  static const char* parameter_unit(int i) noexcept { return carpal::parameter_unit(i); }
};

}  // namespace carpal
}  // namespace pardyn
