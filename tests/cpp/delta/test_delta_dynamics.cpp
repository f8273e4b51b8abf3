// Delta inverse dynamics: the three formulations agree, the joint-space terms are
// consistent, energy and statics hold, payload and float behave.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "common/traits_checks.hpp"
#include "delta/delta_fixtures.hpp"

using namespace pardyn;
using namespace pardyn::delta;
using pardyn_test::DeltaSampler;
using Traits = DeltaTraits<double>;

namespace {

// A robot with every inertial term switched on (motor inertia, elbow masses, offset arm
// centre of mass), so that no term can hide behind a zero.
DeltaModel<double> loaded_robot() {
  DeltaParams<double> p;
  p.c1 = 0.12;
  p.I1 = 0.004;
  p.Im = 0.0025;
  p.mE = 0.08;
  p.rP = Vec3<double>(0.01, -0.02, 0.03);
  DeltaModel<double> m;
  EXPECT_EQ(DeltaModel<double>::create(p, m), Status::Ok);
  return m;
}

struct Case {
  const char* name;
  ForearmModel<double> forearm;
};
const Case kModels[] = {{"complete", ForearmModel<double>::complete()},
                        {"A", ForearmModel<double>::model_A()},
                        {"B", ForearmModel<double>::model_B()},
                        {"nu1_0.3", ForearmModel<double>::simplified(0.3)}};

DynamicsOptions<double> options(const ForearmModel<double>& f, Method method = Method::Lagrange) {
  DynamicsOptions<double> o;
  o.forearm = f;
  o.method = method;
  return o;
}

}  // namespace

TEST(DeltaDynamics, ThreeFormulationsAgreeOnRandomStates) {
  for (const auto& model : {DeltaModel<double>(), loaded_robot()}) {
    DeltaSampler sampler(model, 11);
    const int n = pardyn_test::sample_count(3000);
    for (const Case& c : kModels) {
      double worst = 0;
      for (int k = 0; k < n; ++k) {
        const auto s = sampler.state();
        Vec3<double> t_l, t_v, t_n;
        ASSERT_EQ(inverse_dynamics(model, s.p, s.pd, s.pdd, t_l, options(c.forearm, Method::Lagrange)), Status::Ok);
        ASSERT_EQ(inverse_dynamics(model, s.p, s.pd, s.pdd, t_v, options(c.forearm, Method::VirtualWork)), Status::Ok);
        ASSERT_EQ(inverse_dynamics(model, s.p, s.pd, s.pdd, t_n, options(c.forearm, Method::NewtonEuler)), Status::Ok);
        const double scale = t_l.cwiseAbs().maxCoeff();
        worst = std::max(worst, std::max((t_v - t_l).cwiseAbs().maxCoeff(), (t_n - t_l).cwiseAbs().maxCoeff()) / scale);
      }
      EXPECT_LT(worst, 1e-9) << c.name;
      std::printf("[formulations] %-9s worst relative disagreement over %d states: %.2e\n", c.name, n, worst);
    }
  }
}

// inverse_dynamics' Lagrange path is one pass over the legs (lagrange_from_platform); it
// must give the numbers and the statuses of motion_from_platform + lagrange, also at the
// workspace's edges, at singular poses and for tight or NaN tolerances.
TEST(DeltaDynamics, OnePassLagrangeMatchesTwoStepPath) {
  const DeltaModel<double> model = loaded_robot();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-1.4, 1.4), uz(-1.6, 0.2);
  std::normal_distribution<double> n(0.0, 2.0);
  const Tolerances<double> tols[] = {{}, {0.05, 0.05}, {0.3, 0.0}, {0.0, 0.4}, {std::nan(""), 0.1}};
  int ok_count = 0, refused = 0;
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const Vec3<double> p(ux(rng), ux(rng), uz(rng)), pd(n(rng), n(rng), n(rng)), pdd(5 * n(rng), 5 * n(rng), 5 * n(rng));
    const Tolerances<double>& tol = tols[k % 5];
    const ForearmModel<double> f = kModels[k % 4].forearm;
    DynamicsOptions<double> o = options(f);
    o.tol = tol;
    Vec3<double> fast;
    const Status st_fast = inverse_dynamics(model, p, pd, pdd, fast, o);
    DeltaMotion<double> mo;
    Status st_two = motion_from_platform(model, p, pd, pdd, mo, tol);
    Vec3<double> two = Vec3<double>::Zero();
    if (ok(st_two)) lagrange(model, mo, f, two);
    ASSERT_EQ(st_fast, st_two) << "state " << k;
    if (!ok(st_fast)) {
      EXPECT_EQ(fast, Vec3<double>::Zero());
      ++refused;
      continue;
    }
    ++ok_count;
    worst = std::max(worst, (fast - two).cwiseAbs().maxCoeff() / std::max(1.0, two.cwiseAbs().maxCoeff()));
  }
  EXPECT_GT(ok_count, 1000);
  EXPECT_GT(refused, 2000);
  EXPECT_LT(worst, 1e-11);
  std::printf("[one pass] %d states Ok, %d refused with the same status; worst difference %.2e\n", ok_count, refused,
              worst);
}

TEST(DeltaDynamics, PlatformAndJointStateEntryPointsAgree) {
  const auto m = loaded_robot();
  DeltaSampler sampler(m, 12);
  for (int k = 0; k < 500; ++k) {
    const auto s = sampler.state();
    DeltaMotion<double> mo;
    ASSERT_EQ(motion_from_platform(m, s.p, s.pd, s.pdd, mo), Status::Ok);
    Vec3<double> t1, t2;
    ASSERT_EQ(inverse_dynamics(m, s.p, s.pd, s.pdd, t1), Status::Ok);
    ASSERT_EQ(inverse_dynamics_joint(m, mo.pose.theta, mo.thetad, mo.thetadd, t2), Status::Ok);
    EXPECT_LT((t1 - t2).norm(), 1e-9 * (1 + t1.norm()));
  }
}

// The planner's path terms (DeltaTraits::path_terms, one pass over the legs): a = M q' and
// b = M q'' + C(q, q') q' equal the generic route's two efforts calls minus g, for every
// method and forearm model, and a equals the closed-form M times q'.
TEST(DeltaDynamics, PathTermsAreTheEffortsRoute) {
  for (const auto& model : {DeltaModel<double>(), loaded_robot()}) {
    DeltaSampler sampler(model, 14);
    for (const Case& c : kModels) {
      for (int k = 0; k < 300; ++k) {
        const Vec3<double> th = sampler.joints(), dq = sampler.vector(2.0), ddq = sampler.vector(20.0);
        const auto opt = options(c.forearm, static_cast<Method>(k % 3));
        DeltaPose<double> pose;
        ASSERT_EQ(Traits::configure(model, th, pose, opt), Status::Ok);
        Vec3<double> g, a, b, ta, tb;
        ASSERT_EQ(configured_path_terms<Traits>(model, pose, dq, ddq, opt, g, a, b), Status::Ok);
        ASSERT_EQ(Traits::efforts(model, pose, Vec3<double>::Zero(), dq, opt, ta), Status::Ok);
        ASSERT_EQ(Traits::efforts(model, pose, dq, ddq, opt, tb), Status::Ok);
        const double scale = 1.0 + ta.norm() + tb.norm();
        EXPECT_LT((a - (ta - g)).norm() / scale, 1e-12) << c.name << " " << k;
        EXPECT_LT((b - (tb - g)).norm() / scale, 1e-12) << c.name << " " << k;
        Mat3<double> M;
        ASSERT_EQ(Traits::mass_matrix(model, pose, opt, M), Status::Ok);
        EXPECT_LT((a - M * dq).norm() / (1.0 + a.norm()), 1e-12) << c.name << " " << k;
      }
    }
  }
  // Float: the same terms to float's rounding.
  const DeltaModel<float> mf;
  const DynamicsOptions<float> of;
  DeltaPose<float> pf;
  const Vec3<float> th(0.2f, -0.1f, 0.4f), dq(1.0f, -0.5f, 0.7f), ddq(3.0f, 2.0f, -4.0f);
  ASSERT_EQ(DeltaTraits<float>::configure(mf, th, pf, of), Status::Ok);
  Vec3<float> g, a, b, ta, tb;
  ASSERT_EQ(configured_path_terms<DeltaTraits<float>>(mf, pf, dq, ddq, of, g, a, b), Status::Ok);
  ASSERT_EQ(DeltaTraits<float>::efforts(mf, pf, Vec3<float>::Zero(), dq, of, ta), Status::Ok);
  ASSERT_EQ(DeltaTraits<float>::efforts(mf, pf, dq, ddq, of, tb), Status::Ok);
  EXPECT_LT((a - (ta - g)).norm() / (1.0f + ta.norm()), 1e-5f);
  EXPECT_LT((b - (tb - g)).norm() / (1.0f + tb.norm()), 1e-5f);
}

TEST(DeltaDynamics, JointSpaceTermsEnergyAndStatics) {
  for (const auto& model : {DeltaModel<double>(), loaded_robot()}) {
    DeltaSampler sampler(model, 13);
    for (const Case& c : kModels) {
      for (int k = 0; k < 100; ++k) {
        const Vec3<double> th = sampler.joints();
        const Vec3<double> thd = sampler.vector(2.0), thdd = sampler.vector(20.0);
        const auto opt = options(c.forearm, static_cast<Method>(k % 3));
        pardyn_test::check_mass_matrix_and_bias<Traits>(model, th, thd, thdd, opt, 1e-11);
        pardyn_test::check_power_balance<Traits>(model, th, thd, thdd, opt, 1e-7);
        pardyn_test::check_static_equilibrium<Traits>(model, th, opt, 1e-8);
        pardyn_test::check_forward_inverse<Traits>(model, th, thd, thdd, opt, 1e-10);
      }
    }
  }
}

TEST(DeltaDynamics, StaticPayloadTorquesAreJacobianTransposeOfWeight) {
  const DeltaModel<double> m;
  DeltaModel<double> heavy;
  ASSERT_EQ(m.with_payload(3.0, heavy), Status::Ok);
  DeltaSampler sampler(m, 14);
  for (int k = 0; k < 200; ++k) {
    const Vec3<double> p = sampler.position();
    Vec3<double> t0, t1;
    Mat3<double> J;
    ASSERT_EQ(inverse_dynamics(m, p, Vec3<double>::Zero(), Vec3<double>::Zero(), t0), Status::Ok);
    ASSERT_EQ(inverse_dynamics(heavy, p, Vec3<double>::Zero(), Vec3<double>::Zero(), t1), Status::Ok);
    ASSERT_EQ(jacobian(m, p, J), Status::Ok);
    // Virtual work of the extra weight: tau . dtheta + W . dp = 0 with dp = J dtheta.
    const Vec3<double> expected = -J.transpose() * (3.0 * m.gravity());
    EXPECT_LT((t1 - t0 - expected).norm(), 1e-11 * (1 + expected.norm()));
  }
}

TEST(DeltaDynamics, RestingRobotNeedsNegativeTorques) {
  const DeltaModel<double> m;
  Vec3<double> tau;
  ASSERT_EQ(inverse_dynamics(m, Vec3<double>(0, 0, -0.9), Vec3<double>::Zero(), Vec3<double>::Zero(), tau), Status::Ok);
  EXPECT_LT(tau.maxCoeff(), 0.0);
  EXPECT_NEAR(tau(0), tau(1), 1e-12);
  EXPECT_NEAR(tau(1), tau(2), 1e-12);
  DeltaParams<double> weightless;
  weightless.g0 = 0;
  DeltaModel<double> m0;
  ASSERT_EQ(DeltaModel<double>::create(weightless, m0), Status::Ok);
  ASSERT_EQ(inverse_dynamics(m0, Vec3<double>(0.1, 0, -0.9), Vec3<double>::Zero(), Vec3<double>::Zero(), tau), Status::Ok);
  EXPECT_LT(tau.norm(), 1e-14);
}

TEST(DeltaDynamics, NewtonEulerInternalForcesBalance) {
  const auto m = loaded_robot();
  const auto& q = m.params();
  DeltaSampler sampler(m, 15);
  for (int k = 0; k < 300; ++k) {
    const auto s = sampler.state();
    DeltaMotion<double> mo;
    ASSERT_EQ(motion_from_platform(m, s.p, s.pd, s.pdd, mo), Status::Ok);
    Vec3<double> tau;
    InternalForces<double> F;
    newton_euler(m, mo, ForearmModel<double>::complete(), tau, &F);
    ASSERT_TRUE(F.rods_resolved);
    // Platform: Newton and Euler (about p, non-rotating body) with the six rod forces.
    Vec3<double> force = q.mP * m.gravity(), moment = q.rP.cross(q.mP * (m.gravity() - s.pdd));
    for (int i = 0; i < 3; ++i) {
      const Vec3<double> n_hat = mo.pose.legs[i].rod / q.l;
      const double plus = (F.axial(i) + F.rod_difference(i)) / 2, minus = (F.axial(i) - F.rod_difference(i)) / 2;
      const Vec3<double> fp = -(F.tangential[i] / 2 + plus * n_hat), fm = -(F.tangential[i] / 2 + minus * n_hat);
      force += fp + fm;
      moment += (q.r * m.e(i) + q.w * m.u(i)).cross(fp) + (q.r * m.e(i) - q.w * m.u(i)).cross(fm);
      EXPECT_NEAR(F.tangential[i].dot(n_hat), 0.0, 1e-9);
    }
    EXPECT_LT((force - q.mP * s.pdd).norm(), 1e-9 * (1 + force.norm()));
    EXPECT_LT(moment.norm(), 1e-9 * (1 + q.mP * 10));
  }
}

TEST(DeltaDynamics, PlatformOffsetChangesRodSplitNotTorques) {
  DeltaParams<double> p;
  DeltaModel<double> m0, m1;
  ASSERT_EQ(DeltaModel<double>::create(p, m0), Status::Ok);
  p.rP = Vec3<double>(0.05, 0.0, 0.1);
  ASSERT_EQ(DeltaModel<double>::create(p, m1), Status::Ok);
  DeltaSampler sampler(m0, 16);
  const auto s = sampler.state();
  DeltaMotion<double> mo0, mo1;
  ASSERT_EQ(motion_from_platform(m0, s.p, s.pd, s.pdd, mo0), Status::Ok);
  ASSERT_EQ(motion_from_platform(m1, s.p, s.pd, s.pdd, mo1), Status::Ok);
  Vec3<double> t0, t1;
  InternalForces<double> F0, F1;
  newton_euler(m0, mo0, ForearmModel<double>::complete(), t0, &F0);
  newton_euler(m1, mo1, ForearmModel<double>::complete(), t1, &F1);
  EXPECT_LT((t0 - t1).norm(), 1e-12);
  EXPECT_GT((F0.rod_difference - F1.rod_difference).norm(), 1e-3);
}

TEST(DeltaDynamics, MultipliersCloseThePlatformEquation) {
  const DeltaModel<double> m;
  DeltaSampler sampler(m, 17);
  const auto s = sampler.state();
  DeltaMotion<double> mo;
  ASSERT_EQ(motion_from_platform(m, s.p, s.pd, s.pdd, mo), Status::Ok);
  Vec3<double> tau, lambda;
  lagrange(m, mo, ForearmModel<double>::model_B(), tau, &lambda);
  // Model B: platform carries mP + 3 m2/2 and the multipliers' forces 2 lambda_i n_i.
  const auto& q = m.params();
  Vec3<double> lhs = (q.mP + 1.5 * q.m2) * (s.pdd - m.gravity());
  Vec3<double> rhs = Vec3<double>::Zero();
  for (int i = 0; i < 3; ++i) rhs += 2 * lambda(i) * mo.pose.legs[i].rod;
  EXPECT_LT((lhs - rhs).norm(), 1e-10 * lhs.norm());
}

TEST(DeltaDynamics, InvalidForearmModelIsRejected) {
  const DeltaModel<double> m;
  Vec3<double> tau(1, 1, 1);
  auto o = options(ForearmModel<double>::simplified(1.5));
  EXPECT_EQ(inverse_dynamics(m, Vec3<double>(0, 0, -0.9), Vec3<double>::Zero(), Vec3<double>::Zero(), tau, o),
            Status::InvalidParameters);
  EXPECT_EQ(tau, Vec3<double>::Zero());
}

// Float instantiations agree with double to a documented tolerance (docs/delta.md).
TEST(DeltaDynamics, FloatAgreesWithDouble) {
  const DeltaModel<double> md;
  const DeltaModel<float> mf = md.cast<float>();
  DeltaSampler sampler(md, 18, 0.1);
  double worst_tau = 0, worst_theta = 0;
  for (int k = 0; k < 2000; ++k) {
    const auto s = sampler.state();
    for (int method = 0; method < 3; ++method) {
      Vec3<double> td;
      Vec3<float> tf;
      DynamicsOptions<double> od;
      od.method = static_cast<Method>(method);
      DynamicsOptions<float> of;
      of.method = od.method;
      ASSERT_EQ(inverse_dynamics(md, s.p, s.pd, s.pdd, td, od), Status::Ok);
      ASSERT_EQ(inverse_dynamics(mf, Vec3<float>(s.p.cast<float>()), Vec3<float>(s.pd.cast<float>()),
                                 Vec3<float>(s.pdd.cast<float>()), tf, of),
                Status::Ok);
      worst_tau = std::max(worst_tau, (tf.cast<double>() - td).cwiseAbs().maxCoeff() / td.cwiseAbs().maxCoeff());
    }
    Vec3<double> thd;
    Vec3<float> thf;
    inverse_kinematics(md, s.p, thd);
    inverse_kinematics(mf, Vec3<float>(s.p.cast<float>()), thf);
    worst_theta = std::max(worst_theta, (thf.cast<double>() - thd).cwiseAbs().maxCoeff());
  }
  std::printf("[float] worst relative torque error %.2e, worst joint-angle error %.2e rad\n", worst_tau, worst_theta);
  EXPECT_LT(worst_tau, 2e-3);
  EXPECT_LT(worst_theta, 2e-5);
}

// How far the simplified models are from the complete one along a fast pick-and-place
// move (the figure docs/delta.md reports; Brinker et al. report up to about 10 %).
TEST(DeltaDynamics, SimplifiedModelErrorAlongGateMove) {
  const DeltaModel<double> m;
  const double T = 0.5;
  auto gate = [&](double t, Vec3<double>& p, Vec3<double>& pd, Vec3<double>& pdd) {
    // Quintic 0.305 m across in x and a 0.025 m lift / drop, over T seconds.
    const double u = t / T, s = 10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5);
    const double sd = (30 * u * u - 60 * u * u * u + 30 * u * u * u * u) / T;
    const double sdd = (60 * u - 180 * u * u + 120 * u * u * u) / (T * T);
    const double zc = std::sin(M_PI * u), zcd = M_PI / T * std::cos(M_PI * u), zcdd = -M_PI * M_PI / (T * T) * zc;
    p = Vec3<double>(-0.1525 + 0.305 * s, 0.0, -0.9 + 0.025 * zc);
    pd = Vec3<double>(0.305 * sd, 0, 0.025 * zcd);
    pdd = Vec3<double>(0.305 * sdd, 0, 0.025 * zcdd);
  };
  double peak = 0, errA = 0, errB = 0;
  for (int k = 0; k <= 200; ++k) {
    Vec3<double> p, pd, pdd, tc, ta, tb;
    gate(T * k / 200, p, pd, pdd);
    ASSERT_EQ(inverse_dynamics(m, p, pd, pdd, tc), Status::Ok);
    ASSERT_EQ(inverse_dynamics(m, p, pd, pdd, ta, options(ForearmModel<double>::model_A())), Status::Ok);
    ASSERT_EQ(inverse_dynamics(m, p, pd, pdd, tb, options(ForearmModel<double>::model_B())), Status::Ok);
    peak = std::max(peak, tc.cwiseAbs().maxCoeff());
    errA = std::max(errA, (ta - tc).cwiseAbs().maxCoeff());
    errB = std::max(errB, (tb - tc).cwiseAbs().maxCoeff());
  }
  std::printf("[simplified] gate move: peak |tau| %.3f N m; max |A - complete| %.3f (%.1f %%), max |B - complete| %.3f (%.1f %%)\n",
              peak, errA, 100 * errA / peak, errB, 100 * errB / peak);
  EXPECT_GT(errA, 0.0);
  EXPECT_LT(errA / peak, 0.2);
  EXPECT_LT(errB / peak, 0.2);
}
