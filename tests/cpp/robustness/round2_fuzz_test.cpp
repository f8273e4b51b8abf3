// Regression tests of the findings of the round-2 harnesses (identify_fuzz, timing_fuzz,
// derivatives_fuzz) and of the open notes they closed (docs/robustness.md, "Bugs these tests
// found"); each reproducer that came from a harness also sits in tests/fuzz/corpus/<name>/.
#include <cmath>
#include <limits>

#include "pardyn/carpal.hpp"
#include "pardyn/delta.hpp"
#include "pardyn/core/rls.hpp"
#include "pardyn/rps3.hpp"
#include "pardyn/rps3/derivatives.hpp"
#include "pardyn/timing.hpp"
#include "pardyn/timing/lp2.hpp"
#include "pardyn/timing/spline.hpp"
#include "robustness/robustness_helpers.hpp"
#include "timing/timing_fixtures.hpp"

namespace {

using namespace pardyn;

// Open note of issue 17: the Carpal constraint measure formed 1 / (l * l), which overflows in
// float for l above ~1.8e19 m: inv_l2 = 0, det H = 0, and factorize called every pose of such a
// robot Singular through this measure. In units of l it is scale-free: the same at 0.07 m and
// 1e35 m. Above ~1e13 m, det G_s (a cube of lengths) overflowed float in detail::inverse3 and
// factorize refused every pose at its parallel test; inverse3 now rescales (issue 17), and
// factorize succeeds at every size.
TEST(FuzzRegression, CarpalConstraintMeasureIsScaleFreeInFloat) {
  const Vec3<float> th(2.0f, 2.1f, 1.9f);
  carpal::CarpalModel<float> unit;
  carpal::CarpalPose<float> p0;
  ASSERT_EQ(carpal::forward_kinematics(unit, th, p0), Status::Ok);
  ASSERT_EQ(carpal::factorize(unit, p0), Status::Ok);
  const float ref = p0.constraint_measure;
  ASSERT_GT(ref, 1e-3f);
  for (double size : {1e-15, 1e10, 2e19, 1e25, 1e35}) {
    carpal::CarpalParams<float> q = carpal::canfield1997_prototype<float>();
    q.l = float(0.07 * size / 0.07);
    q.b = float(0.03 * size / 0.07);
    carpal::CarpalModel<float> m;
    ASSERT_EQ(carpal::CarpalModel<float>::create(q, m), Status::Ok) << size;
    carpal::CarpalPose<float> pose;
    ASSERT_EQ(carpal::forward_kinematics(m, th, pose), Status::Ok) << size;
    EXPECT_EQ(carpal::factorize(m, pose), Status::Ok) << size;
    EXPECT_NEAR(pose.constraint_measure, ref, 1e-4f * ref) << size;
  }
}

// identify_fuzz (seed 1, 55 executions): an RLS update whose a-posteriori residual squares
// beyond the scalar's range (float, y = (1e20, -1e20, 1e20)) returned Ok with noise variance
// and standard deviations inf (the payload estimator's mass_std). Now NonFiniteInput, the state
// unchanged; a finite update after it still works.
TEST(FuzzRegression, RlsUpdateWhoseNoiseVarianceOverflowsIsRefused) {
  using R = RecursiveLeastSquares<float, 2, 3>;
  R rls;
  ASSERT_EQ(R::create(RlsOptions<float>(), R::Vector::Zero(), rls), Status::Ok);
  R::Rows Phi;
  Phi << 1, 0, 0, 1, 1, 1;
  EXPECT_EQ(rls.update(Phi, Vec3<float>(1e20f, -1e20f, 1e20f)), Status::NonFiniteInput);
  EXPECT_TRUE(rls.estimate().isZero(0));
  EXPECT_EQ(rls.covariance(), R::Matrix(100.0f * R::Matrix::Identity()));
  EXPECT_EQ(rls.noise_variance(), 0.0f);
  EXPECT_EQ(rls.updates(), 0);
  ASSERT_EQ(rls.update(Phi, Vec3<float>(1.0f, 2.0f, 3.0f)), Status::Ok);
  EXPECT_TRUE(pardyn_test::all_finite(rls.standard_deviation()));
  EXPECT_TRUE(std::isfinite(rls.noise_variance()));
  EXPECT_NEAR(rls.estimate()(0), 1.0f, 5e-2f);
  EXPECT_NEAR(rls.estimate()(1), 2.0f, 5e-2f);
}

// timing_fuzz (seed 1, 2,956 executions): a float path of points ~1e18 m fitted Ok, but
// CubicPath::evaluate returned NaN: the textbook spline form cubes the distance to the knots
// (A^3 ~ 1e54 overflows float) before dividing by h. Now in the segment's own coordinates
// (a, b in [0, 1]): the same values as the unit path scaled, at any size the fit accepts.
// A NaN arc length gives zeros instead of NaN.
TEST(FuzzRegression, TimingSplineOfAHugePathIsFiniteInFloat) {
  auto fit = [](float scale, timing::CubicPath<float, 3, 8>& path) {
    float pts[15];
    for (int k = 0; k < 5; ++k) {
      pts[3 * k] = scale * float(k);
      pts[3 * k + 1] = scale * std::sin(float(k));
      pts[3 * k + 2] = scale * 0.1f * float(k * k);
    }
    return path.fit(pts, 5, 0);
  };
  timing::CubicPath<float, 3, 8> unit;
  ASSERT_EQ(fit(1.0f, unit), timing::Status::Ok);
  for (float scale : {1e-20f, 1e13f, 1e18f, 1e24f}) {
    timing::CubicPath<float, 3, 8> path;
    ASSERT_EQ(fit(scale, path), timing::Status::Ok) << scale;
    for (float u : {0.0f, 0.13f, 0.37f, 0.5f, 0.99f, 1.0f}) {
      Eigen::Vector3f y, dy, ddy, y1, dy1, ddy1;
      path.evaluate(u * path.length(), y, dy, ddy);
      unit.evaluate(u * unit.length(), y1, dy1, ddy1);
      ASSERT_TRUE(pardyn_test::all_finite(y) && pardyn_test::all_finite(dy) && pardyn_test::all_finite(ddy)) << scale;
      EXPECT_LT((y / scale - y1).cwiseAbs().maxCoeff(), 1e-5f) << scale << " " << u;
      EXPECT_LT((dy - dy1).cwiseAbs().maxCoeff(), 1e-5f) << scale << " " << u;
      EXPECT_LT((ddy * scale - ddy1).cwiseAbs().maxCoeff(), 1e-4f) << scale << " " << u;
    }
  }
  Eigen::Vector3f y, dy, ddy;
  unit.evaluate(std::nanf(""), y, dy, ddy);
  EXPECT_TRUE(y.isZero(0) && dy.isZero(0) && ddy.isZero(0));
}

// timing_fuzz (session 5, seed 1, 867 executions): a float path of two samples ~1e-41 m apart
// (subnormal) fitted Ok and evaluated to NaN: 1 / h overflows. A chord whose reciprocal
// overflows is a repeated sample at the scalar's resolution: NonMonotonePath, path empty. The
// smallest normal chords still fit and evaluate finite.
TEST(FuzzRegression, TimingSplineOfASubnormalPathIsRefused) {
  const float a = 0x1.13p-141f, b = 0x1.088p-135f;
  const float pts[6] = {a, b, b, b, b, b};
  timing::CubicPath<float, 3, 8> path;
  EXPECT_EQ(path.fit(pts, 2, 0), timing::Status::NonMonotonePath);
  EXPECT_EQ(path.size(), 0);
  EXPECT_EQ(path.length(), 0.0f);
  for (float scale : {1e-30f, 1e-36f}) {
    float q[9];
    for (int k = 0; k < 3; ++k) {
      q[3 * k] = scale * float(k);
      q[3 * k + 1] = scale * float(k * k);
      q[3 * k + 2] = 0;
    }
    ASSERT_EQ(path.fit(q, 3), timing::Status::Ok) << scale;
    Eigen::Vector3f y, dy, ddy;
    for (float u : {0.0f, 0.4f, 1.0f}) {
      path.evaluate(u * path.length(), y, dy, ddy);
      EXPECT_TRUE(pardyn_test::all_finite(y) && pardyn_test::all_finite(dy) && pardyn_test::all_finite(ddy)) << scale;
    }
  }
}

// timing_fuzz (session 5, campaign seed 2, 25,118 executions): a double Delta path of 2.5e-83
// whose plan broke a torque limit by 8 % at a grid point. A Bernstein row of the interval had
// alpha = 1.6e-14, the rounding residue of terms of ~30, and beta = 3.6e84: as a u bound its
// g - k x was 7e15 - 7e15 = -2 at the x the LP then took for feasible. An alpha within rounding
// of its terms is now zero, and the row the x bound beta x <= gamma it is.
TEST(FuzzRegression, TimingRowWithARoundingAlphaIsAnXBound) {
  timing::detail::RowSet<double, 4> rs;
  rs.add(1.59872e-14, 3.55796e84, 111.606, 0, 30.0);
  rs.add(1.59872e-14, 3.55796e84, 111.606, 0);  // no scale given: |alpha| itself, kept
  EXPECT_EQ(rs.r[0].alpha, 0.0);
  EXPECT_EQ(rs.r[0].k, 0.0);
  EXPECT_EQ(rs.r[1].alpha, 1.59872e-14);
  const auto b = timing::detail::x_bounds(rs, 0.0, 1e8, 1e-14);
  rs.n = 1;
  const auto b1 = timing::detail::x_bounds(rs, 0.0, 1e8, 1e-14);
  EXPECT_TRUE(b1.feasible);
  EXPECT_DOUBLE_EQ(b1.hi, 111.606 / 3.55796e84);
  (void)b;
}

// timing_fuzz (session 5, seed 1): a float plan whose last interval decelerated at 1.0e-6 against
// a path-acceleration limit of 1.7e-7. The LP's feasibility test allowed 64 eps (1 + |L| + |U|):
// in float, 7.6e-6 of u absolutely, which accepted an infeasible x where u ~ 1e-7. It is now
// relative to the terms of the two active bounds. Here: stop (x_next = 0) within one interval of
// 2 h = 2.8e-8 at |u| <= 1.7e-7, so x <= 2 h * 1.7e-7 = 4.7e-15, in float and in double, below
// the speed limit's x of 2.8e-14 where the old test stopped.
template <class S>
void expect_small_scale_lp_exact() {
  const S pa = S(1.678279773e-7), d2 = S(2.797133014e-8);
  timing::detail::RowSet<S, 8> rs;
  rs.add(S(1), S(0), pa, 1);    // u <= pa
  rs.add(S(-1), S(0), pa, 1);   // -u <= pa
  rs.add(d2, S(1), S(0), 96);   // x + d2 u <= x_next max = 0
  rs.add(-d2, S(-1), S(0), 96); // x + d2 u >= 0
  rs.add(S(0), S(1), S(2.816598171e-14), 2);  // a speed limit: x <= 2.8e-14, six times too fast to stop
  const S tol = S(64) * std::numeric_limits<S>::epsilon();
  const auto b = timing::detail::x_bounds(rs, S(0), S(1e8), tol);
  const auto r = timing::detail::extreme_x(rs, b, true, tol);
  ASSERT_TRUE(r.feasible);
  EXPECT_LE(double(r.x), double(d2) * double(pa) * (1 + 1e-5));
  EXPECT_GE(double(r.x), double(d2) * double(pa) * (1 - 1e-5));
}
TEST(FuzzRegression, TimingLPIsScaleFreeAtTinyAccelerations) {
  expect_small_scale_lp_exact<float>();
  expect_small_scale_lp_exact<double>();
}

// timing_fuzz (session 5, seed 1, from the corpus with the two reproducers above): a float
// path whose first samples are 9e-36 apart gives a grid interval of that length, over which no
// row bounds u while the cap allows x = 1e8: u = 1e8 / 1.8e-35 overflowed float and the plan
// was Ok with sdd = inf. An overflowing u is now NonFiniteInput, the plan refused and empty.
TEST(FuzzRegression, TimingPlanWithAnOverflowingAccelerationIsRefused) {
  using Tr = delta::DeltaTraits<float>;
  delta::DeltaModel<float> m;
  ASSERT_EQ(delta::DeltaModel<float>::create(delta::brinker2015<float>(), m), Status::Ok);
  // The reproducer's joint path: two samples 1.2e-35 rad apart, then a normal one.
  const float a = 0x1.088p-127f;
  const float pts[9] = {a, a, a, a, a, 0x1.844p-117f, 0x1.999992p-3f, 0x1.333334p-2f, 0x1.99999ap-2f};
  timing::CubicPath<float, 3, 8> path;
  ASSERT_EQ(path.fit(pts, 3, 0), timing::Status::Ok);
  timing::Limits<float, 3, 3> lim;  // no limit at all: nothing bounds u but the reach rows
  timing::Options<float> opt;
  opt.grid = 12;
  opt.subdivisions = 2;
  static timing::TimeOptimal<Tr, 64> planner;
  const timing::Report<float> r = planner.plan_joint(m, path, lim, opt);
  if (timing::ok(r.status)) {
    for (int i = 0; i < planner.grid(); ++i) ASSERT_TRUE(std::isfinite(planner.sdd(i))) << i;
  } else {
    EXPECT_EQ(r.status, timing::Status::NonMonotonePath);
    EXPECT_EQ(planner.grid(), 0);
    EXPECT_EQ(planner.duration(), 0.0f);
  }
  // Refused since session 7 before any LP: the segment's grid step, 6e-36, is below min / eps
  // (TimingGridStepAmongTheSubnormalsIsRefused); before, at the overflowing u (NonFiniteInput).
  EXPECT_EQ(r.status, timing::Status::NonMonotonePath);
  // Without the near-repeated sample the same problem gives an Ok plan with finite accelerations.
  const float far[6] = {a, a, a, 0x1.999992p-3f, 0x1.333334p-2f, 0x1.99999ap-2f};
  ASSERT_EQ(path.fit(far, 2, 0), timing::Status::Ok);
  ASSERT_EQ(planner.plan_joint(m, path, lim, opt).status, timing::Status::Ok);
  for (int i = 0; i < planner.grid(); ++i) ASSERT_TRUE(std::isfinite(planner.sdd(i))) << i;
}

// A short float joint path of the brinker2015 Delta and a planner for it (the two tests below).
struct SmallFloatPlan {
  using Lim = timing::Limits<float, 3, 3>;
  delta::DeltaModel<float> m;
  timing::CubicPath<float, 3, 8> path;
  timing::Options<float> opt;
  timing::TimeOptimal<delta::DeltaTraits<float>, 64> planner;
  bool ready = false;
  SmallFloatPlan() {
    const float pts[9] = {0.0f, 0.0f, 0.0f, 0.1f, 0.2f, 0.3f, 0.2f, 0.4f, 0.6f};
    opt.grid = 12;
    ready = ok(delta::DeltaModel<float>::create(delta::brinker2015<float>(), m)) && timing::ok(path.fit(pts, 3, 0));
  }
  timing::Report<float> plan(const Lim& lim) { return planner.plan_joint(m, path, lim, opt); }
};

// A limit among the subnormals is refused: the planner's products of it fall below float's
// normal range and its LPs lose their relative rounding (timing_fuzz, the session-5 CI
// clone's seed-1 exploration: a path-acceleration limit of 7e-45 = 5 denorm_min was broken
// by a deceleration of 1.3e-44). min / eps is the smallest limit taken; any larger one plans.
TEST(FuzzRegression, TimingLimitAmongTheSubnormalsIsInvalid) {
  using Lim = SmallFloatPlan::Lim;
  static SmallFloatPlan fx;  // ~ the planner's size: off the stack
  ASSERT_TRUE(fx.ready);
  auto& planner = fx.planner;
  const float tiny = std::numeric_limits<float>::min() / std::numeric_limits<float>::epsilon();
  for (const float bad : {5 * std::numeric_limits<float>::denorm_min(), std::numeric_limits<float>::min(), 0.5f * tiny}) {
    Lim lim;
    lim.pdd_max = Lim::VecP::Constant(bad);
    EXPECT_FALSE(lim.valid()) << bad;
    EXPECT_EQ(fx.plan(lim).status, timing::Status::InvalidParameters) << bad;
    EXPECT_EQ(planner.grid(), 0);
    lim = Lim::symmetric(Lim::VecN::Constant(bad));
    EXPECT_FALSE(lim.valid()) << bad;
    lim = Lim();
    lim.thetad_max = Lim::VecN::Constant(bad);
    EXPECT_FALSE(lim.valid()) << bad;
  }
  Lim lim;
  lim.tau_lo = Lim::VecN::Zero();  // a zero bound is a bound, not a subnormal one
  lim.pdd_max = Lim::VecP::Constant(2 * tiny);
  EXPECT_TRUE(lim.valid());
  lim = Lim::symmetric(Lim::VecN::Constant(40.0f));
  lim.pdd_max = Lim::VecP::Constant(50.0f);
  ASSERT_EQ(fx.plan(lim).status, timing::Status::Ok);
  EXPECT_GT(planner.duration(), 0.0f);
}

// Finite motor constants whose reflected inertia n^2 J overflows the scalar left rows with
// infinite coefficients, and the plan broke its torque limit (timing_fuzz, float Carpal joint
// path: n^2 J = 1.5e52). The planner refuses them: NonFiniteInput, the plan empty.
TEST(FuzzRegression, TimingMotorWhoseReflectedInertiaOverflowsIsRefused) {
  using Lim = SmallFloatPlan::Lim;
  static SmallFloatPlan fx;  // ~ the planner's size: off the stack
  ASSERT_TRUE(fx.ready);
  auto& planner = fx.planner;
  Lim lim = Lim::symmetric(Lim::VecN::Constant(400.0f));
  lim.use_motors = true;
  for (auto& mot : lim.motor) mot = pardyn_timing_test::test_motor(48.0f);
  ASSERT_EQ(fx.plan(lim).status, timing::Status::Ok);
  lim.motor[1].gear = 1e15f;  // every constant finite and valid, but
  lim.motor[1].J = 1e17f;     // n^2 J = 1e47 is beyond float
  ASSERT_TRUE(lim.valid());
  EXPECT_EQ(fx.plan(lim).status, timing::Status::NonFiniteInput);
  EXPECT_EQ(planner.grid(), 0);
  EXPECT_EQ(planner.duration(), 0.0f);
}

// A sample at a grid time is that grid point, the end included: at t = duration() the last
// interval's parabola rounded to a different s, which on a float joint path of 1e37 rad (one
// ulp = 5e30 rad) was an unrelated pose, Unreachable (timing_fuzz, session 6).
TEST(FuzzRegression, TimingSampleAtAGridTimeIsThatGridPoint) {
  using Lim = SmallFloatPlan::Lim;
  static SmallFloatPlan fx;
  ASSERT_TRUE(fx.ready);
  auto& planner = fx.planner;
  ASSERT_EQ(fx.plan(Lim::symmetric(Lim::VecN::Constant(40.0f))).status, timing::Status::Ok);
  timing::TimeOptimal<delta::DeltaTraits<float>, 64>::Sample sm;
  for (int i = 0; i <= planner.grid(); ++i) {
    ASSERT_EQ(planner.sample(planner.time(i), sm), timing::Status::Ok) << i;
    EXPECT_EQ(sm.s, planner.s(i)) << i;
  }
  ASSERT_EQ(planner.sample(planner.duration(), sm), timing::Status::Ok);
  EXPECT_EQ(sm.s, fx.path.length());
  EXPECT_EQ(sm.sd, 0.0f);  // rest to rest
  ASSERT_EQ(planner.sample(2 * planner.duration(), sm), timing::Status::Ok);  // clamped to the end
  EXPECT_EQ(sm.s, fx.path.length());
}

// timing_fuzz (session 9, campaign seed 13): the paper's 3-RPS in float on a joint path of
// 6.3e-30 rad (two samples), no limit but the default speed cap. x reached the cap (1e8) in the
// first interval, u = 1e8 / 1e-30 stayed finite and so did every coefficient, but the torque
// a u + b x + c at grid point 0 was -inf: the plan returned Ok and its sample there had
// tau = -inf (on 80235fb). `run` now checks the motion at every grid point: NonFiniteInput
// at interval 0, the plan empty.
TEST(FuzzRegression, TimingPlanWhoseTorqueOverflowsAtAGridPointIsRefused) {
  using Tr = rps3::RPS3Traits<float, rps3::Actuation::Revolute>;
  const rps3::RPS3Model<float> m;
  const float pts[6] = {0x1.0acp-135f, 0x1.088p-135f, 0x1.5088p-131f, 0x1.fap-142f, 0x1.44p-143f, -0x1.00008p-97f};
  timing::CubicPath<float, 3, 8> path;
  ASSERT_EQ(path.fit(pts, 2, 0), timing::Status::Ok);
  EXPECT_NEAR(path.length(), 6.31e-30f, 1e-32f);
  static timing::TimeOptimal<Tr, 16> planner;
  const timing::Limits<float, 3, 3> lim;  // no limit
  timing::Options<float> opt;
  opt.grid = 12;
  const timing::Report<float> r = planner.plan_joint(m, path, lim, opt);
  EXPECT_EQ(r.status, timing::Status::NonFiniteInput);
  EXPECT_EQ(r.index, 0);
  EXPECT_EQ(planner.grid(), 0);
  EXPECT_EQ(planner.duration(), 0.0f);
  timing::TimeOptimal<Tr, 16>::Sample sm;
  EXPECT_NE(planner.sample(0.0f, sm), timing::Status::Ok);
  EXPECT_TRUE(sm.tau.isZero(0));
  // The same path scaled to 6e-3 rad plans, and every grid sample is finite.
  float big[6];
  for (int k = 0; k < 6; ++k) big[k] = pts[k] * 1e27f;
  ASSERT_EQ(path.fit(big, 2, 0), timing::Status::Ok);
  ASSERT_EQ(planner.plan_joint(m, path, lim, opt).status, timing::Status::Ok);
  for (int i = 0; i <= planner.grid(); ++i) {
    ASSERT_EQ(planner.sample(planner.time(i), sm), timing::Status::Ok) << i;
    EXPECT_TRUE(sm.tau.allFinite()) << i;
  }
}

// timing_fuzz (session 10, campaign seed 15, 3,038 s): a float Carpal Wrist joint path (five
// samples) under |tau| <= 40 and DC motors, one of whose rotors was 2.2e35 kg m^2 behind a
// gear of 30: its reflected inertia 2e38, finite, made the rows' A and B ~ 1e38, the
// Bernstein combination 2 m.alpha overflowed to -inf, the row became another, and the plan
// (Ok) ran its torque 20 % below tau_lo at a grid point. `run` now refuses a point whose rows
// leave the scalar's range (NonFiniteInput, with the interval).
TEST(FuzzRegression, TimingRowsBeyondTheScalarsRangeAreRefused) {
  using Tr = carpal::CarpalTraits<float>;
  const carpal::CarpalModel<float> m;
  const float pts[15] = {0x1p+1f, 0x1p+1f, 0x1.0001f8p+1f, -0x1.0a3d7p+1f, 0x1.0001fap+1f, 0x1.eb851ep+0f,
                         0x1.947ae2p+1f, 0x1p+1f, 0x1.d70a3ep+0f, 0x1.1eb852p+1f, 0x1p+1f, 0x1.c28f5cp+0f,
                         0x1.28f5c2p+1f, 0x1.0000fcp+1f, 0x1.ae147ap-126f};
  timing::CubicPath<float, 3, 8> path;
  ASSERT_EQ(path.fit(pts, 5, 0), timing::Status::Ok);
  static timing::TimeOptimal<Tr, 16> planner;
  auto lim = timing::Limits<float, 3, 3>::symmetric(Vec3<float>::Constant(40.0f));
  lim.use_motors = true;
  const float J[3] = {0x1.a36e2ep-18f, 0x1.a36e2ep-14f, 0x1.a9fe2ep+117f};
  const float b[3] = {0.0f, 0x1p-135f, 0x1.57403p-127f};
  for (int k = 0; k < 3; ++k) {
    sim::DCMotorParams<float>& mo = lim.motor[k];
    mo.R = 1.0f;
    mo.Kt = 0x1.99999ap-5f;
    mo.J = J[k];
    mo.b = b[k];
    mo.gear = 30.0f;
    mo.v_supply = 24.0f;
  }
  ASSERT_TRUE(lim.valid());
  timing::Options<float> opt;
  opt.grid = 12;
  carpal::DynamicsOptions<float> dyn;
  dyn.method = carpal::Method::VirtualWork;
  const timing::Report<float> r = planner.plan_joint(m, path, lim, opt, dyn);
  EXPECT_EQ(r.status, timing::Status::NonFiniteInput);
  EXPECT_GE(r.index, 0);
  EXPECT_EQ(planner.grid(), 0);
  EXPECT_EQ(planner.duration(), 0.0f);
  // With that rotor at 1.6e-5 kg m^2 the rows are in range and the passes run (here the
  // problem is Infeasible at interval 9, a verdict of the LPs, not a range refusal).
  lim.motor[2].J = 1.6e-5f;
  const timing::Report<float> r2 = planner.plan_joint(m, path, lim, opt, dyn);
  EXPECT_NE(r2.status, timing::Status::NonFiniteInput);
  if (timing::ok(r2.status)) EXPECT_LE(planner.worst_violation(4), 2e-3f);
}

// timing_fuzz (session 11, campaign seed 19, 1,787 s; also on session 10's kernels): a float
// Carpal Wrist joint path (two samples, angles of 9e11 rad) under |tau| <= 40 and DC motors of
// 9e11 everything (reflected inertia 7.5e35). In the second voltage pass the forward pass at
// x = 3.69e-24 (the controllable maximum) took u = U(x) = -2.2e-19 from a linearized voltage
// row whose terms (3e-12) cancelled there, below the torque row's L(x) = -7.5e-34: x + 2 h u
// went below 0, the plan stopped at mid-path and broke tau_lo by 25 % at grid points 5 and 6.
// A greedy bound below its own rounding now defers to L(x) (TimeOptimal::greedy_u).
TEST(FuzzRegression, TimingSwampedBoundDefersToTheLowerBound) {
  using Tr = carpal::CarpalTraits<float>;
  using Planner = timing::TimeOptimal<Tr, 16>;
  const carpal::CarpalModel<float> m;
  const float pts[6] = {0x1.a6a6a6p+39f, 0x1.a6a6a6p+39f, 0x1.98a6a6p-5f,
                        0x1.a76e2ep+39f, 0x1.a6a6a6p+39f, 0x1.5ea6a6p+34f};
  timing::CubicPath<float, 3, 8> path;
  ASSERT_EQ(path.fit(pts, 2, 0), timing::Status::Ok);
  static Planner planner;
  auto lim = timing::Limits<float, 3, 3>::symmetric(Vec3<float>::Constant(40.0f));
  lim.tau_hi(2) = 0x1.41p+5f;
  lim.use_motors = true;
  const float R[3] = {1.0f, 0x1.a6a6a6p+39f, 0x1.a6a6a6p+39f}, Kt[3] = {0x1.a7999ap+39f, 0x1.a6a6a6p+39f, 0x1.96a6a6p+39f},
              J[3] = {0x1.a6a6a6p+39f, 0x1.4cp-143f, 0x1.a6a6a6p+39f}, b[3] = {0x1.a6a6a6p+39f, 0x1.a6a70cp+39f, 0x1.a6a6a6p+39f},
              gear[3] = {0x1.a6a6a6p+39f, 0x1.a6a6a2p+39f, 0x1.a6a6a6p+37f};
  for (int k = 0; k < 3; ++k) {
    sim::DCMotorParams<float>& mo = lim.motor[k];
    mo.R = R[k];
    mo.Kt = Kt[k];
    mo.J = J[k];
    mo.b = b[k];
    mo.gear = gear[k];
    mo.v_supply = 0x1.a6a6a6p+39f;
  }
  ASSERT_TRUE(lim.valid());
  timing::Options<float> opt;
  opt.grid = 12;
  opt.subdivisions = 2;
  opt.voltage_passes = 2;
  const timing::Report<float> r = planner.plan_joint(m, path, lim, opt);
  ASSERT_EQ(r.status, timing::Status::Ok);
  ASSERT_EQ(planner.grid(), 12);
  // Every torque within its limits at every grid point, with the u of either adjacent interval
  // (the harness's check; before the fix: -49.8 and -50.1 N m at points 5 and 6).
  for (int i = 0; i <= planner.grid(); ++i) {
    const auto& pt = planner.point(i * opt.subdivisions);
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 && i == planner.grid()) || (side == 1 && i == 0)) continue;
      const double u = planner.sdd(side == 0 ? i : i - 1), x = planner.x(i);
      for (int k = 0; k < 3; ++k) {
        const double arm = double(gear[k]) * double(gear[k]) * double(J[k]);
        const double A = double(pt.a(k)) + arm * double(pt.dq(k)), B = double(pt.b(k)) + arm * double(pt.ddq(k));
        const double tau = A * u + B * x + double(pt.c(k));
        const double size = std::abs(A * u) + std::abs(B * x) + std::abs(double(pt.c(k)));
        EXPECT_LE(tau, double(lim.tau_hi(k)) + 1e-4 * (size + 40)) << i << " " << k;
        EXPECT_GE(tau, double(lim.tau_lo(k)) - 1e-4 * (size + 40)) << i << " " << k;
      }
    }
    if (i > 0 && i < planner.grid()) EXPECT_GT(planner.x(i), 0.0f) << i;  // no stop at mid-path (x6 was 0)
  }
}

// timing_fuzz (session 11, campaign seed 19's successor, seed 20, 1,053 s; also on session 10's
// kernels): a float Carpal Wrist joint path whose knots put one grid interval three float ulps
// of s long (1.8e-7 at s = 0.54, in a path of 7e19): x moved four ulps over it, so u = 21.3
// carried a rounding of ~5 and the torque at grid point 1 was -40.51 against tau_lo = -40. An
// interval shorter than 1024 eps of the path's length is now refused (NonMonotonePath: its
// samples repeat at the path's resolution).
TEST(FuzzRegression, TimingIntervalOfAFewUlpsIsRefused) {
  using Tr = carpal::CarpalTraits<float>;
  const carpal::CarpalModel<float> m;
  const float pts[15] = {0x1.99999ap-3f, 0x1.333334p-2f, 0x1.99999ap-2f, 0x1p-149f, 0x1.34p-142f, 0x1.679a7ep-23f,
                         0x1.e566p-134f, 0.0f, 0.0f, 0.0f, -0x1p+65f, -0x1.7ep+25f, 0x1.e8p-144f, 0.0f, 0.0f};
  timing::CubicPath<float, 3, 8> path;
  ASSERT_EQ(path.fit(pts, 5, 0), timing::Status::Ok);
  static timing::TimeOptimal<Tr, 16> planner;
  const auto lim = timing::Limits<float, 3, 3>::symmetric(Vec3<float>::Constant(40.0f));
  timing::Options<float> opt;
  opt.grid = 12;
  const timing::Report<float> r = planner.plan_joint(m, path, lim, opt);
  EXPECT_EQ(r.status, timing::Status::NonMonotonePath);
  EXPECT_EQ(planner.grid(), 0);
  EXPECT_EQ(planner.duration(), 0.0f);
  // A float path of ordinary samples still plans at the binding's largest grid (4,000).
  const float ok_pts[9] = {0.2f, 0.3f, 0.4f, 0.25f, 0.35f, 0.45f, 0.3f, 0.3f, 0.5f};
  ASSERT_EQ(path.fit(ok_pts, 3, 0), timing::Status::Ok);
  static timing::TimeOptimal<Tr, 4000> fine;
  opt.grid = 4000;
  EXPECT_EQ(fine.plan_joint(m, path, lim, opt).status, timing::Status::Ok);
}

// timing_fuzz (session 10, campaign seed 16, 2,004 s): a float Delta joint path (two samples)
// with path-speed limits (7.3e-12, 40, 2.1e-27): the plan returned Ok with x = 1,600 where the
// third allows x <= 1.9e-4 (dp = 1.5e-25): the row dp^2 x <= pd_max^2 had both squares
// underflow to 0. The rows are now (dp / pd_max)^2 x <= 1 (and the joint-speed ones alike):
// the plan holds the limit to float's rounding.
TEST(FuzzRegression, TimingSpeedRowsAreScaleFree) {
  using Tr = delta::DeltaTraits<float>;
  const delta::DeltaModel<float> m;
  const float pts[6] = {0x1.01fap-37f, 0x1.4001fap+5f, 0x1.000042p-63f, 0x1.08p-143f, 0x0p+0f, 0x1.0004p-63f};
  timing::CubicPath<float, 3, 8> path;
  ASSERT_EQ(path.fit(pts, 2, 2), timing::Status::Ok);
  static timing::TimeOptimal<Tr, 16> planner;
  timing::Limits<float, 3, 3> lim;
  lim.pd_max = Vec3<float>(0x1.01fap-37f, 0x1.4001fap+5f, 0x1.520042p-89f);
  ASSERT_TRUE(lim.valid());
  timing::Options<float> opt;
  opt.grid = 3;
  ASSERT_EQ(planner.plan_joint(m, path, lim, opt).status, timing::Status::Ok);
  double peak = 0;
  for (int i = 0; i <= planner.grid(); ++i) {
    const double dp = planner.point(i * opt.subdivisions).dp(2), pv = lim.pd_max(2);
    peak = std::max(peak, dp * dp * double(planner.x(i)) / (pv * pv));
  }
  EXPECT_LE(peak, 1 + 1e-3);
  EXPECT_GE(peak, 0.99);  // the limit is active: the plan runs at it
  // The same for a joint-speed limit among float's small numbers: |thetad_0| <= 1e-20 rad/s
  // on a path whose dq_0 is ~1e-20 of the others'.
  timing::Limits<float, 3, 3> lv;
  lv.thetad_max = Vec3<float>(1e-20f, 40.0f, 40.0f);
  const float pj[6] = {1e-20f, 0.0f, 0.0f, 2e-20f, 0.2f, 0.1f};
  ASSERT_EQ(path.fit(pj, 2, 2), timing::Status::Ok);
  ASSERT_EQ(planner.plan_joint(m, path, lv, opt).status, timing::Status::Ok);
  for (int i = 0; i <= planner.grid(); ++i) {
    const double dq = planner.point(i * opt.subdivisions).dq(0);
    EXPECT_LE(dq * dq * double(planner.x(i)), 1e-40 * (1 + 1e-3)) << i;
  }
}

// derivatives_fuzz (session 9, campaign seed 14): a double 3-RPS (Lagrange, tolerances off) with
// a platform of r = h = 2.05e-81 m on legs of 0.95 m and a base of 2e-7 m. The platform's
// orientation moves through 1 / r (|M| = 6e146), and below r ~ 1e-50 the dual-number dM/dq lost
// every digit: coriolis_matrix gave C qd = -1.5e198 where h - g = -1.5e146. A length at or under
// 64 eps of the robot's largest is below its precision: create refuses it in every family (as
// the Delta's since session 8), and one just above it keeps C qd = h - g.
TEST(FuzzRegression, LengthBelowTheRobotsPrecisionIsRefused) {
  using Tr = rps3::RPS3Traits<double, rps3::Actuation::Revolute>;
  rps3::RPS3Params<double> p = rps3::staicu_example<double>();
  p.l0 = 1.96393e-07;
  p.r = p.h = p.lambda0 = p.mp = 2.0547e-81;
  rps3::RPS3Model<double> m;
  EXPECT_EQ(rps3::RPS3Model<double>::create(p, m), Status::InvalidParameters);
  EXPECT_DOUBLE_EQ(rps3::length_precision(p), 64 * std::numeric_limits<double>::epsilon() * p.l2);  // the legs'
  rps3::DynamicsOptions<double> opt;
  opt.method = rps3::Method::Lagrange;
  opt.tol.min_actuation = opt.tol.min_constraint = 2.0547e-81;
  const Vec3<double> q = Vec3<double>::Constant(2.0547e-81), qd(1.0, 0.5, -0.2);
  for (const double r : {1e-13, 1e-10, 1e-6}) {
    p.r = p.h = r;
    ASSERT_EQ(rps3::RPS3Model<double>::create(p, m), Status::Ok) << r;
    Mat3<double> C;
    Vec3<double> h, g;
    ASSERT_EQ(coriolis_matrix<Tr>(m, q, qd, C, opt), Status::Ok) << r;
    ASSERT_EQ(bias<Tr>(m, q, qd, h, opt), Status::Ok) << r;
    ASSERT_EQ(gravity_torques<Tr>(m, q, g, opt), Status::Ok) << r;
    const Vec3<double> hg = h - g;
    EXPECT_LE((C * qd - hg).cwiseAbs().maxCoeff(), 1e-6 * hg.cwiseAbs().maxCoeff()) << r;
  }
  for (const char* which : {"r", "h", "l0", "l2"}) {
    rps3::RPS3Params<double> q2 = rps3::staicu_example<double>();
    double& v = which[0] == 'r' ? q2.r : which[0] == 'h' ? q2.h : which[1] == '0' ? q2.l0 : q2.l2;
    v = 1e-15;  // under 64 eps of whichever length is then the largest (>= 0.95 m)
    EXPECT_EQ(rps3::RPS3Model<double>::create(q2, m), Status::InvalidParameters) << which;
  }
  // float: the same rule in float's precision
  rps3::RPS3Params<float> pf = rps3::staicu_example<float>();
  pf.r = 1e-6f;
  rps3::RPS3Model<float> mf;
  EXPECT_EQ(rps3::RPS3Model<float>::create(pf, mf), Status::InvalidParameters);
  pf.r = 1e-4f;
  EXPECT_EQ(rps3::RPS3Model<float>::create(pf, mf), Status::Ok);
  // The Carpal Wrist: a base radius at or under 64 eps of l (and the converse).
  carpal::CarpalParams<double> c = carpal::canfield1997_prototype<double>();
  carpal::CarpalModel<double> mc;
  c.b = carpal::length_precision(c);
  EXPECT_EQ(carpal::CarpalModel<double>::create(c, mc), Status::InvalidParameters);
  c.b = 2 * carpal::length_precision(c);
  EXPECT_EQ(carpal::CarpalModel<double>::create(c, mc), Status::Ok);
  c = carpal::canfield1997_prototype<double>();
  c.l = 1e-20;
  EXPECT_EQ(carpal::CarpalModel<double>::create(c, mc), Status::InvalidParameters);
}

// h - g of a Carpal Wrist in its scalar S at a double state, in double.
template <class S>
Vec3<double> carpal_bias_less_gravity(const carpal::CarpalModel<S>& model, const Vec3<double>& qd, const Vec3<double>& q,
                                      carpal::Method method, bool tolerances_off, Status& st) {
  carpal::DynamicsOptions<S> o;
  o.method = method;
  if (tolerances_off) o.tol.min_serial = o.tol.min_parallel = o.tol.min_normal_z = o.tol.min_constraint = S(0);
  Vec3<S> h, g;
  st = bias<carpal::CarpalTraits<S>>(model, q.cast<S>(), qd.cast<S>(), h, o);
  if (ok(st)) st = gravity_torques<carpal::CarpalTraits<S>>(model, q.cast<S>(), g, o);
  return Vec3<double>((h - g).template cast<double>());
}

// derivatives_fuzz (session 10, campaign seed 16, 674 s): the float prototype wrist at
// theta = (1, 1.9297, 1.2697), a parallel measure of 4.5e-6 that the default min_parallel of
// 1e-6 accepted: virtual work gave h - g = (-81.6, -1.9, -62.1) where double and float's own
// Lagrangian give (-31.8, -0.80, -25.0), and C qd missed both. The route solves with G_s for
// the rates and again for the bias (docs/carpal.md, "Singularities"). Float's default is now
// sqrt(eps) = 3.5e-4: that pose is Singular; double (1e-6) computes it to 1e-8, and the
// Lagrangian keeps float's 1e-6 at any measure.
TEST(FuzzRegression, FloatCarpalNearItsParallelSingularity) {
  EXPECT_FLOAT_EQ(carpal::Tolerances<float>().min_parallel, std::sqrt(std::numeric_limits<float>::epsilon()));
  EXPECT_EQ(carpal::Tolerances<double>().min_parallel, 1e-6);
  const carpal::CarpalModel<float> mf;
  const carpal::CarpalModel<double> md;
  const Vec3<double> qd(-0.597436488, -2.84637213, -3.0);
  Status st;
  const Vec3<double> q(1.0, 1.92970169, 1.26971853);
  carpal_bias_less_gravity(mf, qd, q, carpal::Method::VirtualWork, false, st);
  EXPECT_EQ(st, Status::Singular);  // float's default refuses the pose
  const Vec3<double> ref = carpal_bias_less_gravity(md, qd, q, carpal::Method::Lagrange, false, st);
  ASSERT_EQ(st, Status::Ok);
  EXPECT_NEAR(ref(0), -31.8251, 1e-3);
  const Vec3<double> vw = carpal_bias_less_gravity(md, qd, q, carpal::Method::VirtualWork, false, st);
  ASSERT_EQ(st, Status::Ok);
  EXPECT_LE((vw - ref).cwiseAbs().maxCoeff(), 1e-6 * ref.cwiseAbs().maxCoeff());
  const Vec3<double> lf = carpal_bias_less_gravity(mf, qd, q, carpal::Method::Lagrange, true, st);
  ASSERT_EQ(st, Status::Ok);
  EXPECT_LE((lf - ref).cwiseAbs().maxCoeff(), 1e-4 * ref.cwiseAbs().maxCoeff());
  // Above float's default (a measure of 9.1e-4 at theta_0 = 0.99): Ok, to two digits.
  const Vec3<double> q2(0.99, 1.92970169, 1.26971853);
  const Vec3<double> ref2 = carpal_bias_less_gravity(md, qd, q2, carpal::Method::Lagrange, false, st);
  ASSERT_EQ(st, Status::Ok);
  const Vec3<double> vw2 = carpal_bias_less_gravity(mf, qd, q2, carpal::Method::VirtualWork, false, st);
  ASSERT_EQ(st, Status::Ok);
  EXPECT_LE((vw2 - ref2).cwiseAbs().maxCoeff(), 3e-2 * ref2.cwiseAbs().maxCoeff());
}

// timing_fuzz (session 9, campaign seed 14, 1,383 s): a float Carpal Wrist joint plan capped at
// sd_max = 1.08e-19 and asked to end at 40 returned Ok with sd = 40 at its last grid point: the
// backward pass fixes x there to end_speed^2 and nothing compared it with the cap. A start or
// end speed above sd_max contradicts the options: InvalidParameters, the plan left empty; at
// the cap exactly it plans, and no grid point goes above the cap.
TEST(FuzzRegression, TimingEndSpeedAboveTheSpeedCapIsRefused) {
  using Lim = SmallFloatPlan::Lim;
  static SmallFloatPlan fx;
  ASSERT_TRUE(fx.ready);
  auto& planner = fx.planner;
  const Lim lim = Lim::symmetric(Lim::VecN::Constant(40.0f));
  for (const float cap : {1.0842e-19f, 0.05f, 2.0f}) {
    fx.opt = timing::Options<float>();
    fx.opt.grid = 12;
    fx.opt.sd_max = cap;
    for (int which = 0; which < 2; ++which) {
      float& speed = which == 0 ? fx.opt.start_speed : fx.opt.end_speed;
      speed = std::nextafter(cap, 1e30f);
      EXPECT_EQ(fx.plan(lim).status, timing::Status::InvalidParameters) << cap << " " << which;
      EXPECT_EQ(planner.grid(), 0);
      EXPECT_EQ(planner.duration(), 0.0f);
      speed = 40.0f;
      EXPECT_EQ(fx.plan(lim).status, timing::Status::InvalidParameters) << cap << " " << which;
      speed = cap;  // at the cap: plans (or is infeasible by the torque limits), never above it
      const timing::Report<float> r = fx.plan(lim);
      if (timing::ok(r.status))
        for (int i = 0; i <= planner.grid(); ++i) EXPECT_LE(planner.sd(i), cap * (1 + 1e-6f)) << cap << " " << i;
      speed = 0.0f;
    }
  }
  fx.opt = timing::Options<float>();
  fx.opt.grid = 12;
}

// timing_fuzz (session 6, campaign seed 8, 96,532 executions): a double 3-RPS joint path of
// 2.2e-307 rad at 12 grid points had steps of 1.9e-308, among the subnormals; the LPs'
// x + 2 ds u lost their relative rounding and the plan decelerated at 8.5e19 against a torque
// limit that allowed 23. A grid step below min / eps is refused (EmptyPath: no grid of the
// scalar resolves that path), and a path whose steps are just above it plans within its limits.
TEST(FuzzRegression, TimingGridStepAmongTheSubnormalsIsRefused) {
  using Tr = rps3::RPS3Traits<double, rps3::Actuation::Revolute>;
  using Lim = timing::Limits<double, 3, 3>;
  static timing::TimeOptimal<Tr, 64> planner;  // ~ the planner's size: off the stack
  rps3::RPS3Model<double> m;
  ASSERT_EQ(rps3::RPS3Model<double>::create(rps3::staicu_example<double>(), m), Status::Ok);
  const Lim lim = Lim::symmetric(Lim::VecN::Constant(1e3));
  timing::Options<double> opt;
  opt.grid = 12;
  const double tiny = std::numeric_limits<double>::min() / std::numeric_limits<double>::epsilon();
  for (const double scale : {1e-307, 1e-292, 1e-270, 1e-3}) {
    // joint offsets from the central pose along a bent path of length ~ 3 scale
    const double pts[9] = {0, 0, 0, scale, 0.5 * scale, 0, 2 * scale, 2 * scale, scale};
    timing::CubicPath<double, 3, 8> path;
    ASSERT_EQ(path.fit(pts, 3), timing::Status::Ok) << scale;
    const timing::Report<double> r = planner.plan_joint(m, path, lim, opt);
    if (path.length() / (opt.grid * opt.subdivisions) < 0.5 * tiny) {
      EXPECT_EQ(r.status, timing::Status::EmptyPath) << scale;
      EXPECT_EQ(planner.grid(), 0);
      EXPECT_EQ(planner.duration(), 0.0);
    } else if (path.length() / (opt.grid * opt.subdivisions) > 2 * tiny) {
      ASSERT_EQ(r.status, timing::Status::Ok) << scale;
      EXPECT_GT(planner.duration(), 0.0);
      EXPECT_LE(planner.worst_violation(8), 1e-3) << scale;  // every limit, between grid points too
    }
  }
}

// derivatives_fuzz (session 6, campaign seed 6, 3,543 executions): a float 3-RPS (revolute) at
// its central pose moving at qd = (0, 540, 0.64) rad/s. The column route formed M from
// tau(qd, e_j) - h with |h| ~ 1e7 |M|: float kept no digit of M (the forward dynamics' M had
// 26 on its diagonal for 14.85 and lost the circulant symmetry of the pose), and d qdd / d tau
// was the inverse of that. The columns are now formed at a scaled acceleration c e_j
// (core/joint_space.hpp), and M at any speed is M at rest to sqrt(eps) (2.4e-4 in float) or better.
TEST(FuzzRegression, ColumnMassMatrixOfAFastStateKeepsItsDigits) {
  using Tr = rps3::RPS3Traits<float, rps3::Actuation::Revolute>;
  rps3::RPS3Model<float> m;
  ASSERT_EQ(rps3::RPS3Model<float>::create(rps3::staicu_example<float>(), m), Status::Ok);
  const rps3::DynamicsOptions<float> opt;
  const Eigen::Vector3f q = Eigen::Vector3f::Zero();
  Eigen::Matrix3f M0;
  ASSERT_EQ(mass_matrix<Tr>(m, q, M0, opt), Status::Ok);
  // the central pose: a circulant M (three legs alike)
  EXPECT_NEAR(M0(0, 0), M0(1, 1), 1e-5f * M0.norm());
  EXPECT_NEAR(M0(0, 1), M0(1, 2), 1e-5f * M0.norm());
  Tr::Configuration cfg;
  ASSERT_EQ(Tr::configure(m, q, cfg, opt), Status::Ok);
  for (const float w : {0.0f, 5.0f, 540.0f, 1e4f, 3e4f}) {
    const Eigen::Vector3f qd(0, w, w * 1.19e-3f);
    Eigen::Matrix3f M;
    Eigen::Vector3f h;
    ASSERT_EQ(mass_matrix_and_bias<Tr>(m, cfg, qd, opt, M, h), Status::Ok) << w;
    EXPECT_LE((M - M0).cwiseAbs().maxCoeff(), 4e-4f * M0.cwiseAbs().maxCoeff()) << w << " |h| = " << h.norm();
    Eigen::Matrix3f dq, dqd, dtau;
    ASSERT_EQ(forward_dynamics_derivatives<Tr>(m, q, qd, Eigen::Vector3f::Zero(), dq, dqd, dtau, opt), Status::Ok);
    EXPECT_LE((M0 * dtau - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff(), 4e-4f) << w;
  }
}

// derivatives_fuzz (session 7, campaign seed 10, 11,778 executions): a float Carpal Wrist (the
// prototype, Lagrange) at qd = (0, 1.4e10, 1.4e10) rad/s, |h| / |M| ~ 2e20. The column route's
// rescaling gains about 1 / eps per pass and stopped after three passes, at c ~ 7e13, where the
// rounding eps |h| / c was still 30 % of M; forward_dynamics returned Ok with that M. The passes
// now go on until M is resolved to sqrt(eps) or c is at the top of the scalar's range.
TEST(FuzzRegression, ColumnMassMatrixOfAVeryFastCarpalWristKeepsItsDigits) {
  using Tr = carpal::CarpalTraits<float>;
  carpal::CarpalModel<float> m;
  ASSERT_EQ(carpal::CarpalModel<float>::create(carpal::canfield1997_prototype<float>(), m), Status::Ok);
  carpal::DynamicsOptions<float> opt;
  opt.method = carpal::Method::Lagrange;
  const Eigen::Vector3f q(2.0f, 2.1f, 1.9f);
  Eigen::Matrix3f M0;
  ASSERT_EQ(mass_matrix<Tr>(m, q, M0, opt), Status::Ok);
  Tr::Configuration cfg;
  ASSERT_EQ(Tr::configure(m, q, cfg, opt), Status::Ok);
  for (const float w : {1e3f, 1e6f, 1e8f, 1.4e10f, 1e12f}) {  // at 1e14 the Lagrange terms overflow
    const Eigen::Vector3f qd(0, w, w);
    Eigen::Matrix3f M;
    Eigen::Vector3f h;
    ASSERT_EQ(mass_matrix_and_bias<Tr>(m, cfg, qd, opt, M, h), Status::Ok) << w;
    EXPECT_LE((M - M0).cwiseAbs().maxCoeff(), 4e-4f * M0.cwiseAbs().maxCoeff())
        << w << " |h| / |M| = " << h.cwiseAbs().maxCoeff() / M0.cwiseAbs().maxCoeff();
    Eigen::Vector3f qdd;
    ASSERT_EQ(forward_dynamics<Tr>(m, q, qd, h, qdd, opt), Status::Ok) << w;  // tau = h: at rest in qdd
    EXPECT_LE(qdd.cwiseAbs().maxCoeff(), 1e-3f) << w;
  }
}

// The same route on a robot whose |h| / |M| is beyond the scalar: an affine test family
// tau = M qdd + h with M = mu I and h = (eta, -eta). Resolving M needs columns at
// c ~ sqrt(eps) eta / mu; where that passes the top of the range (2^126 in float) no scaling
// keeps a digit of M, and the route refuses with NonFiniteInput, outputs zeroed.
template <class S>
struct AffineTestTraits {
  using Scalar = S;
  static constexpr int kDof = 2;
  struct Model {
    S mu, eta;
  };
  struct Options {};
  using JointVector = Eigen::Matrix<S, 2, 1>;
  struct Configuration {};
  static Status configure(const Model&, const JointVector&, Configuration&, const Options&) noexcept { return Status::Ok; }
  static Status efforts(const Model& m, const Configuration&, const JointVector&, const JointVector& qdd,
                        const Options&, JointVector& tau) noexcept {
    tau = m.mu * qdd + JointVector(m.eta, -m.eta);
    return Status::Ok;
  }
};

template <class S>
void expect_affine_column_route(S mu, S eta, bool resolvable) {
  using Tr = AffineTestTraits<S>;
  const typename Tr::Model m{mu, eta};
  typename Tr::Configuration cfg;
  Eigen::Matrix<S, 2, 2> M = Eigen::Matrix<S, 2, 2>::Constant(S(7));
  typename Tr::JointVector h = Tr::JointVector::Constant(S(7));
  const Status st = mass_matrix_and_bias_by_columns<Tr>(m, cfg, Tr::JointVector::Zero(), {}, M, h);
  if (resolvable) {
    ASSERT_EQ(st, Status::Ok) << mu << " " << eta;
    EXPECT_LE((M - mu * Eigen::Matrix<S, 2, 2>::Identity()).cwiseAbs().maxCoeff(),
              4 * std::sqrt(std::numeric_limits<S>::epsilon()) * mu)
        << mu << " " << eta;
    EXPECT_EQ(h(0), eta);
  } else {
    EXPECT_EQ(st, Status::NonFiniteInput) << mu << " " << eta;
    EXPECT_TRUE(M.isZero(0));
    EXPECT_TRUE(h.isZero(0));
  }
}

TEST(FuzzRegression, ColumnMassMatrixBeyondTheScalarIsRefused) {
  expect_affine_column_route<float>(1.0f, 1e3f, true);
  expect_affine_column_route<float>(1e-10f, 1e10f, true);    // |h| / |M| = 1e20: four passes
  expect_affine_column_route<float>(1e-30f, 1e8f, true);     // 1e38, c ~ 2.4e34
  expect_affine_column_route<float>(1e-30f, 1e30f, false);   // 1e60
  expect_affine_column_route<float>(1e-38f, 3e38f, false);   // 3e76, M subnormal
  expect_affine_column_route<double>(1.0, 1e3, true);
  expect_affine_column_route<double>(1e-100, 1e100, true);   // 1e200: nine passes
  expect_affine_column_route<double>(1e-150, 1e150, true);   // 1e300, c ~ 1.5e292
  expect_affine_column_route<double>(1e-200, 1e200, false);  // 1e400
}
// derivatives_fuzz (session 8, campaign seed 11, 35,825 executions): a double Carpal Wrist with
// its singularity tests off, a leg at 0 rad (outside its workspace, near a singular pose), at
// qd = (-2, -8,578, -8,578) rad/s. |h| / |M| = 5.2e7 is just below the column route's test
// (6.7e7), but the efforts cancel terms up to 200 |h| there, and M came out 2.4e-6 off (M dqdd/dtau
// was 1.3e-6 from I). The asymmetry of the columns now triggers the rescaling too: M to sqrt(eps).
TEST(FuzzRegression, ColumnMassMatrixSeesTheCancellationInsideTheEfforts) {
  using Tr = carpal::CarpalTraits<double>;
  carpal::CarpalModel<double> m;
  ASSERT_EQ(carpal::CarpalModel<double>::create(carpal::canfield1997_prototype<double>(), m), Status::Ok);
  for (const auto method : {carpal::Method::VirtualWork, carpal::Method::Lagrange}) {
    carpal::DynamicsOptions<double> opt;
    opt.method = method;
    opt.tol.min_serial = opt.tol.min_parallel = opt.tol.min_normal_z = -1;  // the singularity tests off
    const Eigen::Vector3d q(0, 2, 2);
    Eigen::Matrix3d M0;
    ASSERT_EQ(mass_matrix<Tr>(m, q, M0, opt), Status::Ok);
    Tr::Configuration cfg;
    ASSERT_EQ(Tr::configure(m, q, cfg, opt), Status::Ok);
    for (const double w : {1e2, 1e3, 4e3, 8577.51, 1.2e4, 1e5}) {
      const Eigen::Vector3d qd(-2, -w, -w);
      Eigen::Matrix3d M;
      Eigen::Vector3d h;
      ASSERT_EQ(mass_matrix_and_bias<Tr>(m, cfg, qd, opt, M, h), Status::Ok) << w;
      EXPECT_LE((M - M0).cwiseAbs().maxCoeff(), 1.5e-8 * M0.cwiseAbs().maxCoeff())
          << int(method) << " " << w << " |h| / |M| = " << h.cwiseAbs().maxCoeff() / M0.cwiseAbs().maxCoeff();
    }
  }
}

}  // namespace

// derivatives_fuzz seed 13 (session 8): a float Carpal Wrist of l = 3.4e-38 m at rates ~3e-10
// rad/s. The closure's velocity products l thd^2 (~3e-57) were formed in metres and flushed to 0
// below float's subnormals; with them went the distal plate's rotation, which carries the bias:
// h - g came out 1e6 times too small (1.8e-35 against 3.0e-29). The acceleration analysis now
// works in units of l (closure_bias_per_length). The same wrist at every size, float against
// double, both methods, h - g and the tool-space round trip's joint accelerations.
TEST(FuzzRegression, TinyCarpalWristKeepsItsVelocityProducts) {
  for (const double size : {1.0, 1e-20, 4.9e-37}) {  // l = 0.07 m down to 3.4e-38 m
    carpal::CarpalParams<double> pd;
    pd.l *= size;
    pd.b *= size;
    pd.tool_com *= size;
    pd.tool_mass = 2.5e-35;
    pd.base_leg = carpal::slender_leg(0.05, pd.l);
    pd.distal_leg = carpal::slender_leg(0.05, pd.l);
    pd.base_leg.inertia = Eigen::Vector3d(1e-12, 1e-10, 1e-10);  // raw inertias: not scaled with l
    pd.distal_leg.inertia = pd.base_leg.inertia;
    pd.gravity.setZero();  // h = the velocity terms alone (g's rounding would hide them)
    carpal::CarpalParams<float> pf;
    pf.gravity.setZero();
    pf.l = float(pd.l); pf.b = float(pd.b); pf.tool_com = pd.tool_com.cast<float>(); pf.tool_mass = float(pd.tool_mass);
    pf.base_leg.mass = float(pd.base_leg.mass); pf.base_leg.com = float(pd.base_leg.com);
    pf.base_leg.inertia = pd.base_leg.inertia.cast<float>();
    pf.distal_leg = pf.base_leg;
    carpal::CarpalModel<double> md;
    carpal::CarpalModel<float> mf;
    ASSERT_EQ(carpal::CarpalModel<double>::create(pd, md), Status::Ok) << size;
    ASSERT_EQ(carpal::CarpalModel<float>::create(pf, mf), Status::Ok) << size;
    const Eigen::Vector3d q(2.0, 2.1, 1.9), qd(1e-22, -3.2e-10, 2e-10);
    for (const auto method : {carpal::Method::VirtualWork, carpal::Method::Lagrange}) {
      carpal::DynamicsOptions<double> od;
      carpal::DynamicsOptions<float> of;
      od.method = method;
      of.method = method;
      Eigen::Vector3d hd, gd;
      Eigen::Vector3f hf, gf;
      ASSERT_EQ(carpal::bias(md, q, qd, hd, od), Status::Ok) << size;
      ASSERT_EQ(carpal::gravity_torques(md, q, gd, od), Status::Ok) << size;
      ASSERT_EQ(carpal::bias(mf, Eigen::Vector3f(q.cast<float>()), Eigen::Vector3f(qd.cast<float>()), hf, of), Status::Ok) << size << " method " << int(method);
      ASSERT_EQ(carpal::gravity_torques(mf, Eigen::Vector3f(q.cast<float>()), gf, of), Status::Ok);
      const Eigen::Vector3d vd = hd - gd, vf = (hf - gf).cast<double>();
      ASSERT_GT(vd.cwiseAbs().maxCoeff(), 1e-35) << size;
      EXPECT_LE((vf - vd).cwiseAbs().maxCoeff(), 1e-3 * vd.cwiseAbs().maxCoeff())
          << "l = " << pd.l << " method " << int(method) << ": float " << vf.transpose() << ", double " << vd.transpose();
    }
    // Tool space to joints (joint_acceleration) and back (normal_acceleration), in float.
    const Eigen::Vector3f x(0.4f, 0.3f, float(0.8 * pd.l)), xd(2e-10f, -3e-10f, 0.0f), xdd(1e-19f, 2e-19f, 0.0f);
    carpal::CarpalMotion<float> tool, joints;
    ASSERT_EQ(carpal::motion_from_tool(mf, x, xd, xdd, tool), Status::Ok) << size;
    ASSERT_GT(tool.thetadd.cwiseAbs().maxCoeff(), 0.0f) << size;
    ASSERT_EQ(carpal::motion_from_joints(mf, tool.pose.theta, tool.thetad, tool.thetadd, joints), Status::Ok) << size;
    const float w2 = 9e-20f;  // |xd|^2: the velocity products' size
    EXPECT_LE((joints.sdd - tool.sdd).head<2>().cwiseAbs().maxCoeff(), 1e-3f * w2) << size;
    EXPECT_LE((joints.omegad - tool.omegad).cwiseAbs().maxCoeff(), 1e-3f * w2) << size;
  }
}

// Similar robots: every length times k, every mass over k^2 (inertias m r^2 unchanged). M(q) and
// h(q, qd) - g(q) are then the same at every k (with the prismatic 3-RPS's joints, lengths, in
// units of k: rates times k, forces over k), so a kernel that is scale-free in its velocity
// analysis gives the same torques. Found by this test (session 9) and fixed: the 3-RPS's Lagrange
// multiplier system compared pivots of mixed units (Singular at k = 1e15 and 1e-15, double); its
// prismatic Newton stop was absolute in metres (NotConverged at k = 1e8 in double, 16 % off at
// 1e-8 in float); the Carpal Wrist's Lagrangian squared velocities in metres (95 % off in float at
// k = 1e-15, 1e-10 rad/s). The Delta's velocity analysis forms products of two lengths and two
// rates in SI units: in float it holds from k = 1e-8 to 1e8 and is not asked beyond (at 1e-15 and
// 1e-10 rad/s its h - g is lost, at 1e15 and 1e5 rad/s refused as NonFiniteInput; docs/robustness.md).
namespace similar {

struct Case {
  Status status;
  Eigen::Vector3d h;
};

template <class S>
Case delta_bias(double k, int method, const Eigen::Vector3d& qd) {
  delta::DeltaParams<S> p;
  p.R *= S(k); p.r *= S(k); p.L *= S(k); p.l *= S(k); p.c1 *= S(k); p.w *= S(k);
  p.m1 = S(0.65 / (k * k)); p.m2 = S(0.375 / (k * k)); p.mP = S(2.5 / (k * k));
  p.g0 = S(0);
  delta::DeltaModel<S> m;
  Case c{delta::DeltaModel<S>::create(p, m), Eigen::Vector3d::Zero()};
  if (!ok(c.status)) return c;
  delta::DynamicsOptions<S> o;
  o.method = delta::Method(method);
  Vec3<S> h;
  c.status = delta::bias(m, Vec3<S>(S(0.3), S(0.5), S(0.1)), Vec3<S>(qd.cast<S>()), h, o);
  c.h = h.template cast<double>();
  return c;
}

template <class S>
Case rps3_bias(double k, int method, const Eigen::Vector3d& qd) {
  rps3::RPS3Params<S> p;
  p.l0 *= S(k); p.r *= S(k); p.h *= S(k); p.lambda0 *= S(k); p.l1 *= S(k); p.l2 *= S(k); p.c1 *= S(k); p.c2 *= S(k);
  p.m1 = S(0.5 / (k * k)); p.m2 = S(0.5 / (k * k)); p.mp = S(5.0 / (k * k));
  p.g0 = S(0);
  rps3::RPS3Model<S> m;
  Case c{rps3::RPS3Model<S>::create(p, m), Eigen::Vector3d::Zero()};
  if (!ok(c.status)) return c;
  const bool prismatic = method >= 2;
  const rps3::Actuation a = prismatic ? rps3::Actuation::Prismatic : rps3::Actuation::Revolute;
  rps3::RPS3Pose<S> pose;
  c.status = rps3::inverse_kinematics(m, Vec3<S>(S(1.2 * k), S(0.05), S(-0.03)), pose);
  if (!ok(c.status)) return c;
  rps3::DynamicsOptions<S> o;
  o.method = rps3::Method(method % 2);
  const double unit = prismatic ? k : 1.0;
  Vec3<S> h;
  c.status = rps3::bias(m, a, prismatic ? pose.lambda : pose.phi, Vec3<S>((qd * unit).cast<S>()), h, o);
  c.h = h.template cast<double>() * unit;
  return c;
}

template <class S>
Case carpal_bias(double k, int method, const Eigen::Vector3d& qd) {
  carpal::CarpalParams<S> p;
  p.l *= S(k); p.b *= S(k); p.tool_com *= S(k);
  p.tool_mass = S(1.24 / (k * k));
  p.base_leg = carpal::slender_leg(S(0.05 / (k * k)), p.l);
  p.distal_leg = p.base_leg;
  p.node_mass = S(0.01 / (k * k));
  p.gravity.setZero();
  carpal::CarpalModel<S> m;
  Case c{carpal::CarpalModel<S>::create(p, m), Eigen::Vector3d::Zero()};
  if (!ok(c.status)) return c;
  carpal::DynamicsOptions<S> o;
  o.method = carpal::Method(method);
  Vec3<S> h;
  c.status = carpal::bias(m, Vec3<S>(S(2.0), S(2.1), S(1.9)), Vec3<S>(qd.cast<S>()), h, o);
  c.h = h.template cast<double>();
  return c;
}

// Every method (and, for the 3-RPS, both actuations) at k and rates w, against k = 1 in double.
template <class Bias, class BiasF>
void check_family(const char* name, int methods, Bias bias_d, BiasF bias_f, double float_tol, double float_k_max) {
  for (int method = 0; method < methods; ++method)
    for (const double w : {1e-10, 1.0, 1e5}) {
      const Eigen::Vector3d qd(0.5 * w, -w, 0.8 * w);
      const Case ref = bias_d(1.0, method, qd);
      ASSERT_EQ(ref.status, Status::Ok) << name << " method " << method;
      const double size = ref.h.cwiseAbs().maxCoeff();
      ASSERT_GT(size, 0.0);
      for (const double k : {1e-15, 1e-8, 1e8, 1e15}) {
        const Case d = bias_d(k, method, qd);
        ASSERT_EQ(d.status, Status::Ok) << name << " method " << method << " k " << k << " w " << w;
        EXPECT_LE((d.h - ref.h).cwiseAbs().maxCoeff(), 1e-12 * size) << name << " double, method " << method << " k " << k << " w " << w;
        if (k > float_k_max || k < 1 / float_k_max) continue;
        const Case f = bias_f(k, method, qd);
        ASSERT_EQ(f.status, Status::Ok) << name << " float, method " << method << " k " << k << " w " << w;
        EXPECT_LE((f.h - ref.h).cwiseAbs().maxCoeff(), float_tol * size) << name << " float, method " << method << " k " << k << " w " << w;
      }
    }
}

}  // namespace similar

TEST(FuzzRegression, SimilarRobotsHaveTheSameTorques) {
  similar::check_family("Delta", 3, similar::delta_bias<double>, similar::delta_bias<float>, 1e-4, 1e8);
  similar::check_family("3-RPS", 4, similar::rps3_bias<double>, similar::rps3_bias<float>, 1e-3, 1e15);
  similar::check_family("Carpal Wrist", 2, similar::carpal_bias<double>, similar::carpal_bias<float>, 1e-4, 1e15);
}

// timing_fuzz (session 12, seed 22, 992 s; the kernels of session 11): a float Carpal Wrist
// joint path of ordinary torques (limits +-40 N m, no motors). At grid point 5 the backward LP
// took x = 3116.67 for feasible with its two active rows 0.0024 apart in u: an upper torque row
// (actuator 2) whose terms of 6.6e4 cancel to a bound of -36.656, and a lower one (actuator 0,
// terms 37) at -36.654 - within the rounding of the first (extreme_x accepts phi >= -tol
// (terms)). The forward pass took u = U(x) = -36.656 and the torque of actuator 0 at grid point
// 6 was 40.92 N m against tau_hi = 40. The forward pass now shares such a gap between the two
// rows in proportion to their rounding (TimeOptimal::greedy_u), reached from its cached bounds
// when the upper one is ill-conditioned (detail::bound_is_ill_conditioned).
TEST(FuzzRegression, TimingIllConditionedUpperBoundSharesTheGap) {
  using Tr = carpal::CarpalTraits<float>;
  const carpal::CarpalModel<float> m;
  const float pts[15] = {0x1p+9f,        0x1p+1f,        0x1p+1f,        0x1.0a3d7p+1f,  0x1p+1f,
                         0x1.eb851ep+0f, 0x1.147ae2p+1f, 0x1p+1f,        0x1.d70a3ep+0f, 0x1.1eb852p+1f,
                         0x1p+1f,        0x1.d28f5cp+0f, 0x1.28f5c2p-1f, 0x1.fdfffep+2f, 0x1.ae5a7ap+0f};
  timing::CubicPath<float, 3, 8> path;
  ASSERT_EQ(path.fit(pts, 5, 0), timing::Status::Ok);
  static timing::TimeOptimal<Tr, 16> planner;
  const auto lim = timing::Limits<float, 3, 3>::symmetric(Vec3<float>::Constant(40.0f));
  timing::Options<float> opt;
  opt.grid = 12;
  opt.subdivisions = 2;
  opt.voltage_passes = 2;
  carpal::DynamicsOptions<float> dyn;
  dyn.method = carpal::Method::VirtualWork;
  const timing::Report<float> r = planner.plan_joint(m, path, lim, opt, dyn);
  ASSERT_EQ(r.status, timing::Status::Ok);
  double worst = 0.0;
  for (int i = 0; i <= planner.grid(); ++i) {
    const auto& pt = planner.point(i * opt.subdivisions);
    for (int side = 0; side < 2; ++side) {
      if ((side == 0 && i == planner.grid()) || (side == 1 && i == 0)) continue;
      const double u = planner.sdd(side == 0 ? i : i - 1), x = planner.x(i);
      for (int k = 0; k < 3; ++k) {
        const double A = double(pt.a(k)), B = double(pt.b(k)), C = double(pt.c(k));
        const double tau = A * u + B * x + C;
        const double size = std::abs(A * u) + std::abs(B * x) + std::abs(C);
        worst = std::max(worst, (std::abs(tau) - 40.0) / (size + 40.0));
        EXPECT_LE(std::abs(tau), 40.0 + 1e-4 * (size + 40)) << i << " " << k;  // 40.92 at point 6 before
      }
    }
  }
  std::printf("[seed 22 plan] %d grid points, duration %.6g s, worst torque excess %.2e of its terms\n",
              planner.grid(), double(planner.duration()), worst);
}
