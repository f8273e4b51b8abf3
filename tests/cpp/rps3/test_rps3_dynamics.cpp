// 3-RPS inverse dynamics: virtual work against Lagrange, the paper's equal-power claim
// for a vertical motion, power balance, static equilibrium, and the joint-space terms.
#include <gtest/gtest.h>

#include <cstdio>

#include "rps3/rps3_test_util.hpp"

namespace {

using namespace pardyn;
using namespace pardyn::rps3;
using namespace rps3_test;

const RPS3Model<double> kModel;
const Actuation kSchemes[2] = {Actuation::Revolute, Actuation::Prismatic};

DynamicsOptions<double> with_method(Method m) {
  DynamicsOptions<double> o;
  o.method = m;
  return o;
}

TEST(Rps3Dynamics, VirtualWorkAndLagrangeAgree) {
  std::mt19937 rng(31);
  double worst = 0;
  for (int n = 0; n < 1000; ++n) {
    const State s = random_state(rng);
    for (Actuation a : kSchemes) {
      Vec3d vw, lg;
      ASSERT_EQ(inverse_dynamics(kModel, a, s.x, s.xd, s.xdd, vw, with_method(Method::VirtualWork)), Status::Ok);
      ASSERT_EQ(inverse_dynamics(kModel, a, s.x, s.xd, s.xdd, lg, with_method(Method::Lagrange)), Status::Ok);
      const double e = (vw - lg).norm() / vw.norm();
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-9);
    }
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", worst);
  RecordProperty("worst_relative_difference", buf);
  std::printf("worst relative difference virtual work vs Lagrange: %s\n", buf);
}

TEST(Rps3Dynamics, VerticalMotionGivesEqualActuatorPowers) {
  // The paper's Fig. 3: z from Eq. 6 with alpha1* = alpha2* = 0.
  for (Actuation a : kSchemes) {
    double peak = 0;
    for (int k = 0; k <= 300; ++k) {
      const State s = paper_motion(0.01 * k, 1.2, 0.1, 0.0, 0.0);
      Vec3d tau, p;
      ASSERT_EQ(inverse_dynamics(kModel, a, s.x, s.xd, s.xdd, tau, {}, &p), Status::Ok);
      const double scale = std::max(1e-12, p.cwiseAbs().maxCoeff());
      EXPECT_LT(std::abs(p(0) - p(1)) / scale, 1e-12);
      EXPECT_LT(std::abs(p(0) - p(2)) / scale, 1e-12);
      EXPECT_LT(std::abs(tau(0) - tau(2)) / tau.cwiseAbs().maxCoeff(), 1e-12);
      peak = std::max(peak, scale);
    }
    EXPECT_GT(peak, 0.1);  // not trivially zero [W]
  }
}

// sum tau_i qd_i = dE/dt with E = T + V along x(t) = x + xd t + xdd t^2/2 + j t^3/6.
TEST(Rps3Dynamics, PowerBalance) {
  std::mt19937 rng(37);
  std::uniform_real_distribution<double> jerk(-5, 5);
  const double h = 1e-5;
  for (int n = 0; n < 200; ++n) {
    const State s = random_state(rng);
    const Vec3d j(jerk(rng), jerk(rng), jerk(rng));
    auto energy = [&](double t) {
      RPS3Motion<double> mo;
      const Vec3d x = s.x + s.xd * t + s.xdd * (t * t / 2) + j * (t * t * t / 6);
      const Vec3d xd = s.xd + s.xdd * t + j * (t * t / 2);
      const Vec3d xdd = s.xdd + j * t;
      EXPECT_EQ(motion_from_platform(kModel, x, xd, xdd, mo), Status::Ok);
      return kinetic_energy(kModel, mo) + potential_energy(kModel, mo.pose);
    };
    const double dEdt = (energy(-2 * h) - 8 * energy(-h) + 8 * energy(h) - energy(2 * h)) / (12 * h);
    for (Actuation a : kSchemes) {
      for (Method m : {Method::VirtualWork, Method::Lagrange}) {
        Vec3d tau, p;
        ASSERT_EQ(inverse_dynamics(kModel, a, s.x, s.xd, s.xdd, tau, with_method(m), &p), Status::Ok);
        EXPECT_NEAR(p.sum(), dEdt, 1e-6 * std::max(1.0, std::abs(dEdt)));
      }
    }
  }
}

// At rest the actuators balance the weight: tau = dV/dq, V(q) through forward kinematics.
TEST(Rps3Dynamics, StaticEquilibriumIsGradientOfPotential) {
  std::mt19937 rng(41);
  const double h = 1e-6;
  for (int n = 0; n < 100; ++n) {
    const State s = random_state(rng);
    for (Actuation a : kSchemes) {
      Vec3d tau;
      ASSERT_EQ(inverse_dynamics(kModel, a, s.x, Vec3d::Zero().eval(), Vec3d::Zero().eval(), tau), Status::Ok);
      RPS3Pose<double> pose;
      ASSERT_EQ(inverse_kinematics(kModel, s.x, pose), Status::Ok);
      const Vec3d q = joints(pose, a);
      Vec3d grad;
      for (int k = 0; k < 3; ++k) {
        RPS3Pose<double> pp, pm;
        ASSERT_EQ(forward_kinematics(kModel, a, Vec3d(q + h * Vec3d::Unit(k)), s.x, pp), Status::Ok);
        ASSERT_EQ(forward_kinematics(kModel, a, Vec3d(q - h * Vec3d::Unit(k)), s.x, pm), Status::Ok);
        grad(k) = (potential_energy(kModel, pp) - potential_energy(kModel, pm)) / (2 * h);
      }
      EXPECT_LT((tau - grad).norm(), 1e-6 * std::max(1.0, tau.norm()));
      Vec3d tg;  // the generic kernel's gravity terms, configured by forward kinematics
      DynamicsOptions<double> o;
      o.use_seed = true;
      o.seed = s.x;
      ASSERT_EQ(gravity_efforts(kModel, a, q, tg, o), Status::Ok);
      EXPECT_LT((tg - tau).norm(), 1e-9 * tau.norm());
    }
  }
}

TEST(Rps3Dynamics, JointSpaceTermsThroughGenericKernels) {
  std::mt19937 rng(43);
  for (int n = 0; n < 200; ++n) {
    const State s = random_state(rng);
    RPS3Motion<double> mo;
    ASSERT_EQ(motion_from_platform(kModel, s.x, s.xd, s.xdd, mo), Status::Ok);
    for (Actuation a : kSchemes) {
      DynamicsOptions<double> o;
      o.use_seed = true;
      o.seed = s.x + Vec3d(0.01, -0.02, 0.02);
      const Vec3d q = joints(mo.pose, a), qd = joint_rates(mo, a), qdd = joint_accelerations(mo, a);
      Vec3d tau_joint, tau_task, hq, qdd_back;
      Mat3d M;
      ASSERT_EQ(inverse_dynamics_joint(kModel, a, q, qd, qdd, tau_joint, o), Status::Ok);
      ASSERT_EQ(inverse_dynamics(kModel, a, s.x, s.xd, s.xdd, tau_task), Status::Ok);
      EXPECT_LT(rel_err(tau_joint, tau_task), 1e-9);
      ASSERT_EQ(mass_matrix(kModel, a, q, M, o), Status::Ok);
      ASSERT_EQ(bias(kModel, a, q, qd, hq, o), Status::Ok);
      EXPECT_LT(rel_err(Vec3d(M * qdd + hq), tau_joint), 1e-9);
      EXPECT_LT((M - M.transpose()).norm(), 1e-12 * M.norm());
      EXPECT_GT(M.ldlt().vectorD().minCoeff(), 0.0);
      // The kinetic energy is the quadratic form of M.
      EXPECT_NEAR(0.5 * qd.dot(M * qd), kinetic_energy(kModel, mo), 1e-9 * kinetic_energy(kModel, mo));
      RPS3Pose<double> pose;
      ASSERT_EQ(forward_kinematics(kModel, a, q, o.seed, pose), Status::Ok);
      const double T = a == Actuation::Revolute ? RevoluteTraits<double>::kinetic_energy(kModel, pose, qd, o)
                                                : PrismaticTraits<double>::kinetic_energy(kModel, pose, qd, o);
      EXPECT_NEAR(T, kinetic_energy(kModel, mo), 1e-9 * T);
      EXPECT_NEAR(RevoluteTraits<double>::potential_energy(kModel, pose, o), potential_energy(kModel, mo.pose), 1e-9);
      ASSERT_EQ(forward_dynamics(kModel, a, q, qd, tau_joint, qdd_back, o), Status::Ok);
      EXPECT_LT(rel_err(qdd_back, qdd), 1e-8);
    }
  }
}

TEST(Rps3Dynamics, LagrangeMultipliersCloseTheLoops) {
  // The multipliers are the forces the spherical joints transmit; the platform's Newton
  // equation is their sum: mp (pdd - g) = -sum_i f_i (Phi_p = -I on each leg).
  std::mt19937 rng(47);
  for (int n = 0; n < 50; ++n) {
    const State s = random_state(rng);
    RPS3Motion<double> mo;
    ASSERT_EQ(motion_from_platform(kModel, s.x, s.xd, s.xdd, mo), Status::Ok);
    for (Actuation a : kSchemes) {
      Vec3d tau;
      Eigen::Matrix<double, 9, 1> mu;
      ASSERT_EQ(lagrange(kModel, mo, a, tau, {}, &mu), Status::Ok);
      const Vec3d sum = mu.segment<3>(0) + mu.segment<3>(3) + mu.segment<3>(6);
      EXPECT_LT((-sum - 5.0 * (mo.pdd - kModel.gravity())).norm(), 1e-9 * sum.norm());
    }
  }
}

TEST(Rps3Dynamics, SingularSchemeIsReportedWithZeroOutputs) {
  // Near alpha1 = alpha2 = 0.25 the revolute scheme is singular; the prismatic one is not.
  Vec3d x(1.3, 0.0, 0.0), tau, p;
  double lo = 1, lo_x = 0;
  for (int k = 0; k <= 1000; ++k) {
    RPS3Pose<double> pose;
    const double t = 0.2 + 1e-4 * k;
    ASSERT_EQ(configure_pose(kModel, Vec3d(1.3, t, t), Actuation::Prismatic, pose), Status::Ok);
    if (pose.revolute_measure < lo) { lo = pose.revolute_measure; lo_x = t; }
  }
  ASSERT_LT(lo, 1e-3);
  x << 1.3, lo_x, lo_x;
  DynamicsOptions<double> o;
  o.tol.min_actuation = 2e-3;
  EXPECT_EQ(inverse_dynamics(kModel, Actuation::Revolute, x, Vec3d::Ones().eval(), Vec3d::Ones().eval(), tau, o, &p),
            Status::Singular);
  EXPECT_TRUE(tau.isZero());
  EXPECT_TRUE(p.isZero());
  EXPECT_EQ(inverse_dynamics(kModel, Actuation::Prismatic, x, Vec3d::Ones().eval(), Vec3d::Ones().eval(), tau, o), Status::Ok);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(inverse_dynamics(kModel, Actuation::Prismatic, x, Vec3d(nan, 0, 0), Vec3d::Zero().eval(), tau),
            Status::NonFiniteInput);
  EXPECT_TRUE(tau.isZero());
}

TEST(Rps3Dynamics, InvalidParametersAreRefused) {
  RPS3Model<double> m;
  RPS3Params<double> p = staicu_example<double>();
  p.m1 = -1;
  EXPECT_EQ(RPS3Model<double>::create(p, m), Status::InvalidParameters);
  p = staicu_example<double>();
  p.Jp(0, 1) = 0.1;  // not symmetric
  EXPECT_EQ(RPS3Model<double>::create(p, m), Status::InvalidParameters);
  p = staicu_example<double>();
  p.Jp(2, 2) = 10;  // violates the triangle inequality
  EXPECT_EQ(RPS3Model<double>::create(p, m), Status::InvalidParameters);
  p = staicu_example<double>();
  p.r = std::numeric_limits<double>::infinity();
  EXPECT_EQ(RPS3Model<double>::create(p, m), Status::NonFiniteInput);
}

TEST(Rps3Dynamics, CastToFloatReportsParametersInvalidInFloat) {
  RPS3Params<double> p = staicu_example<double>();
  p.mp = 1e39;  // a valid double, infinite in float
  RPS3Model<double> md;
  ASSERT_EQ(RPS3Model<double>::create(p, md), Status::Ok);
  RPS3Model<float> mf;
  EXPECT_EQ(md.cast<float>(mf), Status::NonFiniteInput);
  EXPECT_FLOAT_EQ(mf.params().mp, staicu_example<float>().mp) << "out must be left unchanged";
  p = staicu_example<double>();
  p.Jp = 1e-50 * p.Jp;  // positive in double, all zero in float: still a valid (massless) tensor
  p.m1 = 1e-50;
  ASSERT_EQ(RPS3Model<double>::create(p, md), Status::Ok);
  EXPECT_EQ(md.cast<float>(mf), Status::Ok);
  EXPECT_EQ(mf.params().m1, 0.0f);
  EXPECT_EQ(kModel.cast<float>(mf), Status::Ok);
  EXPECT_FLOAT_EQ(mf.params().l0, float(kModel.params().l0));
}

TEST(Rps3Dynamics, SingleFloatAgreesWithDouble) {
  const RPS3Model<float> mf = kModel.cast<float>();
  std::mt19937 rng(53);
  for (int n = 0; n < 100; ++n) {
    const State s = random_state(rng);
    for (Actuation a : kSchemes) {
      for (Method m : {Method::VirtualWork, Method::Lagrange}) {
        DynamicsOptions<float> of;
        of.method = m;
        Vec3<float> tf;
        Vec3d td;
        ASSERT_EQ(inverse_dynamics(mf, a, s.x.cast<float>().eval(), s.xd.cast<float>().eval(),
                                   s.xdd.cast<float>().eval(), tf, of),
                  Status::Ok);
        ASSERT_EQ(inverse_dynamics(kModel, a, s.x, s.xd, s.xdd, td), Status::Ok);
        EXPECT_LT(rel_err(tf.cast<double>(), td), 1e-4);
      }
      Vec3<float> tj;
      RPS3Motion<double> mo;
      ASSERT_EQ(motion_from_platform(kModel, s.x, s.xd, s.xdd, mo), Status::Ok);
      DynamicsOptions<float> of;
      of.use_seed = true;
      of.seed = s.x.cast<float>();
      ASSERT_EQ(inverse_dynamics_joint(mf, a, Vec3<float>(joints(mo.pose, a).cast<float>()),
                                       Vec3<float>(joint_rates(mo, a).cast<float>()),
                                       Vec3<float>(joint_accelerations(mo, a).cast<float>()), tj, of),
                Status::Ok);
    }
  }
}

}  // namespace
