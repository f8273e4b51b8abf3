// The core building blocks (linear_solve.hpp, closed_chain.hpp, joint_space.hpp) against
// bad and edge inputs (docs/robustness.md, "Core").
#include <Eigen/Cholesky>
#include <limits>
#include <random>

#include "pardyn/core/closed_chain.hpp"
#include "pardyn/core/linear_solve.hpp"
#include "robustness/robustness_helpers.hpp"

namespace {

using namespace pardyn;
using pardyn_test::all_finite;
using pardyn_test::all_zero;
using M3 = Mat3<double>;
using V3 = Vec3<double>;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

M3 well_conditioned() {
  M3 A;
  A << 2, 0.3, -0.1, 0.2, 1.5, 0.4, -0.3, 0.1, 1.8;
  return A;
}

// inverse3: exact and near-singular matrices are refused, NaN/inf anywhere is refused,
// huge and tiny scales are handled scale-free (the measure ignores column scaling, and
// entries whose cubes overflow or underflow are rescaled).
TEST(CoreEdge, Inverse3RefusesSingularNonFiniteAndOverflow) {
  M3 inv;
  double measure;
  M3 S = well_conditioned();
  S.col(2) = S.col(0) * 3;  // rank 2
  EXPECT_EQ(detail::inverse3(S, 1e-6, inv, measure), Status::Singular);
  EXPECT_TRUE(all_zero(inv));
  EXPECT_EQ(detail::inverse3(M3(M3::Zero()), 1e-6, inv, measure), Status::Singular);
  for (int k = 0; k < 9; ++k) {
    for (double bad : {kNaN, kInf, -kInf}) {
      M3 A = well_conditioned();
      A(k / 3, k % 3) = bad;
      EXPECT_EQ(detail::inverse3(A, 1e-6, inv, measure), Status::Singular) << k;
      EXPECT_TRUE(all_zero(inv));
    }
  }
  // Column scaling does not change the measure; entries near overflow are refused.
  for (double s : {1e-100, 1e-30, 1e30, 1e100}) {
    M3 A = well_conditioned();
    A.col(1) *= s;
    ASSERT_EQ(detail::inverse3(A, 1e-6, inv, measure), Status::Ok) << s;
    EXPECT_TRUE((A * inv - M3::Identity()).cwiseAbs().maxCoeff() < 1e-12) << s;
  }
  // Entries whose determinant and column norms leave the range (det ~ 1e360, 1e-930) while
  // the inverse exists: formed from the columns scaled to a largest entry of 1 (issue 17),
  // the measure unchanged.
  double ref_measure;
  ASSERT_EQ(detail::inverse3(well_conditioned(), 1e-6, inv, ref_measure), Status::Ok);
  for (double s : {1e120, 1e-120, 1e300, 1e-300}) {
    const M3 H = well_conditioned() * s;
    ASSERT_EQ(detail::inverse3(H, 1e-6, inv, measure), Status::Ok) << s;
    EXPECT_LT((H * inv - M3::Identity()).cwiseAbs().maxCoeff(), 1e-12) << s;
    EXPECT_NEAR(measure, ref_measure, 1e-14) << s;
  }
  // An inverse beyond the range is still refused, and so is a rank-2 matrix of huge entries.
  const M3 T = well_conditioned() * 1e-310;  // inverse ~ 1e310
  EXPECT_EQ(detail::inverse3(T, 1e-6, inv, measure), Status::Singular);
  EXPECT_TRUE(all_zero(inv));
  M3 R = S * 1e200;
  EXPECT_EQ(detail::inverse3(R, 1e-6, inv, measure), Status::Singular);
  EXPECT_TRUE(all_zero(inv));
  // Float: a matrix of lengths ~1e13 m (det ~ 1e39 overflows float) and ~1e-15 m (det
  // underflows to zero).
  for (float s : {1e13f, 1e19f, 1e35f, 1e-15f, 1e-30f}) {
    const Mat3<float> F = well_conditioned().cast<float>() * s;
    Mat3<float> finv;
    float fmeasure;
    ASSERT_EQ(detail::inverse3(F, 1e-6f, finv, fmeasure), Status::Ok) << s;
    EXPECT_LT((F * finv - Mat3<float>::Identity()).cwiseAbs().maxCoeff(), 1e-5f) << s;
    EXPECT_NEAR(fmeasure, float(ref_measure), 1e-5f) << s;
    // Columns of different units (the Carpal's G_s: two of lengths, one of ones).
    Mat3<float> G = well_conditioned().cast<float>();
    G.col(0) *= s;
    G.col(1) *= s;
    ASSERT_EQ(detail::inverse3(G, 1e-6f, finv, fmeasure), Status::Ok) << s;
    EXPECT_LT((G * finv - Mat3<float>::Identity()).cwiseAbs().maxCoeff(), 1e-5f) << s;
    EXPECT_NEAR(fmeasure, float(ref_measure), 1e-5f) << s;
  }
  // NaN threshold: refused, not waved through.
  EXPECT_EQ(detail::inverse3(well_conditioned(), kNaN, inv, measure), Status::Singular);
}

// lu_solve: a NaN or overflowing right-hand side must not come back as Ok.
TEST(CoreEdge, LuSolveRefusesNonFiniteRightHandSideAndOverflow) {
  using M6 = Eigen::Matrix<double, 6, 6>;
  using V6 = Eigen::Matrix<double, 6, 1>;
  M6 A = M6::Identity() * 2;
  A(0, 5) = 0.5;
  A(4, 1) = -0.3;
  V6 b = V6::Ones(), x;
  ASSERT_EQ((detail::lu_solve<double, 6, 1>(A, b, 1e-9, x)), Status::Ok);
  EXPECT_LT((A * x - b).norm(), 1e-14);
  for (double bad : {kNaN, kInf}) {
    V6 bb = b;
    bb(3) = bad;
    const Status st = detail::lu_solve<double, 6, 1>(A, bb, 1e-9, x);
    EXPECT_NE(st, Status::Ok);
    EXPECT_TRUE(all_zero(x));
    M6 AA = A;
    AA(2, 2) = bad;
    EXPECT_NE((detail::lu_solve<double, 6, 1>(AA, b, 1e-9, x)), Status::Ok);
    EXPECT_TRUE(all_zero(x));
  }
  // Tiny matrix, huge right-hand side: x overflows.
  const M6 tiny = M6::Identity() * 1e-300;
  const V6 big = V6::Constant(1e300);
  EXPECT_NE((detail::lu_solve<double, 6, 1>(tiny, big, 1e-9, x)), Status::Ok);
  EXPECT_TRUE(all_zero(x));
  // Rank-deficient and badly conditioned matrices are refused by the pivot ratio.
  M6 R = A;
  R.row(5) = R.row(4);
  EXPECT_EQ((detail::lu_solve<double, 6, 1>(R, b, 1e-9, x)), Status::Singular);
  EXPECT_TRUE(all_zero(x));
}

// closed_chain.hpp on top of lu_solve: same contract for the velocity / acceleration maps
// and for the efforts (NaN generalized forces must not give Ok).
TEST(CoreEdge, ClosedChainMapsAndEffortsRefuseBadInput) {
  ClosedChainJacobian<double, 3, 3> J;
  J.Phi_u = well_conditioned();
  J.Phi_a = M3::Identity() * 0.5;
  M3 du_da;
  ASSERT_EQ((passive_velocity_map<double, 3, 3>(J, 1e-9, du_da)), Status::Ok);
  EXPECT_LT((J.Phi_u * du_da + J.Phi_a).norm(), 1e-14);
  V3 udd, tau, lambda;
  for (double bad : {kNaN, kInf}) {
    const V3 add(1, bad, 0), gamma(0.1, 0.2, 0.3);
    EXPECT_NE((passive_acceleration<double, 3, 3>(J, add, gamma, 1e-9, udd)), Status::Ok);
    EXPECT_TRUE(all_zero(udd));
    const V3 Eu(1, 2, bad), Ea(1, 1, 1);
    EXPECT_NE((lagrange_efforts<double, 3, 3>(J, Eu, Ea, 1e-9, tau, lambda)), Status::Ok);
    EXPECT_TRUE(all_zero(tau));
    const V3 Eu_ok(1, 2, 3), Ea_bad(bad, 0, 0);
    EXPECT_NE((lagrange_efforts<double, 3, 3>(J, Eu_ok, Ea_bad, 1e-9, tau, lambda)), Status::Ok);
    EXPECT_TRUE(all_zero(tau));
    EXPECT_NE((virtual_work_efforts<double, 3, 3>(du_da, Eu_ok, Ea_bad, tau)), Status::Ok);
    EXPECT_TRUE(all_zero(tau));
  }
  ClosedChainJacobian<double, 3, 3> Js = J;
  Js.Phi_u.row(2) = Js.Phi_u.row(1);
  EXPECT_EQ((passive_velocity_map<double, 3, 3>(Js, 1e-9, du_da)), Status::Singular);
  EXPECT_TRUE(all_zero(du_da));
  // Both formulations agree where they are defined (the physics check of the algebra).
  const V3 Eu(0.3, -1.2, 2.0), Ea(0.5, 0.1, -0.7);
  V3 tau_vw;
  ASSERT_EQ((passive_velocity_map<double, 3, 3>(J, 1e-9, du_da)), Status::Ok);
  ASSERT_EQ((lagrange_efforts<double, 3, 3>(J, Eu, Ea, 1e-9, tau, lambda)), Status::Ok);
  ASSERT_EQ((virtual_work_efforts<double, 3, 3>(du_da, Eu, Ea, tau_vw)), Status::Ok);
  EXPECT_LT((tau - tau_vw).norm(), 1e-13);
}


// SmallCholesky (forward dynamics' solve since session 9) against Eigen's LLT, which it replaced:
// the same solutions on random symmetric positive definite matrices of every conditioning up to
// 1e12, and a refusal (factor zeroed) of indefinite, semidefinite and NaN matrices, where Eigen's
// LLT let the NaN pivot through. (An inf pivot passes both: the callers' finite test on qdd
// refuses it, and M is finite whenever mass_matrix_and_bias returns Ok.)
TEST(CoreEdge, SmallCholeskyMatchesEigenAndRefusesWhatIsNotPositiveDefinite) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 2000; ++trial) {
    M3 Q = M3::NullaryExpr([&](Eigen::Index, Eigen::Index) { return u(rng); });
    const double cond = std::pow(10.0, 12.0 * (trial % 13) / 12.0);
    const M3 A = Q * V3(1.0, std::sqrt(cond), cond).asDiagonal() * Q.transpose() + 1e-3 * M3::Identity();
    const V3 b(u(rng), u(rng), u(rng));
    const Eigen::LLT<M3> ref(A);
    const detail::SmallCholesky<double, 3> ch(A);
    ASSERT_EQ(ref.info(), Eigen::Success);
    ASSERT_TRUE(ch.positive_definite()) << trial;
    const V3 x = ch.solve(b), xr = ref.solve(b);
    EXPECT_LE((A * x - b).norm(), 1e-15 * A.norm() * x.norm() * 64) << trial;
    EXPECT_LE((x - xr).norm(), 1e-15 * cond * 1e3 * xr.norm()) << trial;
    // The matrix right-hand side, column by column.
    const Eigen::Matrix<double, 3, 2> B = Eigen::Matrix<double, 3, 2>::NullaryExpr([&](Eigen::Index, Eigen::Index) { return u(rng); });
    const Eigen::Matrix<double, 3, 2> X = ch.solve(B);
    EXPECT_LE((A * X - B).norm(), 1e-15 * A.norm() * X.norm() * 64) << trial;
  }
  M3 indefinite = well_conditioned() + well_conditioned().transpose();
  indefinite(2, 2) = -1;
  M3 semidefinite = M3::Zero();
  semidefinite.diagonal() << 1, 0, 1;
  M3 with_nan = M3::Identity();
  with_nan(1, 0) = with_nan(0, 1) = kNaN;
  for (const M3& A : {indefinite, semidefinite, with_nan}) {
    detail::SmallCholesky<double, 3> ch;
    EXPECT_FALSE(ch.compute(A)) << A;
    EXPECT_FALSE(ch.positive_definite());
    EXPECT_TRUE(all_zero(ch.solve(V3(1, 2, 3)))) << A;
  }
  // Float, the firmware's scalar.
  const Eigen::Matrix3f Af = (well_conditioned() * well_conditioned().transpose()).cast<float>();
  const detail::SmallCholesky<float, 3> chf(Af);
  ASSERT_TRUE(chf.positive_definite());
  const Eigen::Vector3f xf = chf.solve(Eigen::Vector3f(1, -2, 0.5f));
  EXPECT_LE((Af * xf - Eigen::Vector3f(1, -2, 0.5f)).norm(), 1e-5f);
}

}  // namespace
