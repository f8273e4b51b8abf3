// Zero heap allocations in every Carpal Wrist kernel, for double and float.
#include <gtest/gtest.h>

#include <pardyn/carpal.hpp>

#include "common/alloc_counter.hpp"

using namespace pardyn;
using namespace pardyn::carpal;

template <class S>
class CarpalAllocations : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CarpalAllocations, Scalars);

TYPED_TEST(CarpalAllocations, NoKernelTouchesTheHeap) {
  using S = TypeParam;
  if (!pardyn_test::alloc_counting_available()) GTEST_SKIP() << "malloc belongs to the sanitizer in this build";
  CarpalParams<S> p;
  p.base_leg = slender_leg(S(0.05), p.l);
  p.distal_leg = slender_leg(S(0.04), p.l);
  p.node_mass = S(0.01);
  CarpalModel<S> m;
  ASSERT_EQ(CarpalModel<S>::create(p, m), Status::Ok);
  const Vec3<S> x(S(0.4), S(0.9), S(0.04)), xd(S(0.3), S(-0.2), S(0.01)), xdd(S(2), S(3), S(-0.1));
  Vec3<S> th, out, sd, sdd;
  Mat3<S> M;
  CarpalPose<S> pose;
  CarpalMotion<S> mo;
  volatile S sink = S(0);
  pardyn_test::AllocationCounter counter;
  for (const Method method : {Method::VirtualWork, Method::Lagrange}) {
    DynamicsOptions<S> o;
    o.method = method;
    EXPECT_EQ(inverse_dynamics(m, x, xd, xdd, out, o), Status::Ok);
    sink = sink + out(0);
    EXPECT_EQ(motion_from_tool(m, x, xd, xdd, mo), Status::Ok);
    th = mo.pose.theta;
    EXPECT_EQ(inverse_dynamics_joint(m, th, mo.thetad, mo.thetadd, out, o), Status::Ok);
    EXPECT_EQ(mass_matrix(m, th, M, o), Status::Ok);
    EXPECT_EQ(bias(m, th, mo.thetad, out, o), Status::Ok);
    EXPECT_EQ(gravity_torques(m, th, out, o), Status::Ok);
    Vec3<S> qdd;
    EXPECT_EQ(forward_dynamics(m, th, mo.thetad, out, qdd, o), Status::Ok);
    sink = sink + out(1) + M(0, 0) + qdd(2);
  }
  EXPECT_EQ(inverse_kinematics(m, x, pose), Status::Ok);
  EXPECT_EQ(forward_kinematics(m, th, pose), Status::Ok);
  EXPECT_EQ(factorize(m, pose), Status::Ok);
  EXPECT_EQ(jacobian(m, th, M), Status::Ok);
  normal_velocity(pose, mo.thetad, sd);
  joint_velocity(pose, m.params().l, sd, out);
  normal_acceleration(pose, m.params().l, sd, mo.thetad, mo.thetadd, sdd);
  joint_acceleration(pose, m.params().l, sd, sdd, mo.thetad, out);
  EXPECT_EQ(tool_rates_from_normal(pose, sd, sdd, out, th), Status::Ok);
  // Inputs copied out of mo: motion_from_joints resets its output first, so passing mo's own
  // members would alias them (and ask for theta = 0, the folded, singular configuration).
  const CarpalMotion<S> prev = mo;
  EXPECT_EQ(motion_from_joints(m, prev.pose.theta, prev.thetad, prev.thetadd, mo), Status::Ok);
  const Energy<S> E = energy<S>(m, mo.pose.theta, mo.thetad);
  sink = sink + E.kinetic + sd(0) + sdd(1) + singularity_measure(pose);
  sink = sink + locked_plate_jacobian(m, pose)(5, 5) + plane_concurrency(pose, m.params().l).det;
  // Failure paths allocate nothing either.
  EXPECT_EQ(inverse_dynamics(m, Vec3<S>(S(0), S(0), S(0.09)), xd, xdd, out), Status::Unreachable);
  EXPECT_EQ(counter.count(), 0u);
  (void)sink;
}
