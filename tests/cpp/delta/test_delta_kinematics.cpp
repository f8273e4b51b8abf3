// Delta position, velocity and acceleration analysis: round trips, closure, the
// CONVENTIONS branch, finite-difference checks, and the failure statuses.
#include <gtest/gtest.h>

#include <cmath>

#include "delta/delta_fixtures.hpp"

using namespace pardyn;
using namespace pardyn::delta;
using pardyn_test::DeltaSampler;

namespace {

DeltaModel<double> ruu_like() {
  DeltaParams<double> p;
  p.gamma = Vec3<double>(-M_PI / 2, M_PI / 6, 5 * M_PI / 6);
  DeltaModel<double> m;
  EXPECT_EQ(DeltaModel<double>::create(p, m), Status::Ok);
  return m;
}

Vec3<double> ik(const DeltaModel<double>& m, const Vec3<double>& p) {
  Vec3<double> th;
  EXPECT_EQ(inverse_kinematics(m, p, th), Status::Ok);
  return th;
}

}  // namespace

class DeltaModels : public ::testing::TestWithParam<int> {
 protected:
  DeltaModel<double> model() const { return GetParam() == 0 ? DeltaModel<double>() : ruu_like(); }
};

TEST_P(DeltaModels, InverseForwardRoundTrip) {
  const auto m = model();
  DeltaSampler sampler(m, 1);
  const int n = pardyn_test::sample_count(2000);
  for (int k = 0; k < n; ++k) {
    const Vec3<double> p = sampler.position();
    DeltaPose<double> pose;
    ASSERT_EQ(inverse_kinematics(m, p, pose), Status::Ok);
    Vec3<double> p2;
    ASSERT_EQ(forward_kinematics(m, pose.theta, p2), Status::Ok);
    EXPECT_LT((p2 - p).norm(), 1e-12) << p.transpose();
    const Vec3<double> th2 = ik(m, p2);
    EXPECT_LT((th2 - pose.theta).norm(), 1e-11);
    for (int i = 0; i < 3; ++i) {
      // Closure |P_i - E_i| = l and the elbow-out branch (positive lever).
      const Vec3<double> P = p + m.params().r * m.e(i);
      const Vec3<double> E = m.params().R * m.e(i) +
                             m.params().L * (std::cos(pose.theta(i)) * m.e(i) - std::sin(pose.theta(i)) * Vec3<double>::UnitZ());
      EXPECT_NEAR((P - E).norm(), m.params().l, 1e-12);
      EXPECT_GT(pose.legs[i].lever, 0.0);
    }
  }
}

TEST_P(DeltaModels, MatchesConventionsBranchFormula) {
  const auto m = model();
  const auto& q = m.params();
  DeltaSampler sampler(m, 2);
  for (int k = 0; k < 500; ++k) {
    const Vec3<double> p = sampler.position();
    const Vec3<double> th = ik(m, p);
    for (int i = 0; i < 3; ++i) {
      const Vec3<double> v = p - (q.R - q.r) * m.e(i);
      const double a = v.dot(m.e(i)), b = v.dot(m.u(i)), c = v.z();
      const double K = (a * a + b * b + c * c + q.L * q.L - q.l * q.l) / (2 * q.L);
      const double expected = -std::atan2(c, a) - std::acos(K / std::sqrt(a * a + c * c));
      EXPECT_NEAR(std::remainder(th(i) - expected, 2 * M_PI), 0.0, 1e-9);
    }
  }
}

TEST_P(DeltaModels, JacobianMatchesFiniteDifferenceOfForwardKinematics) {
  const auto m = model();
  DeltaSampler sampler(m, 3);
  for (int k = 0; k < 300; ++k) {
    const Vec3<double> p = sampler.position();
    const Vec3<double> th = ik(m, p);
    Mat3<double> J;
    ASSERT_EQ(jacobian(m, p, J), Status::Ok);
    const double h = 1e-6;
    for (int j = 0; j < 3; ++j) {
      Vec3<double> pp, pm;
      forward_kinematics(m, Vec3<double>(th + h * Vec3<double>::Unit(j)), pp);
      forward_kinematics(m, Vec3<double>(th - h * Vec3<double>::Unit(j)), pm);
      EXPECT_LT(((pp - pm) / (2 * h) - J.col(j)).norm(), 1e-7 * (1 + J.norm()));
    }
  }
}

// theta(t) along p(t) = p + pd t + pdd t^2/2: thetad = d/dt, thetadd = d2/dt2 at t = 0.
TEST_P(DeltaModels, VelocityAndAccelerationMatchFiniteDifferences) {
  const auto m = model();
  // Well inside the workspace and at moderate rates, so that the higher derivatives the
  // stencils neglect stay small (near singularities they grow like 1 / measure^k).
  DeltaSampler sampler(m, 4, 0.15);
  for (int k = 0; k < 300; ++k) {
    const auto s = sampler.state(0.5, 5.0);
    DeltaMotion<double> mo;
    ASSERT_EQ(motion_from_platform(m, s.p, s.pd, s.pdd, mo), Status::Ok);
    auto th_at = [&](double t) { return ik(m, Vec3<double>(s.p + s.pd * t + s.pdd * (t * t / 2))); };
    // Fourth-order stencils: the rates reach tens of rad/s, so second-order ones are too coarse.
    const double h = 1e-4;
    auto d1 = [h](auto f) { return Vec3<double>((-f(2 * h) + 8 * f(h) - 8 * f(-h) + f(-2 * h)) / (12 * h)); };
    auto d2 = [h](auto f) { return Vec3<double>((-f(2 * h) + 16 * f(h) - 30 * f(0) + 16 * f(-h) - f(-2 * h)) / (12 * h * h)); };
    const Vec3<double> fd1 = d1(th_at), fd2 = d2(th_at);
    EXPECT_LT((fd1 - mo.thetad).norm(), 1e-8 * (1 + mo.thetad.norm()));
    EXPECT_LT((fd2 - mo.thetadd).norm(), 1e-6 * (1 + mo.thetadd.norm()));
    // Elbow and forearm motion.
    for (int i = 0; i < 3; ++i) {
      auto elbow = [&](double t) {
        const Vec3<double> th = th_at(t);
        return Vec3<double>(m.params().R * m.e(i) +
                            m.params().L * (std::cos(th(i)) * m.e(i) - std::sin(th(i)) * Vec3<double>::UnitZ()));
      };
      const Vec3<double> vE = d1(elbow), aE = d2(elbow);
      EXPECT_LT((vE - mo.elbow_vel[i]).norm(), 1e-8 * (1 + vE.norm()));
      EXPECT_LT((aE - mo.elbow_acc[i]).norm(), 1e-6 * (1 + aE.norm()));
      // omega x n = d n/dt, with omega normal to the rod.
      const Vec3<double>& n = mo.pose.legs[i].rod;
      EXPECT_LT((mo.forearm_omega[i].cross(n) - (s.pd - mo.elbow_vel[i])).norm(), 1e-10 * (1 + s.pd.norm()));
      EXPECT_NEAR(mo.forearm_omega[i].dot(n), 0.0, 1e-12);
    }
  }
}

TEST_P(DeltaModels, JointSideAnalysisInvertsPlatformSide) {
  const auto m = model();
  DeltaSampler sampler(m, 5);
  for (int k = 0; k < 500; ++k) {
    const auto s = sampler.state();
    DeltaMotion<double> a, b;
    ASSERT_EQ(motion_from_platform(m, s.p, s.pd, s.pdd, a), Status::Ok);
    ASSERT_EQ(motion_from_joints(m, a.pose.theta, a.thetad, a.thetadd, b), Status::Ok);
    EXPECT_LT((b.pose.p - s.p).norm(), 1e-12);
    EXPECT_LT((b.pd - s.pd).norm(), 1e-10 * (1 + s.pd.norm()));
    EXPECT_LT((b.pdd - s.pdd).norm(), 1e-9 * (1 + s.pdd.norm()));
  }
}

INSTANTIATE_TEST_SUITE_P(Geometries, DeltaModels, ::testing::Values(0, 1),
                         [](const ::testing::TestParamInfo<int>& i) { return i.param == 0 ? "brinker2015" : "ruu_gamma_offsets"; });

TEST(DeltaKinematics, UnreachableLeavesZeroedOutputs) {
  const DeltaModel<double> m;
  DeltaPose<double> pose;
  pose.theta.setConstant(7.0);
  EXPECT_EQ(inverse_kinematics(m, Vec3<double>(0, 0, -3.0), pose), Status::Unreachable);
  EXPECT_EQ(pose.theta, Vec3<double>::Zero());
  Vec3<double> p(1, 1, 1);
  EXPECT_EQ(inverse_kinematics(m, Vec3<double>(2.0, 0, -0.5), p), Status::Unreachable);
  EXPECT_EQ(p, Vec3<double>::Zero());
  // Forearms too short for the spheres about the arm tips to meet.
  DeltaParams<double> short_forearm;
  short_forearm.l = 0.2;
  DeltaModel<double> ms;
  ASSERT_EQ(DeltaModel<double>::create(short_forearm, ms), Status::Ok);
  p.setOnes();
  EXPECT_EQ(forward_kinematics(ms, Vec3<double>::Zero(), p), Status::Unreachable);
  EXPECT_EQ(p, Vec3<double>::Zero());
  Vec3<double> tau(1, 1, 1);
  EXPECT_EQ(inverse_dynamics(m, Vec3<double>(0, 0, -3.0), Vec3<double>::Zero(), Vec3<double>::Zero(), tau), Status::Unreachable);
  EXPECT_EQ(tau, Vec3<double>::Zero());
}

TEST(DeltaKinematics, NonFiniteInputIsReported) {
  const DeltaModel<double> m;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Vec3<double> out(1, 1, 1);
  for (const double bad : {nan, inf, -inf}) {
    for (int i = 0; i < 3; ++i) {
      Vec3<double> p(0.0, 0.0, -0.9);
      p(i) = bad;
      EXPECT_EQ(inverse_kinematics(m, p, out), Status::NonFiniteInput);
      EXPECT_EQ(out, Vec3<double>::Zero());
      EXPECT_EQ(forward_kinematics(m, p, out), Status::NonFiniteInput);
      Vec3<double> tau(1, 1, 1);
      EXPECT_EQ(inverse_dynamics(m, Vec3<double>(0, 0, -0.9), p, Vec3<double>::Zero(), tau), Status::NonFiniteInput);
      EXPECT_EQ(tau, Vec3<double>::Zero());
    }
  }
}

TEST(DeltaKinematics, SerialSingularityAtFullStretch) {
  const DeltaModel<double> m;
  const auto& q = m.params();
  // On the axis, every leg is fully stretched when |p - (R - r) e_i| = L + l.
  const double z = -std::sqrt((q.L + q.l) * (q.L + q.l) - (q.R - q.r) * (q.R - q.r));
  Mat3<double> J;
  EXPECT_EQ(jacobian(m, Vec3<double>(0, 0, z * (1 - 1e-12)), J), Status::Singular);
  EXPECT_EQ(J, Mat3<double>::Zero());
  Vec3<double> tau;
  EXPECT_EQ(inverse_dynamics(m, Vec3<double>(0, 0, z * (1 - 1e-12)), Vec3<double>::Zero(), Vec3<double>::Zero(), tau),
            Status::Singular);
  EXPECT_EQ(jacobian(m, Vec3<double>(0, 0, z * (1 - 1e-3)), J), Status::Ok);
  // The caller's threshold decides.
  Tolerances<double> strict{0.5, 1e-4};
  EXPECT_EQ(jacobian(m, Vec3<double>(0, 0, z * (1 - 1e-3)), J, strict), Status::Singular);
}

TEST(DeltaKinematics, ParallelSingularityWithCoplanarForearms) {
  DeltaParams<double> p;
  p.R = p.r = 0.1;
  p.L = 0.3;
  p.l = 0.3 * (1 + 1e-10);  // arms horizontal put the platform (almost) in the base plane
  DeltaModel<double> m;
  ASSERT_EQ(DeltaModel<double>::create(p, m), Status::Ok);
  DeltaPose<double> pose;
  ASSERT_EQ(forward_kinematics(m, Vec3<double>::Zero(), pose), Status::Ok);
  EXPECT_EQ(factorize(m, pose), Status::Singular);
  EXPECT_LT(pose.parallel_measure, 1e-4);
}

TEST(DeltaParams, ValidationRejectsImpossibleRobots) {
  DeltaModel<double> m;
  auto rejects = [&](auto edit) {
    DeltaParams<double> p;
    edit(p);
    return DeltaModel<double>::create(p, m) == Status::InvalidParameters;
  };
  EXPECT_TRUE(rejects([](DeltaParams<double>& p) { p.L = -0.35; }));
  EXPECT_TRUE(rejects([](DeltaParams<double>& p) { p.l = 0.0; }));
  EXPECT_TRUE(rejects([](DeltaParams<double>& p) { p.R = 2.0; }));          // L + l < |R - r|: no workspace
  EXPECT_TRUE(rejects([](DeltaParams<double>& p) { p.m2 = -0.1; }));
  EXPECT_TRUE(rejects([](DeltaParams<double>& p) { p.I1 = -1e-3; }));
  EXPECT_TRUE(rejects([](DeltaParams<double>& p) { p.gamma = Vec3<double>(0.3, 0.3, 0.3); }));
  DeltaParams<double> p;
  p.mP = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(DeltaModel<double>::create(p, m), Status::NonFiniteInput);
  const DeltaModel<double> ok_model;
  DeltaModel<double> heavier;
  EXPECT_EQ(ok_model.with_payload(-1.0, heavier), Status::InvalidParameters);
  ASSERT_EQ(ok_model.with_payload(3.0, heavier), Status::Ok);
  EXPECT_DOUBLE_EQ(heavier.params().mP, 5.5);
}
