// The Delta's regressor: tau = Y pi against every formulation and forearm model, from platform
// and joint states; each column against derivatives of the torques in the model's parameters
// and, leg by leg, against the rate of the energy it stands for; model <-> parameters; the
// base-parameter counts; statuses; float.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <pardyn/core/payload_estimator.hpp>
#include <pardyn/delta/regressor.hpp>

#include "delta/delta_fixtures.hpp"
#include "identify/identify_checks.hpp"

using namespace pardyn;
using namespace pardyn::delta;
using pardyn_test::DeltaSampler;
using PV = ParameterVector<double>;
using RY = Regressor<double>;

namespace {

const ForearmModel<double> kForearms[] = {ForearmModel<double>::complete(), ForearmModel<double>::model_A(),
                                          ForearmModel<double>::model_B(), ForearmModel<double>::simplified(0.3)};
const char* const kForearmNames[] = {"complete", "A", "B", "nu1=0.3"};

// Random physical inertia (offset or counterweighted arm, rotor, elbow mass) on the default geometry.
DeltaModel<double> random_model(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  DeltaParams<double> p;
  p.m1 = 0.2 + u(rng);
  p.c1 = -0.05 + 0.3 * u(rng);
  p.I1 = 0.01 * u(rng);
  p.Im = 0.005 * u(rng);
  p.mE = 0.2 * u(rng);
  p.m2 = 0.1 + 0.5 * u(rng);
  p.mP = 0.5 + 3 * u(rng);
  p.rP = Vec3<double>(0.01, -0.02, 0.03);
  DeltaModel<double> m;
  EXPECT_EQ(DeltaModel<double>::create(p, m), Status::Ok);
  return m;
}

DynamicsOptions<double> options(const ForearmModel<double>& f, Method method = Method::Lagrange) {
  DynamicsOptions<double> o;
  o.forearm = f;
  o.method = method;
  return o;
}

}  // namespace

TEST(DeltaRegressor, ParameterNamesAndUnits) {
  EXPECT_EQ(kParams, 25);
  EXPECT_STREQ(parameter_name(0), "J1_0");
  EXPECT_STREQ(parameter_name(kPlatformBegin), "mP");
  EXPECT_STREQ(parameter_name(kFrictionBegin + 4), "fc_1");
  EXPECT_STREQ(parameter_name(kParams - 1), "f0_2");
  EXPECT_EQ(parameter_name(kParams), nullptr);
  EXPECT_EQ(parameter_name(-1), nullptr);
  EXPECT_STREQ(parameter_unit(leg_param(2, LegParam::m1c1)), "kg m");
  EXPECT_STREQ(parameter_unit(kFrictionBegin), "N m s/rad");
  for (int i = 0; i < kParams; ++i) EXPECT_NE(parameter_unit(i), nullptr);
}

// Y pi = inverse_dynamics for Lagrange, virtual work and Newton-Euler, each forearm model,
// random models, from platform and joint states: thousands of states per combination.
TEST(DeltaRegressor, YTimesPiIsEveryFormulationsTorque) {
  std::mt19937 rng(7);
  const int n = pardyn_test::sample_count(1000);
  int checked = 0;
  for (int model_k = 0; model_k < 3; ++model_k) {
    const DeltaModel<double> m = model_k == 0 ? DeltaModel<double>() : random_model(rng);
    PV pi;
    parameters(m, pi);
    DeltaSampler sampler(m, 100 + model_k);
    for (int f = 0; f < 4; ++f) {
      double worst = 0, worst_joint = 0;
      for (int k = 0; k < n; ++k) {
        const auto s = sampler.state(1.5, 15.0);
        RY Y, Yj;
        ASSERT_EQ(regressor(m, s.p, s.pd, s.pdd, Y, options(kForearms[f])), Status::Ok);
        DeltaMotion<double> mo;
        ASSERT_EQ(motion_from_platform(m, s.p, s.pd, s.pdd, mo), Status::Ok);
        for (int method = 0; method < 3; ++method) {
          const auto o = options(kForearms[f], static_cast<Method>(method));
          Vec3<double> tau, tau_j;
          ASSERT_EQ(inverse_dynamics(m, s.p, s.pd, s.pdd, tau, o), Status::Ok);
          worst = std::max(worst, pardyn_test::regressor_error(tau, Y, pi));
          ASSERT_EQ(regressor_joint(m, mo.pose.theta, mo.thetad, mo.thetadd, Yj, o), Status::Ok);
          ASSERT_EQ(inverse_dynamics_joint(m, mo.pose.theta, mo.thetad, mo.thetadd, tau_j, o), Status::Ok);
          worst_joint = std::max(worst_joint, pardyn_test::regressor_error(tau_j, Yj, pi));
          checked += 2;
        }
      }
      EXPECT_LT(worst, 1e-12) << "model " << model_k << " forearm " << kForearmNames[f];
      EXPECT_LT(worst_joint, 1e-12) << "model " << model_k << " forearm " << kForearmNames[f];
      std::printf("  model %d forearm %-8s: platform %.2e, joint %.2e\n", model_k, kForearmNames[f], worst, worst_joint);
    }
  }
  std::printf("  %d torque vectors checked\n", checked);
}

// The regressor from the joint state equals the one from the platform state it comes from.
TEST(DeltaRegressor, JointStateRegressorMatchesPlatformState) {
  const DeltaModel<double> m;
  DeltaSampler sampler(m, 3);
  double worst = 0;
  for (int k = 0; k < pardyn_test::sample_count(2000); ++k) {
    const auto s = sampler.state();
    DeltaMotion<double> mo;
    ASSERT_EQ(motion_from_platform(m, s.p, s.pd, s.pdd, mo), Status::Ok);
    RY Y, Yj;
    ASSERT_EQ(regressor(m, s.p, s.pd, s.pdd, Y), Status::Ok);
    ASSERT_EQ(regressor_joint(m, mo.pose.theta, mo.thetad, mo.thetadd, Yj), Status::Ok);
    worst = std::max(worst, (Y - Yj).cwiseAbs().maxCoeff() / (Y.cwiseAbs().maxCoeff()));
  }
  EXPECT_LT(worst, 1e-9);
  std::printf("  max |Y_joint - Y_platform| / max |Y|: %.2e\n", worst);
}

// Summed over the legs, each column is the derivative of the torques in the (symmetric)
// model's parameter: central differences of inverse_dynamics in I1, Im, mE, m2, mP (the
// torques are linear in them) and in m1 and c1 (quadratic), through the chain rule.
TEST(DeltaRegressor, ColumnsAreDerivativesOfTheTorquesInTheParameters) {
  std::mt19937 rng(21);
  const DeltaModel<double> m = random_model(rng);
  const DeltaParams<double> base = m.params();
  DeltaSampler sampler(m, 5);
  auto torque = [&](const DeltaParams<double>& p, const pardyn_test::DeltaState& s, const ForearmModel<double>& f) {
    DeltaModel<double> mm;
    EXPECT_EQ(DeltaModel<double>::create(p, mm), Status::Ok);
    Vec3<double> tau;
    EXPECT_EQ(inverse_dynamics(mm, s.p, s.pd, s.pdd, tau, options(f, Method::VirtualWork)), Status::Ok);
    return tau;
  };
  enum Field { I1, Im, mE, m2, mP, m1, c1 };
  auto field = [](DeltaParams<double>& p, int k) -> double& {
    switch (k) {
      case I1: return p.I1; case Im: return p.Im; case mE: return p.mE; case m2: return p.m2;
      case mP: return p.mP; case m1: return p.m1; default: return p.c1;
    }
  };
  double worst = 0;
  for (int f = 0; f < 4; ++f) {
    for (int k = 0; k < 300; ++k) {
      const auto s = sampler.state();
      RY Y;
      ASSERT_EQ(regressor(m, s.p, s.pd, s.pdd, Y, options(kForearms[f])), Status::Ok);
      auto sum = [&](LegParam kind) {
        Vec3<double> v = Vec3<double>::Zero();
        for (int i = 0; i < 3; ++i) v += Y.col(leg_param(i, kind));
        return v;
      };
      const Vec3<double> expect[7] = {
          sum(LegParam::J1), sum(LegParam::Im), sum(LegParam::mE), sum(LegParam::m2), Y.col(kPlatformBegin),
          base.c1 * base.c1 * sum(LegParam::J1) + base.c1 * sum(LegParam::m1c1),
          2 * base.m1 * base.c1 * sum(LegParam::J1) + base.m1 * sum(LegParam::m1c1)};
      for (int fld = 0; fld < 7; ++fld) {
        DeltaParams<double> hi = base, lo = base;
        const double h = 1e-3 * (std::abs(field(hi, fld)) + 0.01);
        field(hi, fld) += h;
        field(lo, fld) -= h;
        const Vec3<double> fd = (torque(hi, s, kForearms[f]) - torque(lo, s, kForearms[f])) / (2 * h);
        const double scale = torque(base, s, kForearms[f]).cwiseAbs().maxCoeff() / (std::abs(field(hi, fld)) + 0.01) + 1e-3;
        worst = std::max(worst, (fd - expect[fld]).cwiseAbs().maxCoeff() / std::max(scale, expect[fld].cwiseAbs().maxCoeff()));
      }
    }
  }
  EXPECT_LT(worst, 1e-8);
  std::printf("  worst column vs finite difference: %.2e\n", worst);
}

namespace {

// The energy that one standard parameter stands for (unit value), at a joint state: the
// per-leg check the symmetric model's derivatives cannot make.
double column_energy(const DeltaModel<double>& m, const ForearmModel<double>& f, int col, const Vec3<double>& th,
                     const Vec3<double>& thd) {
  DeltaPose<double> pose;
  EXPECT_EQ(forward_kinematics(m, th, pose), Status::Ok);
  EXPECT_EQ(factorize(m, pose), Status::Ok);
  Vec3<double> pd;
  platform_velocity(pose, thd, pd);
  const Vec3<double>& g = m.gravity();
  const double L = m.params().L;
  if (col == kPlatformBegin) return 0.5 * pd.squaredNorm() - g.dot(pose.p);
  const int i = col / kLegParams;
  const LegPose<double>& leg = pose.legs[i];
  const Vec3<double> vE = leg.tangent * thd(i);
  switch (static_cast<LegParam>(col % kLegParams)) {
    case LegParam::J1:
    case LegParam::Im: return 0.5 * thd(i) * thd(i);
    case LegParam::m1c1: return -g.dot(leg.arm) / L;
    case LegParam::mE: return 0.5 * vE.squaredNorm() - g.dot(leg.arm);
    case LegParam::m2:
      return 0.5 * (f.cEE() * vE.squaredNorm() + 2 * f.cEP() * vE.dot(pd) + f.cPP() * pd.squaredNorm()) -
             g.dot((1 - f.s) * leg.arm + f.s * pose.p);
  }
  return 0;
}

}  // namespace

// Leg by leg: the power of column k, Y_k . thetad, is the rate of change of the energy of
// parameter k along theta(t) = theta + thetad t + thetadd t^2 / 2 (central differences in t).
TEST(DeltaRegressor, EachColumnsPowerIsTheRateOfItsEnergy) {
  const DeltaModel<double> m;
  DeltaSampler sampler(m, 9);
  const double h = 1e-3;
  double worst = 0;
  for (int f = 0; f < 4; ++f) {
    for (int k = 0; k < 200; ++k) {
      const Vec3<double> th = sampler.joints(), thd = sampler.vector(2.0), thdd = sampler.vector(20.0);
      RY Y;
      ASSERT_EQ(regressor_joint(m, th, thd, thdd, Y, options(kForearms[f])), Status::Ok);
      for (int col = 0; col < kInertialParams; ++col) {
        auto central = [&](double dt) {
          const double e_hi = column_energy(m, kForearms[f], col, th + thd * dt + thdd * (dt * dt / 2), thd + thdd * dt);
          const double e_lo = column_energy(m, kForearms[f], col, th - thd * dt + thdd * (dt * dt / 2), thd - thdd * dt);
          return (e_hi - e_lo) / (2 * dt);
        };
        const double rate = (4 * central(h / 2) - central(h)) / 3;  // Richardson: O(h^4)
        const double power = Y.col(col).dot(thd);
        const double scale = Y.col(col).cwiseAbs().dot(thd.cwiseAbs()) + 1e-6;
        const double err = std::abs(rate - power) / scale;
        if (err > 1e-6) std::printf("  col %s forearm %d err %.2e rate %.6e power %.6e\n", parameter_name(col), f, err, rate, power);
        worst = std::max(worst, err);
      }
    }
  }
  EXPECT_LT(worst, 1e-6);
  std::printf("  worst |power - dE/dt| / scale over every leg column: %.2e\n", worst);
}

TEST(DeltaRegressor, FrictionColumns) {
  const DeltaModel<double> m;
  DeltaSampler sampler(m, 4);
  const Vec3<double> th = sampler.joints();
  const Vec3<double> thd(0.5, -0.25, 0.0), thdd(1, 2, 3);
  RY Y;
  ASSERT_EQ(regressor_joint(m, th, thd, thdd, Y), Status::Ok);
  for (int j = 0; j < 3; ++j)
    for (int r = 0; r < 3; ++r) {
      EXPECT_EQ(Y(r, kFrictionBegin + 3 * j), r == j ? thd(j) : 0.0);
      EXPECT_EQ(Y(r, kFrictionBegin + 3 * j + 1), r == j ? (thd(j) > 0 ? 1.0 : thd(j) < 0 ? -1.0 : 0.0) : 0.0);
      EXPECT_EQ(Y(r, kFrictionBegin + 3 * j + 2), r == j ? 1.0 : 0.0);
    }
}

TEST(DeltaRegressor, ParametersRoundTripExactly) {
  std::mt19937 rng(33);
  for (int k = 0; k < 50; ++k) {
    const DeltaModel<double> m = k == 0 ? DeltaModel<double>() : random_model(rng);
    PV pi;
    parameters(m, pi);
    DeltaModel<double> out;
    ParameterMask bad = 123;
    ASSERT_EQ(from_parameters(pi, m, out, &bad), Status::Ok);
    EXPECT_EQ(bad, 0u);
    const auto &a = m.params(), &b = out.params();
    EXPECT_EQ(a.m1, b.m1); EXPECT_EQ(a.c1, b.c1); EXPECT_EQ(a.I1, b.I1); EXPECT_EQ(a.Im, b.Im);
    EXPECT_EQ(a.mE, b.mE); EXPECT_EQ(a.m2, b.m2); EXPECT_EQ(a.mP, b.mP); EXPECT_EQ(a.L, b.L);
    EXPECT_EQ(a.rP, b.rP); EXPECT_EQ(a.w, b.w); EXPECT_EQ(a.g0, b.g0);
    PV back;
    parameters(out, back);
    EXPECT_EQ(back, pi);
    // From another base (another m1): other c1 and I1, the same torques.
    DeltaModel<double> other;
    DeltaParams<double> heavier;  // a larger m1 than any random_model's keeps I1 = J1 - (m1c1)^2 / m1 >= 0
    heavier.m1 = 2.0;
    DeltaModel<double> heavier_base;
    ASSERT_EQ(DeltaModel<double>::create(heavier, heavier_base), Status::Ok);
    ASSERT_EQ(from_parameters(pi, heavier_base, other), Status::Ok);
    EXPECT_EQ(other.params().m1, 2.0);
    DeltaSampler sampler(m, 40 + k);
    const auto s = sampler.state();
    Vec3<double> t1, t2;
    ASSERT_EQ(inverse_dynamics(m, s.p, s.pd, s.pdd, t1), Status::Ok);
    ASSERT_EQ(inverse_dynamics(other, s.p, s.pd, s.pdd, t2), Status::Ok);
    EXPECT_LT((t1 - t2).cwiseAbs().maxCoeff(), 1e-12 * t1.cwiseAbs().maxCoeff());
  }
}

// identify_fuzz (seed 1, 6,575 executions): a valid model whose standard parameters overflow
// (products such as m1 c1^2 of finite masses and lengths) gave pi with inf and no status.
// Now NonFiniteInput with pi zeroed, and the payload estimator refuses such a robot.
TEST(DeltaRegressor, ParametersThatOverflowAreRefused) {
  DeltaParams<double> q = DeltaModel<double>().params();
  q.m1 = 1e300;
  q.c1 = 1e10;
  DeltaModel<double> m;
  ASSERT_EQ(DeltaModel<double>::create(q, m), Status::Ok);
  PV pi = PV::Constant(7);
  EXPECT_EQ(parameters(m, pi), Status::NonFiniteInput);
  EXPECT_TRUE(pi.isZero(0));
  PayloadEstimator<IdentificationTraits<double>> pe;
  EXPECT_EQ(PayloadEstimator<IdentificationTraits<double>>::create(m, {}, RlsOptions<double>(), pe), Status::NonFiniteInput);
  EXPECT_EQ(parameters(DeltaModel<double>(), pi), Status::Ok);
  EXPECT_TRUE(pi.allFinite() && pi(kPlatformBegin) > 0);
  // from_parameters ends in the same test (identify_fuzz campaign, seed 3: a float 3-RPS
  // that from_parameters built from a finite vector, whose parameters() overflowed): values
  // that create() accepts but whose parameters overflow map onto no model, out unchanged.
  DeltaModel<double> out;
  const double m1_before = out.params().m1;
  EXPECT_FALSE(pardyn::detail::create_mapped<PV>(q, out));
  EXPECT_EQ(out.params().m1, m1_before);
  EXPECT_TRUE(pardyn::detail::create_mapped<PV>(DeltaModel<double>().params(), out));
}

TEST(DeltaRegressor, ParametersThatDoNotMapAreNamed) {
  const DeltaModel<double> m;
  PV pi;
  parameters(m, pi);
  DeltaModel<double> out;
  ParameterMask bad = 0;
  // Legs that differ.
  PV a = pi;
  a(leg_param(1, LegParam::m2)) *= 1.1;
  EXPECT_EQ(from_parameters(a, m, out, &bad), Status::InvalidParameters);
  EXPECT_EQ(bad, parameter_bit(leg_param(0, LegParam::m2)) | parameter_bit(leg_param(1, LegParam::m2)) |
                     parameter_bit(leg_param(2, LegParam::m2)));
  // ... unless within the tolerance asked for: the mean is taken.
  EXPECT_EQ(from_parameters(a, m, out, &bad, 0.2), Status::Ok);
  EXPECT_NEAR(out.params().m2, pi(4) * 3.1 / 3, 1e-15);
  // Friction: the model carries none.
  PV b = pi;
  b(kFrictionBegin + 4) = 0.2;
  EXPECT_EQ(from_parameters(b, m, out, &bad), Status::InvalidParameters);
  EXPECT_EQ(bad, parameter_bit(kFrictionBegin + 4));
  // Unphysical values: a negative platform mass, an arm inertia below m1 c1^2.
  PV c = pi;
  c(kPlatformBegin) = -1;
  for (int i = 0; i < 3; ++i) c(leg_param(i, LegParam::J1)) = 0;
  EXPECT_EQ(from_parameters(c, m, out, &bad), Status::InvalidParameters);
  EXPECT_EQ(bad, parameter_bit(kPlatformBegin) | parameter_bit(leg_param(0, LegParam::J1)) |
                     parameter_bit(leg_param(1, LegParam::J1)) | parameter_bit(leg_param(2, LegParam::J1)));
  // A first moment without mass.
  DeltaParams<double> p0;
  p0.m1 = 0;
  p0.I1 = 0.01;
  DeltaModel<double> massless;
  ASSERT_EQ(DeltaModel<double>::create(p0, massless), Status::Ok);
  EXPECT_EQ(from_parameters(pi, massless, out, &bad), Status::InvalidParameters);
  EXPECT_TRUE(bad & parameter_bit(leg_param(0, LegParam::m1c1)));
  // NaN.
  PV d = pi;
  d(3) = std::nan("");
  EXPECT_EQ(from_parameters(d, m, out, &bad), Status::NonFiniteInput);
  EXPECT_EQ(bad, parameter_bit(3));
  // `out` is left unchanged on failure.
  EXPECT_EQ(out.params().m2, pi(4) * 3.1 / 3);
}

// Gautier's count: the rank of regressors stacked over random states, per forearm model,
// with and without the friction columns.
TEST(DeltaRegressor, BaseParameterCounts) {
  std::mt19937 rng(5);
  const DeltaModel<double> m = random_model(rng);
  DeltaSampler sampler(m, 77);
  const int expect_inertial[4] = {10, 7, 7, 7};
  for (int f = 0; f < 4; ++f) {
    pardyn_test::StackedRegressor stack(kParams);
    for (int k = 0; k < 300; ++k) {
      const auto s = sampler.state(1.0, 10.0);
      RY Y;
      ASSERT_EQ(regressor(m, s.p, s.pd, s.pdd, Y, options(kForearms[f])), Status::Ok);
      stack.add(Y);
    }
    const int inertial = stack.rank(pardyn_test::StackedRegressor::range(0, kInertialParams));
    std::printf("  singular values (relative) around the count: last kept %.1e, first dropped %.1e\n", stack.last_kept(),
                stack.first_dropped());
    EXPECT_GT(stack.last_kept(), 1e-6);
    EXPECT_LT(stack.first_dropped(), 1e-12);
    const int all = stack.rank(pardyn_test::StackedRegressor::range(0, kParams));
    std::printf("  forearm %-8s: base parameters %d of %d without friction, %d of %d with\n", kForearmNames[f],
                inertial, kInertialParams, all, kParams);
    EXPECT_EQ(inertial, expect_inertial[f]);
    EXPECT_EQ(all, expect_inertial[f] + 9);
  }
}

TEST(DeltaRegressor, FailuresZeroTheRegressor) {
  const DeltaModel<double> m;
  const Vec3<double> p(0.05, -0.1, -0.85), v(0.3, -0.2, 0.5), a(2, 3, -4);
  RY Y;
  auto refused = [&](Status expect, Status got) {
    EXPECT_EQ(got, expect);
    EXPECT_TRUE(Y.isZero(0.0));
    Y.setOnes();
  };
  Y.setOnes();
  refused(Status::Unreachable, regressor(m, Vec3<double>(0, 0, -5), v, a, Y));
  refused(Status::NonFiniteInput, regressor(m, Vec3<double>(0, std::nan(""), -0.8), v, a, Y));
  refused(Status::NonFiniteInput, regressor(m, p, Vec3<double>(0, 0, INFINITY), a, Y));
  DynamicsOptions<double> bad_forearm;
  bad_forearm.forearm.s = 2;
  refused(Status::InvalidParameters, regressor(m, p, v, a, Y, bad_forearm));
  DynamicsOptions<double> tight;
  tight.tol.min_parallel = 0.99;
  refused(Status::Singular, regressor(m, p, v, a, Y, tight));
  // Overflow of finite rates.
  refused(Status::NonFiniteInput, regressor(m, p, Vec3<double>(1e200, 0, 0), a, Y));
  // Joint side.
  Vec3<double> th;
  ASSERT_EQ(inverse_kinematics(m, p, th), Status::Ok);
  refused(Status::NonFiniteInput, regressor_joint(m, Vec3<double>(NAN, 0, 0), v, a, Y));
  refused(Status::NonFiniteInput, regressor_joint(m, th, v, Vec3<double>(0, NAN, 0), Y));
  refused(Status::InvalidParameters, regressor_joint(m, th, v, a, Y, bad_forearm));
  refused(Status::Singular, regressor_joint(m, th, v, a, Y, tight));
  {  // A robot whose arms are longer than its forearms has joint angles that close no platform.
    DeltaParams<double> q;
    q.L = 0.9;
    q.l = 0.35;
    apply_default_inertia(q);
    DeltaModel<double> long_arms;
    ASSERT_EQ(DeltaModel<double>::create(q, long_arms), Status::Ok);
    refused(Status::Unreachable, regressor_joint(long_arms, Vec3<double>(0, 1.5, -1.5), v, a, Y));
  }
  // Statuses agree with the inverse dynamics on states in and out of the workspace.
  DeltaSampler sampler(m, 1);
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.4, 1.4);
  for (int k = 0; k < 2000; ++k) {
    const Vec3<double> q(u(rng), u(rng), u(rng) - 0.6), qd = sampler.vector(1), qdd = sampler.vector(10);
    Vec3<double> tau;
    EXPECT_EQ(regressor(m, q, qd, qdd, Y), inverse_dynamics(m, q, qd, qdd, tau));
    EXPECT_EQ(regressor_joint(m, q, qd, qdd, Y), inverse_dynamics_joint(m, q, qd, qdd, tau));
  }
}

TEST(DeltaRegressor, FloatAgreesWithDouble) {
  const DeltaModel<double> m;
  DeltaModel<float> mf;
  ASSERT_EQ(m.cast(mf), Status::Ok);
  DeltaSampler sampler(m, 8);
  ParameterVector<float> pif;
  parameters(mf, pif);
  double worst = 0, worst_tau = 0;
  for (int k = 0; k < 1000; ++k) {
    const auto s = sampler.state();
    RY Y;
    Regressor<float> Yf;
    ASSERT_EQ(regressor(m, s.p, s.pd, s.pdd, Y), Status::Ok);
    ASSERT_EQ(regressor(mf, s.p.cast<float>(), s.pd.cast<float>(), s.pdd.cast<float>(), Yf), Status::Ok);
    worst = std::max(worst, (Y - Yf.cast<double>()).cwiseAbs().maxCoeff() / Y.cwiseAbs().maxCoeff());
    Vec3<float> tauf;
    ASSERT_EQ(inverse_dynamics(mf, s.p.cast<float>(), s.pd.cast<float>(), s.pdd.cast<float>(), tauf), Status::Ok);
    worst_tau = std::max(worst_tau, pardyn_test::regressor_error<float, kParams>(tauf, Yf, pif));
  }
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT(worst_tau, 1e-5);
  std::printf("  float vs double regressor %.2e; float Y pi vs float torques %.2e\n", worst, worst_tau);
}
