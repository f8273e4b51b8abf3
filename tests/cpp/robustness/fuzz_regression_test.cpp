// Regression tests of the kernel bugs the libFuzzer harnesses found (docs/robustness.md,
// "Bugs these tests found"); each reproducer also sits in tests/fuzz/corpus/<family>/.
#include <algorithm>
#include <cmath>
#include <limits>

#include "pardyn/carpal.hpp"
#include "pardyn/rps3.hpp"
#include "robustness/robustness_helpers.hpp"

namespace {

using namespace pardyn;
using pardyn_test::all_finite;
using pardyn_test::all_zero;

// delta_fuzz (seed 3): a float Delta of 1e-14 ... 1e-10 m (R = 9.3e-15, r = 1.4e-41 denormal,
// L = 1.5e-10, l = 9.3e-15) gave an FK pose whose closure residual was 28% of the robot's
// size: |a|^2 |b|^2 and |a x b|^2 of the sphere-centre triangle are fourth powers of lengths
// and were denormal (no correct digit). FK now works in units of the triangle's size, so a
// robot scaled by any factor gives the scaled pose (relative residual at rounding level).
template <class S>
void expect_fk_scale_free(double scale, double rel_tol) {
  using delta::DeltaModel;
  using delta::DeltaParams;
  DeltaParams<S> q = delta::brinker2015<S>();
  q.R = S(double(q.R) * scale);
  q.r = S(double(q.r) * scale);
  q.L = S(double(q.L) * scale);
  q.l = S(double(q.l) * scale);
  q.w = S(double(q.w) * scale);
  q.c1 = S(double(q.c1) * scale);
  q.I1 = S(double(q.I1) * scale * scale);
  DeltaModel<S> m;
  ASSERT_EQ(DeltaModel<S>::create(q, m), Status::Ok) << scale;
  DeltaModel<double> unit;
  for (const Vec3<double>& th : {Vec3<double>(0.3, 0.4, 0.5), Vec3<double>(-0.2, 0.9, 0.1), Vec3<double>(1.1, 0.0, -0.4)}) {
    delta::DeltaPose<S> pose;
    ASSERT_EQ(delta::forward_kinematics(m, Vec3<S>(th.cast<S>()), pose), Status::Ok) << scale;
    EXPECT_LT(pardyn_test::delta_closure_residual(m, pose), rel_tol * double(q.l)) << scale;
    Vec3<double> p1;
    ASSERT_EQ(delta::forward_kinematics(unit, th, p1), Status::Ok);
    EXPECT_LT((pose.p.template cast<double>() / scale - p1).norm(), 1e3 * rel_tol) << scale;
  }
}

TEST(FuzzRegression, DeltaForwardKinematicsIsScaleFree) {
  for (double s : {1e-15, 1e-12, 1e-9, 1e-6, 1.0, 1e6, 1e9, 1e12, 1e15}) expect_fk_scale_free<float>(s, 1e-5);
  for (double s : {1e-150, 1e-100, 1e-65, 1e-20, 1.0, 1e20, 1e65, 1e100, 1e150}) expect_fk_scale_free<double>(s, 1e-13);
}

// The fuzzer's own input (float, tests/fuzz/corpus/delta/regress_fk_closure_seed3): FK was
// Ok with a residual of 0.28 times the robot's size; now its residual is at rounding level.
TEST(FuzzRegression, DeltaForwardKinematicsDenormalFloatRobot) {
  delta::DeltaParams<float> q;
  q.R = 9.33454956533004e-15f;
  q.r = 1.440534821325912e-41f;  // denormal
  q.L = 1.5279510989785194e-10f;
  q.l = 9.334580905549089e-15f;
  q.gamma = Vec3<float>(-2.235188064625914e+38f, 9.451024218874032e-15f, 19242611113984.0f);
  q.m1 = 5.605193857299268e-44f;
  q.m2 = 1.9066750652795232e+28f;
  q.mP = 1.8447733409487713e+28f;
  q.c1 = 3.6893167090023793e+19f;
  q.I1 = 1.6941919103050443e-21f;
  q.Im = 1.8447867996932475e+28f;
  q.mE = 1.8447733409487713e+28f;
  q.rP = Vec3<float>::Constant(1.8447733409487713e+28f);
  q.w = 1.7517170234550697e-37f;
  q.g0 = 14660078141440.0f;
  delta::DeltaModel<float> m;
  ASSERT_EQ(delta::DeltaModel<float>::create(q, m), Status::Ok);
  const Vec3<float> th(1.8447733409487713e+28f, 1.8447733409487713e+28f, 1.844784556569168e+28f);
  delta::DeltaPose<float> pose;
  const Status st = delta::forward_kinematics(m, th, pose);
  // The same robot and angles in double decide whether the spheres meet.
  delta::DeltaModel<double> md;
  ASSERT_EQ(m.cast(md), Status::Ok);
  delta::DeltaPose<double> pd;
  const Status sd = delta::forward_kinematics(md, th.cast<double>(), pd);
  EXPECT_EQ(st, sd) << to_string(st) << " vs " << to_string(sd);
  if (ok(st)) {
    const double size = std::max({double(q.R), double(q.L), double(q.l), pose.p.cast<double>().norm()});
    EXPECT_LT(pardyn_test::delta_closure_residual(m, pose), 1e-5 * size);
  } else {
    EXPECT_TRUE(pardyn_test::pose_is_zero(pose));
  }
}

// rps3_fuzz, once the rate cap was lifted (seeds 1, 2, 3: tests/fuzz/corpus/rps3/
// regress_power_overflow_*): inverse_dynamics returned Ok with finite efforts but an
// infinite actuator power tau_i qd_i (efforts 1e283, rates 1e46). Now the call is
// NonFiniteInput with efforts and power zero; moderate states keep Ok.
template <class S>
void expect_power_contract(const Vec3<S>& x, const Vec3<S>& xd, const Vec3<S>& xdd, bool expect_failure) {
  rps3::RPS3Model<S> m;
  for (rps3::Actuation a : {rps3::Actuation::Revolute, rps3::Actuation::Prismatic})
    for (rps3::Method meth : {rps3::Method::VirtualWork, rps3::Method::Lagrange}) {
      rps3::DynamicsOptions<S> opt;
      opt.method = meth;
      Vec3<S> tau = Vec3<S>::Constant(S(7)), power = Vec3<S>::Constant(S(7));
      const Status st = rps3::inverse_dynamics(m, a, x, xd, xdd, tau, opt, &power);
      if (ok(st)) {
        EXPECT_TRUE(all_finite(tau) && all_finite(power));
      } else {
        EXPECT_TRUE(all_zero(tau) && all_zero(power)) << to_string(st);
      }
      if (expect_failure) {
        EXPECT_NE(st, Status::Ok);
      }
    }
}

TEST(FuzzRegression, Rps3ActuatorPowerOverflowIsNotOk) {
  // The double reproducer (seed 1) and the float ones (seeds 2, 3).
  expect_power_contract<double>(Vec3<double>(1.2, -1.081149855749553e-160, -3.1554436208841757e-31),
                                Vec3<double>(-3.653754093327341e+46, -2.7250942976053274e-108, -2.3535810271848357e-185),
                                Vec3<double>(8.136770220638108e+283, -1.7119557060777972e-302, -2.4088414644426057e-296), true);
  expect_power_contract<float>(Vec3<float>(1.2f, -1.6005945168445448e-23f, -107609288.0f),
                               Vec3<float>(73338.59375f, -396277824.0f, -199019712.0f),
                               Vec3<float>(-399088000.0f, 0.04987792670726776f, -4.9255711487541766e+32f), false);
  expect_power_contract<float>(Vec3<float>(1.2f, 2.872661851865875e-43f, 0.0f),
                               Vec3<float>(0.5419921875f, 1.974463167396811e-38f, -151990856318976.0f),
                               Vec3<float>(-107341080.0f, -2.6484540975739043e-43f, -6.31093463770032e-30f), false);
  // An ordinary state keeps Ok, with the power tau o qd.
  expect_power_contract<double>(Vec3<double>(1.2, 0.05, -0.03), Vec3<double>(0.1, 0.2, -0.1),
                                Vec3<double>(1.0, -0.5, 0.3), false);
  rps3::RPS3Model<double> m;
  Vec3<double> tau, power;
  ASSERT_EQ(rps3::inverse_dynamics(m, rps3::Actuation::Revolute, Vec3<double>(1.2, 0.05, -0.03),
                                   Vec3<double>(0.1, 0.2, -0.1), Vec3<double>(1.0, -0.5, 0.3), tau, {}, &power),
            Status::Ok);
  EXPECT_GT(power.cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
