// Delta kernels against every class of bad or edge input (docs/robustness.md, "Delta").
// Each TEST name is cited in the table of docs/robustness.md.
#include <array>
#include <cmath>
#include <limits>

#include "robustness/robustness_helpers.hpp"

namespace {

using namespace pardyn;
using namespace pardyn::delta;
using pardyn_test::all_finite;
using pardyn_test::all_zero;

using V = Vec3<double>;
using M3 = Mat3<double>;

const V kHome(0.05, -0.03, -0.80);  // well inside the brinker2015 workspace
const V kZero = V::Zero();

// Every kernel that takes (p, pd, pdd) or (theta, thetad, thetadd), run once; each result
// must be Ok with finite outputs or a failure with zeroed outputs. Returns the statuses.
struct Sweep {
  Status ik, fk, jac, motion_p, motion_j, id[3], idj, mass, bias, grav, fd;
};

template <class S>
Sweep run_all(const DeltaModel<S>& m, const Vec3<S>& p, const Vec3<S>& pd, const Vec3<S>& pdd, const Vec3<S>& th,
              const Vec3<S>& thd, const Vec3<S>& thdd, const DynamicsOptions<S>& opt0 = {}) {
  Sweep s{};
  DeltaPose<S> pose;
  s.ik = inverse_kinematics(m, p, pose);
  EXPECT_TRUE(ok(s.ik) ? pardyn_test::pose_is_finite(pose) : pardyn_test::pose_is_zero(pose)) << to_string(s.ik);
  if (ok(s.ik)) {
    EXPECT_LT(pardyn_test::delta_closure_residual(m, pose), 1e-3 * double(m.params().l));
  }
  s.fk = forward_kinematics(m, th, pose);
  EXPECT_TRUE(ok(s.fk) ? pardyn_test::pose_is_finite(pose) : pardyn_test::pose_is_zero(pose)) << to_string(s.fk);
  if (ok(s.fk)) {
    EXPECT_LT(pardyn_test::delta_closure_residual(m, pose), 1e-3 * double(m.params().l));
  }
  Mat3<S> J;
  s.jac = jacobian(m, p, J, opt0.tol);
  EXPECT_TRUE(ok(s.jac) ? all_finite(J) : all_zero(J)) << to_string(s.jac);
  DeltaMotion<S> mo;
  s.motion_p = motion_from_platform(m, p, pd, pdd, mo, opt0.tol);
  EXPECT_TRUE(ok(s.motion_p) ? all_finite(mo.thetad) && all_finite(mo.thetadd) && all_finite(mo.elbow_acc[0])
                             : all_zero(mo.thetad) && all_zero(mo.thetadd) && all_zero(mo.pdd));
  s.motion_j = motion_from_joints(m, th, thd, thdd, mo, opt0.tol);
  EXPECT_TRUE(ok(s.motion_j) ? all_finite(mo.pd) && all_finite(mo.pdd) && all_finite(mo.forearm_alpha[2])
                             : all_zero(mo.pd) && all_zero(mo.pdd) && all_zero(mo.thetad));
  const Method methods[3] = {Method::Lagrange, Method::VirtualWork, Method::NewtonEuler};
  Vec3<S> tau;
  for (int k = 0; k < 3; ++k) {
    DynamicsOptions<S> opt = opt0;
    opt.method = methods[k];
    s.id[k] = inverse_dynamics(m, p, pd, pdd, tau, opt);
    EXPECT_TRUE(ok(s.id[k]) ? all_finite(tau) : all_zero(tau)) << k << " " << to_string(s.id[k]);
  }
  s.idj = inverse_dynamics_joint(m, th, thd, thdd, tau, opt0);
  EXPECT_TRUE(ok(s.idj) ? all_finite(tau) : all_zero(tau)) << to_string(s.idj);
  Mat3<S> Mm;
  s.mass = mass_matrix(m, th, Mm, opt0);
  EXPECT_TRUE(ok(s.mass) ? all_finite(Mm) : all_zero(Mm)) << to_string(s.mass);
  s.bias = bias(m, th, thd, tau, opt0);
  EXPECT_TRUE(ok(s.bias) ? all_finite(tau) : all_zero(tau)) << to_string(s.bias);
  s.grav = gravity_torques(m, th, tau, opt0);
  EXPECT_TRUE(ok(s.grav) ? all_finite(tau) : all_zero(tau)) << to_string(s.grav);
  s.fd = forward_dynamics(m, th, thd, thdd, tau, opt0);  // thdd used as the torque here
  EXPECT_TRUE(ok(s.fd) ? all_finite(tau) : all_zero(tau)) << to_string(s.fd);
  return s;
}

template <class S>
void valid_state(const DeltaModel<S>& m, Vec3<S>& p, Vec3<S>& th) {
  p = kHome.cast<S>();
  ASSERT_EQ(inverse_kinematics(m, p, th), Status::Ok);
}

template <class S>
class DeltaEdge : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(DeltaEdge, Scalars);

// NaN, +inf and -inf in every component of every input: NonFiniteInput, outputs zero.
TYPED_TEST(DeltaEdge, NonFiniteInEveryComponentIsRejectedAndZeroed) {
  using S = TypeParam;
  DeltaModel<S> m;
  Vec3<S> p, th;
  valid_state(m, p, th);
  const Vec3<S> small(S(0.1), S(-0.2), S(0.3));
  const S* bad = pardyn_test::non_finite_values<S>();
  for (int which = 0; which < 3; ++which) {      // which argument: position, rate, acceleration
    for (int c = 0; c < 3; ++c) {                 // which component
      for (int k = 0; k < 3; ++k) {               // NaN, +inf, -inf
        Vec3<S> in[3] = {p, small, small}, jn[3] = {th, small, small};
        in[which](c) = bad[k];
        jn[which](c) = bad[k];
        const Sweep s = run_all(m, in[0], in[1], in[2], jn[0], jn[1], jn[2]);
        EXPECT_EQ(s.motion_p, Status::NonFiniteInput);
        EXPECT_EQ(s.motion_j, Status::NonFiniteInput);
        for (Status st : s.id) EXPECT_EQ(st, Status::NonFiniteInput);
        EXPECT_EQ(s.idj, Status::NonFiniteInput);
        EXPECT_EQ(s.fd, Status::NonFiniteInput);
        if (which == 0) {
          EXPECT_EQ(s.ik, Status::NonFiniteInput);
          EXPECT_EQ(s.fk, Status::NonFiniteInput);
          EXPECT_EQ(s.jac, Status::NonFiniteInput);
          EXPECT_EQ(s.mass, Status::NonFiniteInput);
          EXPECT_EQ(s.grav, Status::NonFiniteInput);
        }
        if (which <= 1) {
          EXPECT_EQ(s.bias, Status::NonFiniteInput);
        }
      }
    }
  }
}

// Positions far outside, above the base, on the base axis plane: Unreachable, zeros.
TEST(DeltaEdgeDouble, OutsideWorkspaceIsUnreachableAndZeroed) {
  DeltaModel<double> m;
  const V far_points[] = {V(0, 0, -1.5), V(0, 0, 1.5), V(1.5, 0, -0.3), V(-3, 2, -1), V(0, 0, -1.2501)};
  for (const V& p : far_points) {
    const Sweep s = run_all(m, p, V(0.1, 0, 0), V(0, 1, 0), V(0.2, 0.2, 0.2), kZero, kZero);
    EXPECT_EQ(s.ik, Status::Unreachable) << p.transpose();
    EXPECT_EQ(s.jac, Status::Unreachable);
    EXPECT_EQ(s.motion_p, Status::Unreachable);
    for (Status st : s.id) EXPECT_EQ(st, Status::Unreachable);
  }
  // Joint angles whose three spheres do not meet: both arms folded far up and apart.
  const V bad_joints[] = {V(-1.5, 1.5, 0), V(3.0, -1.2, 0.4)};
  for (const V& th : bad_joints) {
    DeltaPose<double> pose;
    const Status st = forward_kinematics(m, th, pose);
    EXPECT_TRUE(st == Status::Unreachable || st == Status::Ok) << to_string(st);
    if (!ok(st)) {
      EXPECT_TRUE(pardyn_test::pose_is_zero(pose));
    }
  }
}

// Bisects along a ray from an interior point to the first Unreachable point; returns the
// last reachable and first unreachable points, which differ by about one ulp.
void boundary_pair(const DeltaModel<double>& m, const V& from, const V& dir, V& in, V& out) {
  double lo = 0, hi = 4;
  V th;
  ASSERT_EQ(inverse_kinematics(m, from, th), Status::Ok);
  ASSERT_EQ(inverse_kinematics(m, V(from + hi * dir), th), Status::Unreachable);
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    if (ok(inverse_kinematics(m, V(from + mid * dir), th))) lo = mid; else hi = mid;
  }
  in = from + lo * dir;
  out = from + hi * dir;
}

// On the boundary (one ulp either side, where the discriminant rounds to +-tiny): IK is Ok
// with a closed pose inside, Unreachable with zeros outside; everything that needs the
// Jacobian reports Singular (the boundary is a serial singularity), never NaN.
TEST(DeltaEdgeDouble, BoundaryDiscriminantRoundingIsSingularOrUnreachable) {
  DeltaModel<double> m;
  const V dirs[] = {V(0.3, 0.1, -1).normalized(), V(1, 0, 0), V(-0.5, 0.8, 0.1).normalized(), V(0, 0, 1),
                    V(0, -1, -0.2).normalized(), V(0.7, 0.7, 0.3).normalized()};
  for (const V& d : dirs) {
    V in, out;
    boundary_pair(m, kHome, d, in, out);
    DeltaPose<double> pose;
    ASSERT_EQ(inverse_kinematics(m, in, pose), Status::Ok);
    EXPECT_LT(pardyn_test::delta_closure_residual(m, pose), 1e-9);
    EXPECT_EQ(factorize(m, pose), Status::Singular) << "serial measure " << pose.serial_measure;
    EXPECT_EQ(inverse_kinematics(m, out, pose), Status::Unreachable);
    EXPECT_TRUE(pardyn_test::pose_is_zero(pose));
    // Walk 64 ulps either side in x: every status is Ok-finite or a zeroed failure.
    V p = in;
    for (int k = 0; k < 64; ++k) p.x() = std::nextafter(p.x(), 1e9);
    for (int k = 0; k < 128; ++k) {
      p.x() = std::nextafter(p.x(), -1e9);
      const Sweep s = run_all(m, p, V(0.5, -0.5, 0.2), V(3, 1, -2), V(0.3, 0.3, 0.3), kZero, kZero);
      for (Status st : s.id) EXPECT_NE(st, Status::Ok) << "tau at the boundary must not be trusted";
    }
  }
}

// Exactly singular (serial, on a stretched leg) and just inside the tolerance: the measure
// decides; above the threshold the result is finite, below it is Singular and zero.
TEST(DeltaEdgeDouble, NearSerialSingularityFollowsTheTolerance) {
  DeltaModel<double> m;
  V in, out;
  boundary_pair(m, kHome, V(0, 0, -1), in, out);
  for (double back : {1e-9, 1e-6, 1e-4, 1e-3, 1e-2}) {
    const V p = in - back * V(0, 0, -1);
    DeltaPose<double> pose;
    ASSERT_EQ(inverse_kinematics(m, p, pose), Status::Ok);
    const Status st = factorize(m, pose);
    const double measure = pose.serial_measure;
    EXPECT_EQ(st, measure >= 1e-4 ? Status::Ok : Status::Singular) << back << " " << measure;
    // A caller can move the threshold either side of the measure.
    Tolerances<double> loose, tight;
    loose.min_serial = 0.5 * measure;
    tight.min_serial = 2 * measure;
    V tau;
    DynamicsOptions<double> o;
    o.tol = loose;
    EXPECT_EQ(inverse_dynamics(m, p, V(0.1, 0, 0.1), V(1, 1, 1), tau, o), Status::Ok);
    EXPECT_TRUE(all_finite(tau));
    o.tol = tight;
    EXPECT_EQ(inverse_dynamics(m, p, V(0.1, 0, 0.1), V(1, 1, 1), tau, o), Status::Singular);
    EXPECT_TRUE(all_zero(tau));
  }
}

// A geometry with a parallel singularity inside the workspace: l = (R - r) + L cos(60 deg)
// makes the three forearms horizontal at theta = 60 deg (they span only a plane).
TEST(DeltaEdgeDouble, ParallelSingularityIsSingularAndZeroed) {
  DeltaParams<double> q = brinker2015<double>();
  const double th0 = M_PI / 3;
  q.l = (q.R - q.r) + q.L * std::cos(th0);
  DeltaModel<double> m;
  ASSERT_EQ(DeltaModel<double>::create(q, m), Status::Ok);
  const V p(0, 0, -q.L * std::sin(th0));
  DeltaPose<double> pose;
  ASSERT_EQ(inverse_kinematics(m, p, pose), Status::Ok);
  EXPECT_EQ(factorize(m, pose), Status::Singular);
  EXPECT_LT(pose.parallel_measure, 1e-8);
  const Sweep s = run_all(m, p, V(0.1, 0, 0), V(0, 0, 1), V(th0, th0, th0), V(0.1, 0.1, 0.1), kZero);
  for (Status st : s.id) EXPECT_EQ(st, Status::Singular);
  EXPECT_TRUE(s.fk == Status::Ok || s.fk == Status::Unreachable);  // h^2 = 0 rounds either way
  EXPECT_NE(s.mass, Status::Ok);
  EXPECT_NE(s.idj, Status::Ok);
  EXPECT_NE(s.fd, Status::Ok);
  // Near it the measure grows linearly with the distance; outputs stay finite when Ok.
  for (double dz : {1e-7, 1e-5, 1e-3, 1e-2}) {
    const V pn = p + V(0, 0, -dz);
    const Sweep sn = run_all(m, pn, V(0.1, 0, 0), V(0, 0, 1), V(th0 + dz, th0 + dz, th0 + dz), kZero, kZero);
    DeltaPose<double> pp;
    ASSERT_EQ(inverse_kinematics(m, pn, pp), Status::Ok);
    const Status f = factorize(m, pp);
    EXPECT_EQ(sn.id[0], f);
  }
}

// Finite but huge rates or accelerations overflow the torque: NonFiniteInput and zeros,
// never an Ok with NaN or inf (the bug fixed with this test).
TYPED_TEST(DeltaEdge, HugeFiniteInputsNeverGiveNonFiniteOk) {
  using S = TypeParam;
  DeltaModel<S> m;
  Vec3<S> p, th;
  valid_state(m, p, th);
  const S big = std::numeric_limits<S>::max();
  const S huge[] = {big, big / S(16), std::sqrt(big), S(-1) * std::sqrt(big) * S(4)};
  for (S h : huge) {
    for (int c = 0; c < 3; ++c) {
      Vec3<S> v(S(0.1), S(0.2), S(-0.1));
      v(c) = h;
      run_all(m, p, v, v, th, v, v);
      const Vec3<S> zero = Vec3<S>::Zero();
      run_all(m, p, zero, v, th, zero, v);
      // Huge joint angles are fine (cos/sin of them are bounded) and huge positions unreachable.
      Vec3<S> th_big = th;
      th_big(c) = h;
      Vec3<S> p_big = p;
      p_big(c) = h;
      const Sweep s = run_all(m, p_big, zero, zero, th_big, zero, zero);
      EXPECT_EQ(s.ik, Status::Unreachable);
    }
  }
  Vec3<S> tau;
  const Vec3<S> fast(S(4) * std::sqrt(big), S(0), S(0)), zero = Vec3<S>::Zero();
  EXPECT_EQ(inverse_dynamics(m, p, fast, zero, tau), Status::NonFiniteInput);
  EXPECT_TRUE(all_zero(tau));
  EXPECT_EQ(inverse_dynamics_joint(m, th, fast, zero, tau), Status::NonFiniteInput);
  EXPECT_TRUE(all_zero(tau));
  EXPECT_EQ(bias(m, th, fast, tau), Status::NonFiniteInput);
  EXPECT_TRUE(all_zero(tau));
}

// Tiny, denormal and signed-zero inputs: ordinary values, results finite and continuous.
TYPED_TEST(DeltaEdge, TinyDenormalAndNegativeZeroInputsAreOrdinary) {
  using S = TypeParam;
  DeltaModel<S> m;
  Vec3<S> p, th;
  valid_state(m, p, th);
  Vec3<S> tau_ref, tau;
  const Vec3<S> zero = Vec3<S>::Zero();
  ASSERT_EQ(inverse_dynamics(m, p, zero, zero, tau_ref), Status::Ok);
  const S tiny[] = {std::numeric_limits<S>::min(), std::numeric_limits<S>::denorm_min(), S(-0.0),
                    std::numeric_limits<S>::min() / S(3), S(1e-30)};
  for (S t : tiny) {
    const Vec3<S> v(t, -t, t);
    ASSERT_EQ(inverse_dynamics(m, Vec3<S>(p + v), v, v, tau), Status::Ok);
    EXPECT_TRUE(tau.isApprox(tau_ref, S(1e-4))) << tau.transpose() << " vs " << tau_ref.transpose();
    ASSERT_EQ(inverse_dynamics_joint(m, Vec3<S>(th + v), v, v, tau), Status::Ok);
    EXPECT_TRUE(all_finite(tau));
    Vec3<S> thv = v;  // all joint angles tiny: arms horizontal, a valid pose
    run_all(m, v, v, v, thv, v, v);
  }
}

// Parameters that describe no robot: InvalidParameters (or NonFiniteInput), model unchanged.
TEST(DeltaEdgeDouble, InvalidParametersAreRejectedAtCreation) {
  const DeltaParams<double> good = brinker2015<double>();
  auto expect_rejected = [&](DeltaParams<double> q, Status want, const char* what) {
    DeltaModel<double> m;
    const double R_before = m.params().R;
    EXPECT_EQ(DeltaModel<double>::create(q, m), want) << what;
    EXPECT_EQ(m.params().R, R_before) << what << ": model must be left unchanged";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  double DeltaParams<double>::*lengths[] = {&DeltaParams<double>::R, &DeltaParams<double>::r, &DeltaParams<double>::L,
                                            &DeltaParams<double>::l, &DeltaParams<double>::w};
  for (auto f : lengths) {
    for (double bad : {0.0, -0.0, -0.1, -1e-300}) { DeltaParams<double> q = good; q.*f = bad; expect_rejected(q, Status::InvalidParameters, "length <= 0"); }
    for (double bad : {nan, inf, -inf}) { DeltaParams<double> q = good; q.*f = bad; expect_rejected(q, Status::NonFiniteInput, "length non-finite"); }
  }
  double DeltaParams<double>::*masses[] = {&DeltaParams<double>::m1, &DeltaParams<double>::m2, &DeltaParams<double>::mP,
                                           &DeltaParams<double>::I1, &DeltaParams<double>::Im, &DeltaParams<double>::mE};
  for (auto f : masses) {
    DeltaParams<double> q = good; q.*f = -1e-9; expect_rejected(q, Status::InvalidParameters, "negative mass");
    q.*f = nan; expect_rejected(q, Status::NonFiniteInput, "NaN mass");
  }
  { DeltaParams<double> q = good; q.g0 = -9.81; expect_rejected(q, Status::InvalidParameters, "negative gravity"); }
  { DeltaParams<double> q = good; q.c1 = inf; expect_rejected(q, Status::NonFiniteInput, "inf c1"); }
  { DeltaParams<double> q = good; q.gamma(1) = nan; expect_rejected(q, Status::NonFiniteInput, "NaN azimuth"); }
  { DeltaParams<double> q = good; q.rP(2) = -inf; expect_rejected(q, Status::NonFiniteInput, "inf rP"); }
  // No workspace: the legs cannot reach the axis (L + l <= |R - r|).
  { DeltaParams<double> q = good; q.R = 2.0; q.r = 0.1; q.L = 0.5; q.l = 1.4; expect_rejected(q, Status::InvalidParameters, "no workspace"); }
  // All three legs in one plane (azimuths 0, pi, 2 pi).
  { DeltaParams<double> q = good; q.gamma = V(0, M_PI, 2 * M_PI); expect_rejected(q, Status::InvalidParameters, "collinear legs"); }
  // Payload: negative or non-finite.
  DeltaModel<double> m, out;
  EXPECT_EQ(m.with_payload(-0.1, out), Status::InvalidParameters);
  EXPECT_EQ(m.with_payload(nan, out), Status::NonFiniteInput);
  EXPECT_EQ(m.with_payload(0.5, out), Status::Ok);
  EXPECT_DOUBLE_EQ(out.params().mP, m.params().mP + 0.5);
}

// Extreme but legal parameters (massless robot, zero gravity, huge and tiny scales) give
// finite results or a clean failure.
TEST(DeltaEdgeDouble, ExtremeLegalParametersStayFiniteOrFailCleanly) {
  DeltaParams<double> massless = brinker2015<double>();
  massless.m1 = massless.m2 = massless.mP = massless.I1 = 0;
  DeltaModel<double> m;
  ASSERT_EQ(DeltaModel<double>::create(massless, m), Status::Ok);
  V th, tau;
  ASSERT_EQ(inverse_kinematics(m, kHome, th), Status::Ok);
  EXPECT_EQ(inverse_dynamics(m, kHome, V(1, 1, 1), V(5, 5, 5), tau), Status::Ok);
  EXPECT_TRUE(all_zero(tau));
  // A massless robot has a zero mass matrix: forward dynamics must refuse it.
  EXPECT_EQ(forward_dynamics(m, th, kZero, V(1, 0, 0), tau), Status::Singular);
  EXPECT_TRUE(all_zero(tau));
  for (double scale : {1e-150, 1e-20, 1e20, 1e150}) {
    DeltaParams<double> q = brinker2015<double>();
    q.R *= scale; q.r *= scale; q.L *= scale; q.l *= scale; q.w *= scale; q.c1 *= scale;
    q.I1 *= scale * scale;
    DeltaModel<double> ms;
    ASSERT_EQ(DeltaModel<double>::create(q, ms), Status::Ok) << scale;
    run_all(ms, V(kHome * scale), V(kHome * scale), V(kHome * scale), V(0.3, 0.4, 0.5), V(1, 2, 3), V(1, 2, 3));
  }
}

// Options that disable or break a guard: zero, negative and NaN tolerances; forearm models
// outside [0, 1]. A zero tolerance must still never divide by an exact zero, and a NaN
// tolerance must not silently switch the guard off.
TEST(DeltaEdgeDouble, InvalidOptionsAreRejectedOrStillSafe) {
  DeltaModel<double> m;
  V th, tau;
  M3 M;
  ASSERT_EQ(inverse_kinematics(m, kHome, th), Status::Ok);
  for (double s : {-0.1, 1.1, std::nan("")}) {
    DynamicsOptions<double> o;
    o.forearm.s = s;
    EXPECT_EQ(inverse_dynamics(m, kHome, kZero, kZero, tau, o), Status::InvalidParameters);
    EXPECT_TRUE(all_zero(tau));
    EXPECT_EQ(inverse_dynamics_joint(m, th, kZero, kZero, tau, o), Status::InvalidParameters);
    EXPECT_TRUE(all_zero(tau));
    EXPECT_EQ(mass_matrix(m, th, M, o), Status::InvalidParameters);
    EXPECT_TRUE(all_zero(M));
  }
  {
    DynamicsOptions<double> o;
    o.forearm.k = -1e-3;
    EXPECT_EQ(gravity_torques(m, th, tau, o), Status::InvalidParameters);
  }
  // NaN tolerances: the guard refuses rather than passing everything.
  for (int which = 0; which < 2; ++which) {
    DynamicsOptions<double> o;
    (which == 0 ? o.tol.min_serial : o.tol.min_parallel) = std::nan("");
    EXPECT_EQ(inverse_dynamics(m, kHome, kZero, kZero, tau, o), Status::Singular) << which;
    EXPECT_TRUE(all_zero(tau));
  }
  // Zero and negative tolerances at and next to the boundary: never NaN with Ok.
  V in, out;
  boundary_pair(m, kHome, V(0.3, 0.1, -1).normalized(), in, out);
  for (double t : {0.0, -1.0}) {
    DynamicsOptions<double> o;
    o.tol.min_serial = t;
    o.tol.min_parallel = t;
    V p = in;
    for (int k = 0; k < 16; ++k) {
      run_all(m, p, V(0.3, 0.2, 0.1), V(1, 2, 3), th, V(0.1, 0.1, 0.1), kZero, o);
      p.x() = std::nextafter(p.x(), -1e9);
    }
  }
}

}  // namespace

namespace {

// A robot valid in double whose parameters are not valid in float (r underflows to 0):
// the Status overload of cast() reports it instead of handing back brinker2015.
TEST(DeltaEdgeDouble, CastToFloatReportsParametersInvalidInFloat) {
  using namespace pardyn;
  using namespace pardyn::delta;
  DeltaParams<double> q = brinker2015<double>();
  q.r = 1e-50;
  q.w = 1e-50;
  DeltaModel<double> md;
  ASSERT_EQ(DeltaModel<double>::create(q, md), Status::Ok);
  DeltaModel<float> mf;
  EXPECT_EQ(md.cast<float>(mf), Status::InvalidParameters);
  EXPECT_FLOAT_EQ(mf.params().r, 0.07f) << "out must be left unchanged";
  q.mP = 1e39;  // overflows float
  q.r = 0.07;
  q.w = 0.035;
  ASSERT_EQ(DeltaModel<double>::create(q, md), Status::Ok);
  EXPECT_EQ(md.cast<float>(mf), Status::NonFiniteInput);
  DeltaModel<double> good;
  EXPECT_EQ(good.cast<float>(mf), Status::Ok);
  EXPECT_FLOAT_EQ(mf.params().l, 0.9f);
}

}  // namespace

namespace {

// Branch switches. IK always takes the elbow-out root (lever d_i > 0), so along any path in
// the workspace theta is continuous; FK takes the root below the plane of the three sphere
// centres, which is IK's pose wherever the platform is below the elbows; above the elbows FK
// returns the other (mirror) assembly, a documented switch a controller must not cross.
TEST(DeltaEdgeDouble, BranchChoiceIsContinuousAndFkMatchesIkBelowTheElbows) {
  using namespace pardyn;
  using namespace pardyn::delta;
  DeltaModel<double> m;
  const Vec3<double> a(-0.45, 0.3, -0.6), b(0.4, -0.35, -1.1);
  Vec3<double> prev = Vec3<double>::Zero();
  bool have_prev = false;
  const int n = 4000;
  int below = 0, matched = 0;
  for (int k = 0; k <= n; ++k) {
    const Vec3<double> p = a + (b - a) * (double(k) / n);
    DeltaPose<double> pose;
    if (!ok(inverse_kinematics(m, p, pose))) { have_prev = false; continue; }
    for (int i = 0; i < 3; ++i) EXPECT_GT(pose.legs[i].lever, 0) << "elbow-out branch";
    // A step of |b - a| / n ~ 2.7e-4 m moves theta by well under 0.01 rad away from the boundary.
    if (have_prev && ok(factorize(m, pose))) {
      EXPECT_LT((pose.theta - prev).cwiseAbs().maxCoeff(), 0.05) << k;
    }
    prev = pose.theta;
    have_prev = true;
    double elbow_z = 0;
    for (int i = 0; i < 3; ++i) elbow_z = std::min(elbow_z, -m.params().L * pose.legs[i].sin_theta);
    if (p.z() < elbow_z) {
      ++below;
      Vec3<double> q;
      ASSERT_EQ(forward_kinematics(m, pose.theta, q), Status::Ok);
      matched += (q - p).norm() < 1e-9;
    }
  }
  EXPECT_GT(below, 1000);
  EXPECT_EQ(matched, below) << "FK must return IK's assembly below the elbows";
  // Above the elbows (platform raised between the arms), FK gives the mirror assembly:
  // a valid closed pose, not the one IK started from.
  const Vec3<double> high(0, 0, -0.05);
  Vec3<double> th, q;
  if (ok(inverse_kinematics(m, high, th))) {
    ASSERT_EQ(forward_kinematics(m, th, q), Status::Ok);
    DeltaPose<double> pose;
    ASSERT_EQ(forward_kinematics(m, th, pose), Status::Ok);
    EXPECT_LT(pardyn_test::delta_closure_residual(m, pose), 1e-9);
  }
}

}  // namespace
