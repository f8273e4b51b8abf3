// Regression tests of the kernel bugs the libFuzzer harnesses found (docs/robustness.md,
// "Bugs these tests found"); each reproducer also sits in tests/fuzz/corpus/<family>/.
#include <algorithm>
#include <cmath>
#include <limits>

#include "pardyn/carpal.hpp"
#include "pardyn/delta.hpp"
#include "pardyn/rps3.hpp"
#include "pardyn/sim.hpp"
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

// delta_fuzz, seed 77 (issue 17; tests/fuzz/corpus/delta/regress_oracle_huge_robot): the
// harness's closure oracle formed |P - E| in metres, which overflows for lengths above ~1e154
// m, and failed an exact pose. The kernel was right: FK of this robot at theta = 0 is Ok with
// p = 0, every leg's residual 0 in units of l. The oracle now compares in the robot's units.
TEST(FuzzRegression, DeltaHugeRobotForwardKinematicsIsExactInItsUnits) {
  delta::DeltaParams<double> q;
  q.R = 4.5770593789522384e-129;
  q.r = 9.806031206356409e+45;
  q.L = 6.538675761325367e+286;
  q.l = 6.538675761325367e+286;
  q.gamma = Vec3<double>(6.538675761325367e+286, 1.1278055297285103e+45, 5.044793213282e-311);
  q.m1 = 1.1277556536725682e+45;
  q.m2 = 1.1278055297264741e+45;
  q.mP = 7.520223549697839e+285;
  q.c1 = 1.8970258410089185e+289;
  q.I1 = 6.492206482935436e+286;
  q.Im = 6.538675761325367e+286;
  q.mE = 6.538675761325367e+286;
  q.rP = Vec3<double>(6.538675761325367e+286, 1.1278055297264741e+45, 1.1278055297264741e+45);
  q.w = 1.1278055297264741e+45;
  q.g0 = 1.1278055297264741e+45;
  delta::DeltaModel<double> m;
  ASSERT_EQ(delta::DeltaModel<double>::create(q, m), Status::Ok);
  delta::DeltaPose<double> pose;
  ASSERT_EQ(delta::forward_kinematics(m, Vec3<double>::Zero(), pose), Status::Ok);
  EXPECT_TRUE(all_zero(pose.p));
  // In metres the residual is not even finite (the oracle's false positive) ...
  EXPECT_FALSE(std::isfinite(pardyn_test::delta_closure_residual(m, pose)));
  // ... in units of l it is exactly 0 for every leg: |P_i - E_i| = (R + L - r) / l = 1.
  const double l = q.l;
  for (int i = 0; i < 3; ++i) {
    const Vec3<double> e = m.e(i);
    const Vec3<double> E = (q.R / l) * e + (q.L / l) * e, P = pose.p / l + (q.r / l) * e;
    EXPECT_EQ((P - E).norm(), 1.0) << i;
  }
}

// carpal_fuzz, seed 77 (issue 17; tests/fuzz/corpus/carpal/regress_fk_nonfinite_negative_tol):
// a float wrist with l = b = 1.6e19 m and negative tolerances (min_parallel = -3e-18,
// min_normal_z = -1.7e-31): forward_kinematics returned Ok with normal (0, 1, 0) and centre
// NaN. theta_2, theta_3 ~ 0 put two nodes on the base normal, so the midplane contains it
// (N_3 = 0) and p_d = h / N_3 is undefined; the negative min_normal_z switched the N_3 test
// off and nothing else tested the result. Now every Ok path ends in the finite test, and the
// nodes are formed in units of max(l, b) (|a|^2 |b|^2 overflowed float for l > ~1e19).
template <class S>
void expect_issue17_carpal(const carpal::Tolerances<S>& tol) {
  carpal::CarpalParams<S> q = carpal::canfield1997_prototype<S>();
  q.l = S(1.609568804685008e+19);
  q.b = S(1.609568804685008e+19);
  q.tool_mass = S(1.609586176968727e+19);
  carpal::CarpalModel<S> m;
  ASSERT_EQ(carpal::CarpalModel<S>::create(q, m), Status::Ok);
  const Vec3<S> th(S(1.4942766542243234e+19), S(5.184804318001823e-44), S(1.9657703783292915e-24));
  carpal::CarpalPose<S> pose;
  pose.centre.setConstant(S(7));
  const Status st = carpal::forward_kinematics(m, th, pose, tol);
  EXPECT_EQ(st, Status::Singular) << to_string(st);
  EXPECT_TRUE(pose.normal == Vec3<S>::UnitZ() && all_zero(pose.centre) && all_zero(pose.theta) && pose.plunge == 0);
  Mat3<S> J;
  EXPECT_NE(carpal::jacobian(m, th, J, tol), Status::Ok);
  EXPECT_TRUE(all_zero(J));
}

TEST(FuzzRegression, CarpalForwardKinematicsOkIsFiniteWhateverTheTolerances) {
  carpal::Tolerances<float> tol;
  tol.min_serial = 1.6080769873084416e+19f;
  tol.min_parallel = -3.027262459467214e-18f;
  tol.min_normal_z = -1.720799479850947e-31f;
  expect_issue17_carpal<float>(tol);
  expect_issue17_carpal<float>({});  // the default tolerances refuse it too
  carpal::Tolerances<double> told;
  told.min_serial = -1;
  told.min_parallel = -1;
  told.min_normal_z = -1;
  told.min_constraint = -1;
  expect_issue17_carpal<double>(told);  // the same robot in double: Singular, not NaN
  // Every singularity test off (negative tolerances) at an exact N_3 = 0 pose of a wrist
  // with b = l: theta_2 = 1e-20, theta_3 = 1e-10 (cos = 1 in double) put nodes 2 and 3 on
  // the base normal, as in the float reproducer.
  carpal::CarpalParams<double> q = carpal::canfield1997_prototype<double>();
  q.b = q.l;
  carpal::CarpalModel<double> m;
  ASSERT_EQ(carpal::CarpalModel<double>::create(q, m), Status::Ok);
  carpal::CarpalPose<double> pose;
  EXPECT_EQ(carpal::forward_kinematics(m, Vec3<double>(2.0, 1e-20, 1e-10), pose, told), Status::Singular);
  EXPECT_TRUE(all_zero(pose.centre) && pose.plunge == 0);
  // IK with a denormal N_3 (IK has no N_3 tolerance): dN/ds = -N_1 / N_3 overflows; it was
  // Ok with an infinite G_s, now Singular and reset.
  carpal::CarpalModel<double> proto;
  EXPECT_EQ(carpal::inverse_kinematics_normal(proto, Vec3<double>(1.0, 0.0, 1e-310), 0.05, pose), Status::Singular);
  EXPECT_TRUE(all_zero(pose.centre) && all_zero(pose.G_s) && all_zero(pose.dN_ds));
}

// Campaign of 2026-12-17 (carpal_fuzz, seed 4, 58,838 executions): a float wrist of 1.6e19 m
// at theta_2 = -7.5e35 rad, the normal and parallel tests off, whose nodes are nearly collinear.
// FK returned Ok with a midplane residual of 5.3e-3 of the robot's size: the collinearity test
// (sin^2 of the edges' angle > 1e-12, right for double) let a normal through whose relative
// error is eps / sin. It is now sin^2 > max(1e-12, eps): Singular here, and wherever float FK
// is Ok the nodes lie on the midplane to 1e-3 of the robot's size.
TEST(FuzzRegression, CarpalNearlyCollinearNodesInFloatAreSingular) {
  carpal::CarpalParams<float> q = carpal::canfield1997_prototype<float>();
  q.l = 0x1.bebebep+63f;
  q.b = 0x1.bebebep+63f;
  q.tool_mass = 0x1.bebffap+63f;
  carpal::CarpalModel<float> m;
  ASSERT_EQ(carpal::CarpalModel<float>::create(q, m), Status::Ok);
  carpal::Tolerances<float> tol;
  tol.min_serial = 0x1.be54bep+63f;
  tol.min_parallel = -0x1.bebebep-59f;
  tol.min_normal_z = -0x1.bebebep-103f;
  tol.min_constraint = 0x1.0c6f7ap-20f;
  carpal::CarpalPose<float> pose;
  EXPECT_EQ(carpal::forward_kinematics(m, Vec3<float>(-0x1p-11f, -0x1.1fe29ap+119f, -0x1.04p-11f), pose, tol),
            Status::Singular);
  EXPECT_TRUE(all_zero(pose.centre));
  // Angles around that pose at the robot's own size: Ok means closed to 1e-3 of the size.
  carpal::CarpalModel<float> proto;
  const double u = std::max(double(proto.params().l), double(proto.params().b));
  int checked = 0;
  for (int k = 0; k < 4000; ++k) {
    const float t2 = float(-7.5e35 + 1e33 * k);  // huge angles: float's sin/cos of them
    const Vec3<float> th(-0x1p-11f + 1e-6f * float(k % 7), t2, -0x1.04p-11f);
    if (!ok(carpal::forward_kinematics(proto, th, pose, tol))) continue;
    ++checked;
    for (int i = 0; i < 3; ++i) {
      const double res = std::abs(pose.normal.cast<double>().dot(pose.legs[i].node.cast<double>() / u) - double(pose.height) / u);
      ASSERT_LE(res, 1e-3) << "k " << k << " leg " << i;
    }
  }
  EXPECT_GT(checked, 0);
}

// Campaign of 2026-12-17 (delta_fuzz, seed 4, 169,581 executions): a double Delta of 1e45 m
// with a subnormal base radius, at p = 0, both singularity tests off (tolerances 0). N is
// nearly singular (parallel measure 2e-306): its inverse is finite (1e260) but times the
// levers (1e90) the Jacobian overflows, and factorize returned Ok. It now checks the
// Jacobian's scale: Singular, and the Jacobian kernel zeroes J.
TEST(FuzzRegression, DeltaFactorizeOkMeansAFiniteJacobian) {
  delta::DeltaParams<double> q;
  q.R = 0x0.0094961a00049p-1022;
  q.r = 0x1.949p+149;
  q.L = 0x1.84949490d4949p+149;
  q.l = 0x1.9496949494949p+149;
  q.gamma = Vec3<double>(0x1.9494949494948p+151, 0x1.849037b7b4949p-1019, 0x1.fff254900004p-1012);
  delta::DeltaModel<double> m;
  ASSERT_EQ(delta::DeltaModel<double>::create(q, m), Status::Ok);
  delta::Tolerances<double> tol;
  tol.min_serial = 0;
  tol.min_parallel = 0;
  delta::DeltaPose<double> pose;
  const Vec3<double> p = Vec3<double>::Zero();
  ASSERT_EQ(delta::inverse_kinematics(m, p, pose), Status::Ok);
  EXPECT_EQ(delta::factorize(m, pose, tol), Status::Singular);
  Mat3<double> J = Mat3<double>::Constant(7);
  EXPECT_EQ(delta::jacobian(m, p, J, tol), Status::Singular);
  EXPECT_TRUE(all_zero(J));
  // A robot of ordinary size is untouched: Ok and finite.
  delta::DeltaModel<double> b;
  ASSERT_EQ(delta::DeltaModel<double>::create(delta::brinker2015<double>(), b), Status::Ok);
  EXPECT_EQ(delta::jacobian(b, Vec3<double>(0.05, -0.02, -0.8), J, tol), Status::Ok);
  EXPECT_TRUE(all_finite(J));
}

// A forearm below the robot's precision describes no robot that S can compute: its rods are
// differences of points 1e30 times larger (delta_fuzz, campaign seed 5, float: the rods came
// out 3.8e11 m long for l = 4.2e-14 m, and motion_from_platform returned Ok with a parallel
// measure of inf). create refuses a forearm under 64 eps of the largest length.
TEST(FuzzRegression, DeltaForearmBelowTheRobotsPrecisionIsInvalid) {
  delta::DeltaParams<float> q = delta::brinker2015<float>();
  q.R = 6.17431e16f;
  q.r = 6.44632e-37f;
  q.L = 6.17435e16f;
  q.l = 4.22547e-14f;
  delta::DeltaModel<float> m;
  EXPECT_EQ(delta::DeltaModel<float>::create(q, m), Status::InvalidParameters);
  delta::DeltaParams<double> qd = delta::brinker2015<double>();
  qd.l = 1e-9 * qd.L;  // resolvable in double (1e-9 > 64 eps), not in float
  delta::DeltaModel<double> md;
  EXPECT_EQ(delta::DeltaModel<double>::create(qd, md), Status::Ok);
  q = delta::brinker2015<float>();
  q.l = 1e-9f * q.L;
  EXPECT_EQ(delta::DeltaModel<float>::create(q, m), Status::InvalidParameters);
  q.l = 1e-3f * q.L;  // a short forearm that float resolves to 1e-4: still a robot
  q.R = q.r + q.L;    // (with a workspace: L + l > |R - r|)
  EXPECT_EQ(delta::DeltaModel<float>::create(q, m), Status::Ok);
}

// The same for the upper arm (derivatives_fuzz, session 8, campaign seed 12, 24,600 executions):
// a double robot of 1.9e185 m with L = 5.0e-322 m, a subnormal. The elbows are the axes' points
// plus L times the arm's direction and the arm's gravity lever is m1 c1 / L; their products
// rounded among the subnormals, and gravity_torques (closed form) and the efforts at rest were
// 3.8e-4 apart. create refuses an upper arm under 64 eps of the largest length.
TEST(FuzzRegression, DeltaUpperArmBelowTheRobotsPrecisionIsInvalid) {
  delta::DeltaParams<double> qd = delta::brinker2015<double>();
  qd.R = 1.8715975021959975e185;
  qd.r = 1.9035985662552932e185;
  qd.L = 5.0394695875807148e-322;
  qd.l = 1.9037977430025223e185;
  qd.m1 = 1.6578268992417401e-316;
  delta::DeltaModel<double> md;
  EXPECT_EQ(delta::DeltaModel<double>::create(qd, md), Status::InvalidParameters);
  qd.L = 1e-300;  // a normal length, still far below the robot's precision (E = the axis point)
  EXPECT_EQ(delta::DeltaModel<double>::create(qd, md), Status::InvalidParameters);
  qd = delta::brinker2015<double>();
  qd.L = 1e-9 * qd.R;  // resolvable in double (1e-9 > 64 eps), not in float
  qd.R = qd.r + 0.6 * qd.l;  // the platform 0.8 l below the base, whatever theta
  ASSERT_EQ(delta::DeltaModel<double>::create(qd, md), Status::Ok);
  Vec3<double> g, h;
  ASSERT_EQ(gravity_torques<delta::DeltaTraits<double>>(md, Vec3<double>(0.1, 0.2, 0.3), g), Status::Ok);
  ASSERT_EQ(bias<delta::DeltaTraits<double>>(md, Vec3<double>(0.1, 0.2, 0.3), Vec3<double>::Zero().eval(), h), Status::Ok);
  EXPECT_LE((g - h).cwiseAbs().maxCoeff(), 1e-9 * g.cwiseAbs().maxCoeff());
  delta::DeltaParams<float> q = delta::brinker2015<float>();
  q.L = 1e-9f * q.R;
  q.R = q.r + 0.6f * q.l;
  delta::DeltaModel<float> m;
  EXPECT_EQ(delta::DeltaModel<float>::create(q, m), Status::InvalidParameters);
}

// Two legs at nearly one azimuth are a parallel singularity that the triangle's angle test did
// not see: it is relative to each edge, and the short edge's square was subnormal in float
// (delta_fuzz seed 6: azimuths 3.1e-38 and 4.2e-22 rad, theta = 0, FK Ok with leg 2's closure
// off by 6.7e-3 of the robot's size). An edge below sqrt(1.4e-6) of the largest is Singular.
TEST(FuzzRegression, DeltaForwardKinematicsOfTwoLegsAtOneAzimuthIsSingular) {
  delta::DeltaParams<float> q = delta::brinker2015<float>();
  q.R = 9.33454957e-15f;
  q.r = 9.33458091e-15f;
  q.L = 9.33459446e-15f;
  q.l = 9.3718097e-15f;
  q.gamma = Vec3<float>(3.08891247e-38f, 4.21028469e-22f, 1.6768134e+28f);
  delta::DeltaModel<float> m;
  ASSERT_EQ(delta::DeltaModel<float>::create(q, m), Status::Ok);
  delta::DeltaPose<float> pose;
  EXPECT_EQ(delta::forward_kinematics(m, Vec3<float>::Zero(), pose), Status::Singular);
  EXPECT_TRUE(all_zero(pose.p));
  // The same robot with its legs 120 degrees apart: Ok, every leg closed.
  q.gamma = Vec3<float>(0.0f, 2.0943951f, 4.1887902f);
  ASSERT_EQ(delta::DeltaModel<float>::create(q, m), Status::Ok);
  ASSERT_EQ(delta::forward_kinematics(m, Vec3<float>::Zero(), pose), Status::Ok);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(double(pose.legs[i].rod.norm() / q.l), 1.0, 1e-4) << i;
}

// The position kernels work in the robot's units: a wrist scaled by any factor gives the
// same midplane normal and the scaled plunge (FK), and IK(FK(theta)) = theta, from robots of
// 1e-15 to 1e30 m in float (the fourth powers of lengths overflowed above ~1e19 before).
template <class S>
void expect_carpal_position_scale_free(double scale, double tol) {
  carpal::CarpalParams<S> q = carpal::canfield1997_prototype<S>();
  q.l = S(double(q.l) * scale);
  q.b = S(double(q.b) * scale);
  carpal::CarpalModel<S> m;
  ASSERT_EQ(carpal::CarpalModel<S>::create(q, m), Status::Ok) << scale;
  carpal::CarpalModel<double> unit;
  for (const Vec3<double>& th : {Vec3<double>(2.0, 2.1, 1.9), Vec3<double>(1.7, 2.4, 2.0), Vec3<double>(2.2, 1.8, 2.5)}) {
    carpal::CarpalPose<S> pose;
    ASSERT_EQ(carpal::forward_kinematics(m, Vec3<S>(th.cast<S>()), pose), Status::Ok) << scale;
    carpal::CarpalPose<double> ref;
    ASSERT_EQ(carpal::forward_kinematics(unit, th, ref), Status::Ok);
    EXPECT_LT((pose.normal.template cast<double>() - ref.normal).norm(), tol) << scale;
    EXPECT_LT(std::abs(double(pose.plunge) / scale - ref.plunge), tol * 0.1) << scale;
    carpal::CarpalPose<S> back;
    ASSERT_EQ(carpal::inverse_kinematics_normal(m, pose.normal, pose.plunge, back), Status::Ok) << scale;
    EXPECT_LT((back.theta.template cast<double>() - th).cwiseAbs().maxCoeff(), 10 * tol) << scale;
  }
}

TEST(FuzzRegression, CarpalPositionKernelsAreScaleFree) {
  for (double s : {1e-15, 1e-9, 1.0, 1e9, 1e15, 1e20, 1e30}) expect_carpal_position_scale_free<float>(s, 1e-4);
  for (double s : {1e-150, 1e-60, 1.0, 1e60, 1e150, 1e250, 1e300}) expect_carpal_position_scale_free<double>(s, 1e-12);
}

// Issue 17's audit of the 3-RPS: the leg length rho = sqrt(radial^2 + vertical^2) was formed
// in metres, so a robot above ~1e154 m (1e19 m in float) was Unreachable everywhere and one
// below ~1e-154 m lost every digit of rho (a zero rho, hence a NaN leg direction, once
// min_leg_length <= 0), and the shortest leg allowed was 1e-6 m whatever the robot's size.
// IK now forms each leg in units of its larger component and compares it with
// min_leg_ratio * l0: a robot scaled by any factor gives the scaled legs and the same
// directions, at the default tolerances.
template <class S>
void expect_rps3_ik_scale_free(double scale, double tol) {
  rps3::RPS3Params<S> q = rps3::staicu_example<S>();
  for (S* v : {&q.l0, &q.r, &q.h, &q.lambda0, &q.l1, &q.l2, &q.c1, &q.c2}) *v = S(double(*v) * scale);
  q.J1.setZero();  // inertia is not what is tested (m l^2 leaves the range first)
  q.J2.setZero();
  q.Jp.setZero();
  rps3::RPS3Model<S> m;
  ASSERT_EQ(rps3::RPS3Model<S>::create(q, m), Status::Ok) << scale;
  rps3::RPS3Model<double> unit;
  const rps3::Tolerances<S> tol_s;  // the defaults: the shortest leg is in units of l0 (issue 17)
  for (const Vec3<double>& x : {Vec3<double>(1.2, 0.05, -0.03), Vec3<double>(1.0, -0.2, 0.1), Vec3<double>(1.4, 0.3, 0.25)}) {
    rps3::RPS3Pose<S> pose;
    ASSERT_EQ(rps3::inverse_kinematics(m, Vec3<S>(S(x(0) * scale), S(x(1)), S(x(2))), pose, tol_s), Status::Ok) << scale;
    rps3::RPS3Pose<double> ref;
    ASSERT_EQ(rps3::inverse_kinematics(unit, x, ref), Status::Ok);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(double(pose.legs[i].rho) / scale, ref.legs[i].rho, tol) << scale;
      EXPECT_LT((pose.legs[i].dir.template cast<double>() - ref.legs[i].dir).norm(), tol) << scale;
    }
    EXPECT_LT((pose.phi.template cast<double>() - ref.phi).norm(), tol) << scale;
  }
}

TEST(FuzzRegression, Rps3InverseKinematicsIsScaleFree) {
  for (double s : {1e-30, 1e-20, 1.0, 1e20, 1e30}) expect_rps3_ik_scale_free<float>(s, 1e-5);
  for (double s : {1e-300, 1e-160, 1.0, 1e160, 1e300}) expect_rps3_ik_scale_free<double>(s, 1e-13);
}

// A leg of denormal length right above its pivot with min_leg_ratio = 0: rho underflowed
// to 0 and IK returned Ok with a NaN leg direction (0 / 0). Now rho = 1e-320 exactly.
TEST(FuzzRegression, Rps3DenormalLegIsFiniteOrRefused) {
  rps3::RPS3Params<double> q = rps3::staicu_example<double>();
  q.r = q.l0;  // vertical legs at zero tilt: radial = 0
  q.apply_default_inertia();
  rps3::RPS3Model<double> m;
  ASSERT_EQ(rps3::RPS3Model<double>::create(q, m), Status::Ok);
  rps3::Tolerances<double> tol;
  tol.min_leg_ratio = 0;
  rps3::RPS3Pose<double> pose;
  const Status st = rps3::inverse_kinematics(m, Vec3<double>(1e-320, 0, 0), pose, tol);
  ASSERT_EQ(st, Status::Ok);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(all_finite(pose.legs[i].dir) && all_finite(pose.legs[i].tangent)) << i;
    EXPECT_EQ(pose.legs[i].rho, 1e-320) << i;
  }
  // factorize then refuses or gives finite factors, never Ok with inf (1 / rho overflows J_phi).
  const Status f = rps3::factorize(m, pose, tol);
  if (ok(f)) {
    EXPECT_TRUE(all_finite(pose.J_phi) && all_finite(pose.J_lambda) && all_finite(pose.J_phi_inv) &&
                all_finite(pose.J_lambda_inv));
  }
  if (ok(pose.revolute_status)) {
    EXPECT_TRUE(all_finite(pose.J_phi_inv));
  }
}

// A negative ForwardOptions::max_halvings (a caller's cap) looped for ever once no step
// size lowered the residual (`k == max_halvings` never held). Now it means no halving: the
// same result as max_halvings = 0, bit for bit, within max_iterations steps.
TEST(FuzzRegression, Rps3NegativeHalvingCapMeansNoHalving) {
  const rps3::RPS3Model<double> m;
  for (rps3::Actuation a : {rps3::Actuation::Revolute, rps3::Actuation::Prismatic})
    for (const Vec3<double>& q : {Vec3<double>(0.01, -0.02, 0.015), Vec3<double>(0.6, -0.7, 0.8), Vec3<double>(3, 3, -3)}) {
      rps3::ForwardOptions<double> neg, zero;
      neg.max_halvings = -3;
      zero.max_halvings = 0;
      rps3::RPS3Pose<double> p1, p0;
      int it1 = -1, it0 = -1;
      const Status s1 = rps3::forward_kinematics(m, a, q, Vec3<double>(1.2, 0, 0), p1, neg, {}, &it1);
      const Status s0 = rps3::forward_kinematics(m, a, q, Vec3<double>(1.2, 0, 0), p0, zero, {}, &it0);
      EXPECT_EQ(s1, s0);
      EXPECT_EQ(it1, it0);
      EXPECT_TRUE(pardyn_test::bit_equal(p1.x, p0.x));
      EXPECT_LE(it1, neg.max_iterations);
    }
}

// delta_fuzz, campaign seed 2 (issue 17; tests/fuzz/corpus/delta/regress_oracle_rate_underflow_
// campaign_seed2): a 1e45 m double robot moving at pd = 1.2e-279 m/s; the joint rates
// n . pd / lever = 1e-324 are below the smallest double and come out 0. The kernel is right
// (gradual underflow is not an error); the harness's velocity-closure floor now counts the
// underflow of its outputs (n . t * denorm_min).
TEST(FuzzRegression, DeltaJointRatesBelowTheSmallestDoubleAreZero) {
  delta::DeltaParams<double> q;
  q.R = 5.044793213282e-311;
  q.r = 1.1277556536725682e+45;
  q.L = 1.0832040387063373e+45;
  q.l = 1.127827307797957e+45;
  q.gamma = Vec3<double>(-2.919478570850542e+304, 6.492112610192307e+286, 6.538675761325367e+286);
  q.m1 = 6.5391537533865015e+286;
  q.m2 = 6.538675045420163e+286;
  q.mP = 6.538675761325367e+286;
  q.c1 = 6.538675761325367e+286;
  q.I1 = 7.291186592909726e-304;
  q.Im = 0;
  q.mE = 1.1173520554146629e+45;
  q.rP = Vec3<double>(1.5121399924899187e+199, 1.1156439708555194e+45, 1.1278055316150099e+45);
  q.w = 1.1278055297264741e+45;
  q.g0 = 1.1278053356591868e+45;
  delta::DeltaModel<double> m;
  ASSERT_EQ(delta::DeltaModel<double>::create(q, m), Status::Ok);
  delta::Tolerances<double> tol;
  tol.min_serial = 1.2132805862724778e-279;
  tol.min_parallel = 1.2132797677859895e-279;
  const Vec3<double> v = Vec3<double>::Constant(1.2132797677859895e-279);
  delta::DeltaMotion<double> mo;
  ASSERT_EQ(delta::motion_from_platform(m, v, v, v, mo, tol), Status::Ok);
  for (int i = 0; i < 3; ++i) {
    const auto& leg = mo.pose.legs[i];
    EXPECT_EQ(mo.thetad(i), 0.0) << i;  // |n . pd / lever| ~ 1e-324
    EXPECT_LT(std::abs(leg.rod.dot(mo.pd)) / std::abs(leg.lever), 1e-323) << i;
  }
}

}  // namespace

// delta_fuzz (issue 17 campaign, float): two legs at nearly the same azimuth leave |a x b| of
// the sphere-centre triangle with no correct digit in float; FK returned Ok with a closure
// error of 2.6e-3 of the robot's size. Now such a pose is Singular, and an Ok pose closes:
// every leg's closure |P_i - E_i| = l (CONVENTIONS) holds at the float FK's p, in double.
TEST(FuzzRegression, DeltaFloatForwardKinematicsWithCoincidentLegsClosesOrRefuses) {
  for (double d = 1e-7; d < 0.5; d *= 3) {
    delta::DeltaParams<double> qd = delta::brinker2015<double>();
    qd.gamma = Vec3<double>(0.0, d, 2.0943951023931953);
    delta::DeltaModel<double> md;
    delta::DeltaModel<float> mf;
    ASSERT_EQ(delta::DeltaModel<double>::create(qd, md), Status::Ok);
    ASSERT_EQ(md.cast<float>(mf), Status::Ok);
    const Vec3<double> theta(0.3, 0.3 + 10 * d, 0.5);
    Vec3<float> pf;
    const Status st = delta::forward_kinematics(mf, Vec3<float>(theta.cast<float>()), pf);
    if (st != Status::Ok) {
      EXPECT_EQ(st, Status::Singular) << "d = " << d;
      EXPECT_TRUE(all_zero(pf));
      continue;
    }
    const Vec3<double> p = pf.cast<double>();
    for (int i = 0; i < 3; ++i) {
      const Vec3<double> e(std::cos(qd.gamma(i)), std::sin(qd.gamma(i)), 0.0), z(0, 0, 1);
      const Vec3<double> E = qd.R * e + qd.L * (std::cos(theta(i)) * e - std::sin(theta(i)) * z);
      const Vec3<double> P = p + qd.r * e;
      EXPECT_LT(std::abs((P - E).norm() - qd.l), 1e-4 * qd.l) << "d = " << d << ", leg " << i;
    }
  }
}

// sim_fuzz audit: finite rates that overflow the kinetic energy are refused, not Ok with inf.
TEST(FuzzRegression, SimKineticEnergyOverflowIsNotOk) {
  using Traits = delta::DeltaTraits<double>;
  const delta::DeltaModel<double> m;
  double T = 1;
  const Vec3<double> q(0.2, 0.3, 0.4), qd = Vec3<double>::Constant(1e200);
  EXPECT_EQ(sim::kinetic_energy<Traits>(m, {}, q, qd, Vec3<double>::Zero(), T), Status::NonFiniteInput);
  EXPECT_EQ(T, 0.0);
  EXPECT_EQ(sim::kinetic_energy<Traits>(m, {}, q, Vec3<double>::Constant(1.0), Vec3<double>::Zero(), T), Status::Ok);
  EXPECT_TRUE(std::isfinite(T) && T > 0);
}
