// The derivative kernels of core/derivatives.hpp on every family: central differences, the
// exact identities (dtau/dqdd = M, C qd = h - g, Mdot - 2C skew, T = 1/2 qd^T M qd), the
// task-space derivatives, float, and refused states.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include <pardyn/carpal/derivatives.hpp>
#include <pardyn/delta/derivatives.hpp>
#include <pardyn/rps3/derivatives.hpp>

#include "carpal/carpal_fixtures.hpp"
#include "delta/delta_fixtures.hpp"
#include "derivatives/derivative_checks.hpp"
#include "rps3/rps3_test_util.hpp"

using namespace pardyn;
using pardyn_test::central_difference;
using pardyn_test::rel_diff;
using pardyn_test::report_derivatives;
using pardyn_test::task_derivatives_error;
using pardyn_test::Worst;
using Vec3d = Vec3<double>;
using Mat3d = Mat3<double>;

namespace {

delta::DeltaModel<double> loaded_delta() {
  delta::DeltaParams<double> p;
  p.c1 = 0.12;
  p.I1 = 0.004;
  p.Im = 0.0025;
  p.mE = 0.08;
  delta::DeltaModel<double> m;
  EXPECT_EQ(delta::DeltaModel<double>::create(p, m), Status::Ok);
  return m;
}

// Sample k's forearm model and method: every pair in turn.
delta::DynamicsOptions<double> every_model_and_method(int k) {
  delta::DynamicsOptions<double> o;
  o.forearm = k % 3 == 0 ? delta::ForearmModel<double>::complete()
              : k % 3 == 1 ? delta::ForearmModel<double>::model_A() : delta::ForearmModel<double>::simplified(0.3);
  o.method = static_cast<delta::Method>((k / 3) % 3);
  return o;
}

}  // namespace

TEST(Derivatives, DeltaJointSpaceEveryForearmModelAndMethod) {
  using Traits = delta::DeltaTraits<double>;
  const int n = pardyn_test::sample_count(400);
  Worst fd, exact;
  int count = 0;
  for (const auto& m : {delta::DeltaModel<double>(), loaded_delta()}) {
    pardyn_test::DeltaSampler sampler(m, 41);
    for (int k = 0; k < n; ++k) {
      const delta::DynamicsOptions<double> o = every_model_and_method(k);
      const Vec3d th = sampler.joints(), thd = sampler.vector(2.0), thdd = sampler.vector(20.0);
      pardyn_test::check_joint_derivatives<Traits>(m, th, thd, thdd, o, fd, exact);
      ++count;
    }
  }
  report_derivatives("delta joint space", count, fd, exact);
}

// Three exact routes to dtau/dtheta and dtau/dthetad, 1e-12 apart: the closed form
// (DeltaTraits::efforts_jacobians, lagrange_jacobians.hpp: what the kernels use), the dual pass on
// the lifted pose (ScalarRebind<DeltaTraits>::lift: closed-form first-order derivatives of the
// configuration), and the dual pass through the forward kinematics and factorize in DualVec.
TEST(Derivatives, DeltaClosedFormAndLiftedJacobiansAreTheDualRoutes) {
  using Traits = delta::DeltaTraits<double>;
  const int n = pardyn_test::sample_count(400);
  double closed = 0.0, lifted = 0.0, christoffel = 0.0;
  for (const auto& m : {delta::DeltaModel<double>(), loaded_delta()}) {
    pardyn_test::DeltaSampler sampler(m, 43);
    for (int k = 0; k < n; ++k) {
      const delta::DynamicsOptions<double> o = every_model_and_method(k);
      const Vec3d th = sampler.joints(), thd = sampler.vector(2.0), thdd = sampler.vector(20.0);
      Traits::Configuration cfg;
      ASSERT_EQ(configure_checked<Traits>(m, th, cfg, o), Status::Ok);
      Mat3d fq, fqd, lq, lqd, cq, cqd;
      ASSERT_EQ(Traits::efforts_jacobians(m, cfg, thd, thdd, o, fq, fqd), Status::Ok);
      ASSERT_EQ(pardyn::detail::efforts_jacobians<Traits>(m, th, thd, thdd, o, lq, lqd, &cfg), Status::Ok);
      ASSERT_EQ(pardyn::detail::efforts_jacobians<Traits>(m, th, thd, thdd, o, cq, cqd, nullptr), Status::Ok);
      closed = std::max({closed, rel_diff(fq, cq), rel_diff(fqd, cqd)});
      lifted = std::max({lifted, rel_diff(lq, cq), rel_diff(lqd, cqd)});
      // coriolis_matrix (1/2 dh/dqd from the closed form) against the Christoffel symbols of the
      // dual dM/dq.
      Mat3d dM[3], C, Cs;
      ASSERT_EQ(mass_matrix_derivatives<Traits>(m, th, dM, o), Status::Ok);
      ASSERT_EQ(coriolis_matrix<Traits>(m, th, thd, C, o), Status::Ok);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          Cs(i, j) = 0.0;
          for (int l = 0; l < 3; ++l) Cs(i, j) += 0.5 * (dM[l](i, j) + dM[j](i, l) - dM[i](j, l)) * thd(l);
        }
      christoffel = std::max(christoffel, rel_diff(C, Cs));
    }
  }
  std::printf("[delta efforts jacobians] %d states: worst against the dual configure: closed form %.2e, lifted %.2e; "
              "C = 1/2 dh/dqd against the Christoffel symbols %.2e\n",
              2 * n, closed, lifted, christoffel);
  EXPECT_LT(closed, 1e-12);
  EXPECT_LT(christoffel, 1e-12);
  EXPECT_LT(lifted, 1e-12);
}

TEST(Derivatives, DeltaFromPlatformStateMatchesDifferencesAndTheJointRoute) {
  const int n = pardyn_test::sample_count(1000);
  Worst fd, exact;
  for (const auto& m : {delta::DeltaModel<double>(), loaded_delta()}) {
    pardyn_test::DeltaSampler sampler(m, 42);
    for (int k = 0; k < n; ++k) {
      const auto s = sampler.state();
      delta::DynamicsOptions<double> o;
      o.forearm = k % 2 ? delta::ForearmModel<double>::complete() : delta::ForearmModel<double>::model_B();
      o.method = static_cast<delta::Method>(k % 3);
      Mat3d dp, dpd, dpdd;
      ASSERT_EQ(delta::inverse_dynamics_derivatives(m, s.p, s.pd, s.pdd, dp, dpd, dpdd, o), Status::Ok);
      fd.add(task_derivatives_error(
          [&](const Vec3d& a, const Vec3d& b, const Vec3d& c) {
            Vec3d t;
            EXPECT_EQ(delta::inverse_dynamics(m, a, b, c, t, o), Status::Ok);
            return t;
          },
          s.p, s.pd, s.pdd, dp, dpd, dpdd), o.method == delta::Method::Lagrange ? "lagrange" : "vw/ne");
      // thetadd = J^-1 pdd + (terms without pdd), so d tau/d pdd = M J^-1 exactly.
      Mat3d J, M;
      Vec3d th;
      ASSERT_EQ(delta::jacobian(m, s.p, J), Status::Ok);
      ASSERT_EQ(delta::inverse_kinematics(m, s.p, th), Status::Ok);
      ASSERT_EQ(delta::mass_matrix(m, th, M, o), Status::Ok);
      exact.add(rel_diff(Mat3d(dpdd * J), M));
    }
  }
  report_derivatives("delta platform state", 2 * n, fd, exact);
}

// A refused state (unreachable, singular under the caller's tolerance, non-finite) returns its
// status with every output zeroed, in every kernel.
TEST(Derivatives, RefusedStatesZeroEveryOutput) {
  using Traits = delta::DeltaTraits<double>;
  delta::DeltaParams<double> short_forearms;
  short_forearms.l = 0.2;
  delta::DeltaModel<double> ms;
  ASSERT_EQ(delta::DeltaModel<double>::create(short_forearms, ms), Status::Ok);
  const delta::DeltaModel<double> m;
  delta::DynamicsOptions<double> strict;
  strict.tol.min_parallel = 0.999;
  const Vec3d z = Vec3d::Zero(), th(0.3, 0.3, 0.3), nan(std::nan(""), 0, 0);
  struct Case {
    const delta::DeltaModel<double>* model;
    Vec3d q, qd;
    delta::DynamicsOptions<double> opt;
    Status expected;
  };
  const Case cases[] = {{&ms, z, z, {}, Status::Unreachable},
                        {&m, th, z, strict, Status::Singular},
                        {&m, nan, z, {}, Status::NonFiniteInput},
                        {&m, th, nan, {}, Status::NonFiniteInput}};
  for (const Case& c : cases) {
    Mat3d a = Mat3d::Constant(1), b = a, d = a;
    EXPECT_EQ(inverse_dynamics_joint_derivatives<Traits>(*c.model, c.q, c.qd, z, a, b, d, c.opt), c.expected);
    EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0));
    a.setConstant(1); b = a; d = a;
    Vec3d qdd(1, 1, 1);
    EXPECT_EQ(forward_dynamics_derivatives<Traits>(*c.model, c.q, c.qd, z, a, b, d, c.opt, &qdd), c.expected);
    EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0) && qdd.isZero(0));
    a.setConstant(1);
    EXPECT_EQ(coriolis_matrix<Traits>(*c.model, c.q, c.qd, a, c.opt), c.expected);
    EXPECT_TRUE(a.isZero(0));
    double T = 1;
    EXPECT_EQ(kinetic_energy<Traits>(*c.model, c.q, c.qd, T, c.opt), c.expected);
    EXPECT_EQ(T, 0.0);
    // the same through a workspace
    DerivativeWorkspace<Traits> ws;
    ASSERT_EQ(DerivativeWorkspace<Traits>::create(*c.model, ws), Status::Ok);
    a.setConstant(1); b = a; d = a;
    EXPECT_EQ(inverse_dynamics_joint_derivatives<Traits>(ws, c.q, c.qd, z, a, b, d, c.opt), c.expected);
    EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0));
    a.setConstant(1); b = a; d = a;
    qdd.setConstant(1);
    EXPECT_EQ(forward_dynamics_derivatives<Traits>(ws, c.q, c.qd, z, a, b, d, c.opt, &qdd), c.expected);
    EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0) && qdd.isZero(0));
    a.setConstant(1);
    EXPECT_EQ(coriolis_matrix<Traits>(ws, c.q, c.qd, a, c.opt), c.expected);
    EXPECT_TRUE(a.isZero(0));
  }
  // A workspace that was never created refuses every call, outputs zeroed.
  {
    const DerivativeWorkspace<Traits> blank;
    Mat3d a = Mat3d::Constant(1), b = a, d = a;
    EXPECT_EQ(blank.status(), Status::InvalidParameters);
    EXPECT_EQ(forward_dynamics_derivatives<Traits>(blank, th, z, z, a, b, d), Status::InvalidParameters);
    EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0));
  }
  // From a platform state: out of reach, singular, non-finite.
  Mat3d a = Mat3d::Constant(1), b = a, d = a;
  EXPECT_EQ(delta::inverse_dynamics_derivatives(m, Vec3d(0, 0, -5), z, z, a, b, d), Status::Unreachable);
  EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0));
  a.setConstant(1);
  EXPECT_EQ(delta::inverse_dynamics_derivatives(m, Vec3d(0, 0, -0.9), z, z, a, b, d, strict), Status::Singular);
  EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0));
  a.setConstant(1);
  EXPECT_EQ(delta::inverse_dynamics_derivatives(m, Vec3d(0, 0, -0.9), nan, z, a, b, d), Status::NonFiniteInput);
  EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0));
  // 3-RPS: a tilt beyond the leg planes' reach; Carpal: a NaN.
  const rps3::RPS3Model<double> rm;
  a.setConstant(1);
  EXPECT_NE(rps3::inverse_dynamics_derivatives(rm, rps3::Actuation::Revolute, Vec3d(1.2, 3.0, 3.0), z, z, a, b, d),
            Status::Ok);
  EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0));
  a.setConstant(1);
  EXPECT_EQ(rps3::forward_dynamics_derivatives(rm, rps3::Actuation::Prismatic, nan, z, z, a, b, d),
            Status::NonFiniteInput);
  EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0));
  const carpal::CarpalModel<double> cm;
  a.setConstant(1);
  EXPECT_EQ(carpal::inverse_dynamics_derivatives(cm, nan, z, z, a, b, d), Status::NonFiniteInput);
  EXPECT_TRUE(a.isZero(0) && b.isZero(0) && d.isZero(0));
  a.setConstant(1);
  EXPECT_EQ(carpal::coriolis_matrix(cm, nan, z, a), Status::NonFiniteInput);
  EXPECT_TRUE(a.isZero(0));
}

// Float instantiations agree with double to float precision.
TEST(Derivatives, FloatAgreesWithDouble) {
  const delta::DeltaModel<double> md;
  const delta::DeltaModel<float> mf = md.cast<float>();
  pardyn_test::DeltaSampler sampler(md, 45);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec3d th = sampler.joints(), thd = sampler.vector(1.0), tau = sampler.vector(10.0);
    Mat3d a, b, c;
    Mat3<float> af, bf, cf;
    ASSERT_EQ(delta::forward_dynamics_derivatives(md, th, thd, tau, a, b, c), Status::Ok);
    ASSERT_EQ(delta::forward_dynamics_derivatives(mf, Vec3<float>(th.cast<float>()), Vec3<float>(thd.cast<float>()),
                                                  Vec3<float>(tau.cast<float>()), af, bf, cf),
              Status::Ok);
    worst = std::max({worst, rel_diff(Mat3d(af.cast<double>()), a), rel_diff(Mat3d(bf.cast<double>()), b),
                      rel_diff(Mat3d(cf.cast<double>()), c)});
    Mat3<float> Cf;
    Mat3d C;
    ASSERT_EQ(delta::coriolis_matrix(mf, Vec3<float>(th.cast<float>()), Vec3<float>(thd.cast<float>()), Cf), Status::Ok);
    ASSERT_EQ(delta::coriolis_matrix(md, th, thd, C), Status::Ok);
    worst = std::max(worst, rel_diff(Mat3d(Cf.cast<double>()), C));
  }
  std::printf("[float] worst relative difference to double %.2e\n", worst);
  EXPECT_LT(worst, 1e-2);
}
