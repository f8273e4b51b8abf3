// Zero heap allocations in every Delta kernel, for double and float.
#include <gtest/gtest.h>

#include <pardyn/delta.hpp>

#include "common/alloc_counter.hpp"

using namespace pardyn;
using namespace pardyn::delta;

template <class S>
class DeltaAllocations : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(DeltaAllocations, Scalars);

TYPED_TEST(DeltaAllocations, NoKernelTouchesTheHeap) {
  using S = TypeParam;
  if (!pardyn_test::alloc_counting_available()) GTEST_SKIP() << "malloc belongs to the sanitizer in this build";
  DeltaModel<S> m;
  const Vec3<S> p(S(0.05), S(-0.1), S(-0.85)), pd(S(0.3), S(-0.2), S(0.5)), pdd(S(2), S(3), S(-4));
  Vec3<S> th, thd, out;
  Mat3<S> M;
  DeltaMotion<S> mo;
  InternalForces<S> F;
  volatile S sink = S(0);
  pardyn_test::AllocationCounter counter;
  for (int method = 0; method < 3; ++method) {
    DynamicsOptions<S> o;
    o.method = static_cast<Method>(method);
    for (const auto& f : {ForearmModel<S>::complete(), ForearmModel<S>::model_A(), ForearmModel<S>::simplified(S(0.4))}) {
      o.forearm = f;
      EXPECT_EQ(inverse_dynamics(m, p, pd, pdd, out, o), Status::Ok);
      sink = sink + out(0);
      EXPECT_EQ(inverse_kinematics(m, p, th), Status::Ok);
      EXPECT_EQ(motion_from_platform(m, p, pd, pdd, mo), Status::Ok);
      thd = mo.thetad;
      EXPECT_EQ(inverse_dynamics_joint(m, th, thd, mo.thetadd, out, o), Status::Ok);
      EXPECT_EQ(mass_matrix(m, th, M, o), Status::Ok);
      EXPECT_EQ(bias(m, th, thd, out, o), Status::Ok);
      EXPECT_EQ(gravity_torques(m, th, out, o), Status::Ok);
      EXPECT_EQ(forward_dynamics(m, th, thd, out, out, o), Status::Ok);
      sink = sink + out(1) + M(0, 0);
    }
  }
  EXPECT_EQ(forward_kinematics(m, th, out), Status::Ok);
  EXPECT_EQ(jacobian(m, p, M), Status::Ok);
  EXPECT_EQ(motion_from_joints(m, th, thd, out, mo), Status::Ok);
  newton_euler(m, mo, ForearmModel<S>::complete(), out, &F);
  lagrange(m, mo, ForearmModel<S>::complete(), out, &th);
  // Failure paths allocate nothing either.
  EXPECT_EQ(inverse_dynamics(m, Vec3<S>(S(0), S(0), S(-5)), pd, pdd, out), Status::Unreachable);
  EXPECT_EQ(counter.count(), 0u);
  (void)sink;
}

TEST(AllocationCounter, SeesEigenAndNew) {
  if (!pardyn_test::alloc_counting_available()) GTEST_SKIP();
  pardyn_test::AllocationCounter counter;
  Eigen::MatrixXd big(40, 40);
  big.setOnes();
  volatile double sum = big.sum();
  int* volatile boxed = new int(3);
  sum = sum + *boxed;
  delete boxed;
  EXPECT_GE(counter.count(), 2u);
}
