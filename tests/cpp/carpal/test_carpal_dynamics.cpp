// Carpal Wrist inverse dynamics: Lagrange and virtual work agree, energy and statics hold,
// the joint-space terms are consistent, the tool-mass model is the source's Eq. 5.11,
// and the legs add inertia.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>

#include "carpal/carpal_fixtures.hpp"
#include "common/traits_checks.hpp"

using namespace pardyn;
using namespace pardyn::carpal;
using pardyn_test::CarpalSampler;
using Traits = CarpalTraits<double>;

namespace {

DynamicsOptions<double> options(Method method) {
  DynamicsOptions<double> o;
  o.method = method;
  return o;
}

double relative(const Vec3<double>& a, const Vec3<double>& b) { return (a - b).norm() / (1e-12 + b.norm()); }

}  // namespace

TEST(CarpalDynamics, LagrangeAndVirtualWorkAgree) {
  for (int model = 0; model < 2; ++model) {
    const CarpalModel<double> m = model == 0 ? pardyn_test::tool_only_wrist() : pardyn_test::loaded_wrist();
    CarpalSampler sampler(m, 100 + model);
    double worst = 0;
    for (int k = 0; k < 500; ++k) {
      const auto s = sampler.state();
      Vec3<double> tl, tv;
      ASSERT_EQ(inverse_dynamics_joint(m, s.theta, s.thetad, s.thetadd, tl, options(Method::Lagrange)), Status::Ok);
      ASSERT_EQ(inverse_dynamics_joint(m, s.theta, s.thetad, s.thetadd, tv, options(Method::VirtualWork)), Status::Ok);
      worst = std::max(worst, relative(tv, tl));
    }
    EXPECT_LT(worst, 1e-9);
    std::printf("%s model: Lagrange vs virtual work, worst relative difference %.2e over 500 states\n",
                model == 0 ? "tool-mass" : "full", worst);
  }
}

TEST(CarpalDynamics, PowerBalanceStaticsAndJointSpaceTerms) {
  for (int model = 0; model < 2; ++model) {
    const CarpalModel<double> m = model == 0 ? pardyn_test::tool_only_wrist() : pardyn_test::loaded_wrist();
    CarpalSampler sampler(m, 200 + model);
    for (int k = 0; k < 40; ++k) {
      const auto s = sampler.state();
      for (const Method method : {Method::VirtualWork, Method::Lagrange}) {
        const auto o = options(method);
        pardyn_test::check_power_balance<Traits>(m, s.theta, s.thetad, s.thetadd, o, 1e-7);
        pardyn_test::check_static_equilibrium<Traits>(m, s.theta, o, 1e-8);
        pardyn_test::check_mass_matrix_and_bias<Traits>(m, s.theta, s.thetad, s.thetadd, o, 1e-12);
        pardyn_test::check_forward_inverse<Traits>(m, s.theta, s.thetad, s.thetadd, o, 1e-9);
      }
    }
  }
}

// Power balance with exact (dual-number) energy rates, as a second check independent of
// any finite-difference step: tau . thd = dE/dt for the virtual-work efforts.
TEST(CarpalDynamics, ExactPowerBalance) {
  const CarpalModel<double> m = pardyn_test::loaded_wrist();
  CarpalSampler sampler(m, 300);
  double worst = 0;
  for (int k = 0; k < 300; ++k) {
    const auto s = sampler.state();
    Vec3<double> tau;
    ASSERT_EQ(inverse_dynamics_joint(m, s.theta, s.thetad, s.thetadd, tau), Status::Ok);
    Vec3<Dual<double>> q, qd;
    for (int j = 0; j < 3; ++j) {
      q(j) = Dual<double>(s.theta(j), s.thetad(j));
      qd(j) = Dual<double>(s.thetad(j), s.thetadd(j));
    }
    const Energy<Dual<double>> E = energy<Dual<double>>(m, q, qd);
    const double dEdt = E.kinetic.d + E.potential.d;
    worst = std::max(worst, std::abs(tau.dot(s.thetad) - dEdt) / (1e-12 + tau.cwiseAbs().dot(s.thetad.cwiseAbs())));
  }
  EXPECT_LT(worst, 1e-11);
  std::printf("exact power balance: worst relative residual %.2e\n", worst);
}

// The tool-mass energies are the source's Eq. 5.11 with Eqs. 5.5-5.7, on a meridian
// (alpha constant, where Eq. 5.5 is the mirror-image frame and Eq. 5.6 its angular velocity).
TEST(CarpalDynamics, ToolMassModelIsTheSourcesEnergyOnAMeridian) {
  const CarpalModel<double> m = pardyn_test::tool_only_wrist();
  const auto& q = m.params();
  const double alpha = 0.0;
  for (double beta = -1.5; beta <= 1.5; beta += 0.1) {
    const double p = 0.04, bd = 0.7, pd = -0.05;
    CarpalMotion<double> mo;
    ASSERT_EQ(motion_from_tool(m, Vec3<double>(alpha, beta, p), Vec3<double>(0, bd, pd), Vec3<double>::Zero(), mo),
              Status::Ok);
    const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
    Mat3<double> R;
    R << ca * cb, -sa, ca * sb, sa * cb, ca, sa * sb, -sb, 0, cb;  // Eq. 5.5
    const Vec3<double> w(-sa * bd, ca * bd, 0);                    // Eq. 5.6
    // Eq. 5.7 with J_3k thd_k = pd: v = (e3 + R e3) pd + w x (R e3 p + R G).
    const Vec3<double> v = (Vec3<double>::UnitZ() + R.col(2)) * pd + w.cross(R.col(2) * p + R * q.tool_com);
    const double T = 0.5 * q.tool_mass * v.squaredNorm() + 0.5 * w.dot(R * q.tool_inertia * R.transpose() * w);
    const double V = q.tool_mass * 9.81 * (p + R(2, 2) * p + R.row(2).dot(q.tool_com));  // Eq. 5.11
    const Energy<double> E = energy<double>(m, mo.pose.theta, mo.thetad);
    EXPECT_NEAR(E.kinetic, T, 1e-12 * (1 + T)) << "beta " << beta;
    EXPECT_NEAR(E.potential, V, 1e-12 * (1 + std::abs(V))) << "beta " << beta;
    EXPECT_NEAR((mo.omega - w).norm(), 0.0, 1e-12);
  }
}

TEST(CarpalDynamics, LegsAddInertia) {
  const CarpalModel<double> tool = pardyn_test::tool_only_wrist();
  CarpalParams<double> p = tool.params();
  p.base_leg = slender_leg(0.05, p.l);
  p.distal_leg = slender_leg(0.05, p.l);
  p.node_mass = 0.01;
  CarpalModel<double> full;
  ASSERT_EQ(CarpalModel<double>::create(p, full), Status::Ok);
  CarpalSampler sampler(tool, 400);
  for (int k = 0; k < 100; ++k) {
    const Vec3<double> th = sampler.theta();
    Mat3<double> Mt, Mf;
    ASSERT_EQ(mass_matrix(tool, th, Mt), Status::Ok);
    ASSERT_EQ(mass_matrix(full, th, Mf), Status::Ok);
    Eigen::SelfAdjointEigenSolver<Mat3<double>> eig(Mf - Mt);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(CarpalDynamics, ToolStateAndJointStateAgree) {
  const CarpalModel<double> m = pardyn_test::loaded_wrist();
  CarpalSampler sampler(m, 500);
  for (int k = 0; k < 100; ++k) {
    const Vec3<double> x = sampler.tool(), xd = sampler.vector(1.0), xdd = sampler.vector(10.0);
    Vec3<double> a, b;
    ASSERT_EQ(inverse_dynamics(m, x, xd, xdd, a), Status::Ok);
    CarpalMotion<double> mo;
    ASSERT_EQ(motion_from_tool(m, x, xd, xdd, mo), Status::Ok);
    ASSERT_EQ(inverse_dynamics_joint(m, mo.pose.theta, mo.thetad, mo.thetadd, b, options(Method::Lagrange)), Status::Ok);
    EXPECT_LT(relative(a, b), 1e-9);
  }
}

TEST(CarpalDynamics, GravityFollowsItsDirection) {
  // Rotating gravity and the wrist together about z by a leg pitch (120 deg) permutes the legs.
  CarpalParams<double> p = pardyn_test::loaded_wrist().params();
  p.tool_com = Vec3<double>(0, 0, 0.02);
  p.tool_inertia = Vec3<double>(1e-3, 1e-3, 0.8e-3).asDiagonal();
  CarpalModel<double> m1, m2;
  ASSERT_EQ(CarpalModel<double>::create(p, m1), Status::Ok);
  const Mat3<double> Rz = Eigen::AngleAxisd(2.0943951023931953, Vec3<double>::UnitZ()).toRotationMatrix();
  p.gravity = Rz * p.gravity;
  ASSERT_EQ(CarpalModel<double>::create(p, m2), Status::Ok);
  CarpalSampler sampler(m1, 600);
  for (int k = 0; k < 50; ++k) {
    const auto s = sampler.state();
    const auto perm = [](const Vec3<double>& v) { return Vec3<double>(v(2), v(0), v(1)); };
    Vec3<double> t1, t2;
    ASSERT_EQ(inverse_dynamics_joint(m1, s.theta, s.thetad, s.thetadd, t1), Status::Ok);
    ASSERT_EQ(inverse_dynamics_joint(m2, perm(s.theta), perm(s.thetad), perm(s.thetadd), t2), Status::Ok);
    EXPECT_LT(relative(t2, perm(t1)), 1e-10);
  }
}

TEST(CarpalDynamics, FloatAgreesWithDouble) {
  const CarpalModel<double> m = pardyn_test::loaded_wrist();
  const CarpalModel<float> mf = m.cast<float>();
  CarpalSampler sampler(m, 700);
  for (int k = 0; k < 100; ++k) {
    const auto s = sampler.state();
    Vec3<double> t;
    ASSERT_EQ(inverse_dynamics_joint(m, s.theta, s.thetad, s.thetadd, t), Status::Ok);
    for (const Method method : {Method::VirtualWork, Method::Lagrange}) {
      DynamicsOptions<float> o;
      o.method = method;
      Vec3<float> tf;
      const Vec3<float> a = s.theta.cast<float>(), b = s.thetad.cast<float>(), c = s.thetadd.cast<float>();
      ASSERT_EQ(inverse_dynamics_joint(mf, a, b, c, tf, o), Status::Ok);
      EXPECT_LT((tf.cast<double>() - t).norm() / (1e-3 + t.norm()), 2e-3);
    }
  }
}

TEST(CarpalDynamics, FailuresAreReportedWithZeroedOutputs) {
  const CarpalModel<double> m;
  Vec3<double> tau(1, 1, 1);
  EXPECT_EQ(inverse_dynamics(m, Vec3<double>(0, 0, 0.09), Vec3<double>::Zero(), Vec3<double>::Zero(), tau),
            Status::Unreachable);
  EXPECT_EQ(tau, Vec3<double>::Zero());
  const double th0 = std::acos(0.03 / 0.07);
  Mat3<double> M = Mat3<double>::Ones();
  EXPECT_EQ(mass_matrix(m, Vec3<double>(th0, th0, th0), M), Status::Singular);
  EXPECT_EQ(M, Mat3<double>::Zero());
  CarpalParams<double> bad;
  bad.l = -1;
  CarpalModel<double> out;
  EXPECT_EQ(CarpalModel<double>::create(bad, out), Status::InvalidParameters);
  bad = CarpalParams<double>();
  bad.tool_inertia = Vec3<double>(1, 0.1, 0.1).asDiagonal();  // violates the triangle inequality
  EXPECT_EQ(CarpalModel<double>::create(bad, out), Status::InvalidParameters);
  bad = CarpalParams<double>();
  bad.gravity.x() = NAN;
  EXPECT_EQ(CarpalModel<double>::create(bad, out), Status::NonFiniteInput);
}

TEST(CarpalDynamics, CastToFloatReportsParametersInvalidInFloat) {
  CarpalParams<double> q;
  q.tool_mass = 1e39;  // a valid double, infinite in float
  CarpalModel<double> md;
  ASSERT_EQ(CarpalModel<double>::create(q, md), Status::Ok);
  CarpalModel<float> mf;
  EXPECT_EQ(md.cast<float>(mf), Status::NonFiniteInput);
  EXPECT_FLOAT_EQ(mf.params().tool_mass, CarpalParams<float>().tool_mass) << "out must be left unchanged";
  EXPECT_EQ(CarpalModel<double>().cast<float>(mf), Status::Ok);
  EXPECT_FLOAT_EQ(mf.params().l, float(CarpalParams<double>().l));
}
