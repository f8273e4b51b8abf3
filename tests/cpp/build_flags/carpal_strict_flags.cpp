// Every Carpal Wrist kernel instantiated in float and double under the firmware flags
// (-fno-exceptions -fno-rtti, strict warnings), as C++17 and C++20; exits non-zero if the
// two formulations disagree at one state.
#include <pardyn/carpal.hpp>

namespace {

template <class S>
int run() {
  using namespace pardyn;
  using namespace pardyn::carpal;
  CarpalParams<S> p;
  p.base_leg = slender_leg(S(0.05), p.l);
  p.distal_leg = slender_leg(S(0.04), p.l);
  p.node_mass = S(0.01);
  CarpalModel<S> m;
  if (!ok(CarpalModel<S>::create(p, m))) return 1;
  const Vec3<S> x(S(0.4), S(0.9), S(0.04)), xd(S(0.3), S(-0.2), S(0.01)), xdd(S(2), S(3), S(-0.1));
  CarpalMotion<S> mo;
  if (!ok(motion_from_tool(m, x, xd, xdd, mo))) return 2;
  Vec3<S> a, b, h, g, qdd, sd, sdd, th;
  Mat3<S> M, J;
  DynamicsOptions<S> o;
  int bad = 0;
  bad += !ok(inverse_dynamics(m, x, xd, xdd, a, o));
  o.method = Method::Lagrange;
  bad += !ok(inverse_dynamics_joint(m, mo.pose.theta, mo.thetad, mo.thetadd, b, o));
  bad += !ok(mass_matrix(m, mo.pose.theta, M));
  bad += !ok(bias(m, mo.pose.theta, mo.thetad, h));
  bad += !ok(gravity_torques(m, mo.pose.theta, g));
  bad += !ok(forward_dynamics(m, mo.pose.theta, mo.thetad, a, qdd));
  bad += !ok(jacobian(m, mo.pose.theta, J));
  bad += !ok(inverse_kinematics(m, x, th));
  CarpalPose<S> pose;
  bad += !ok(forward_kinematics(m, th, pose));
  bad += !ok(factorize(m, pose));
  normal_velocity(pose, mo.thetad, sd);
  normal_acceleration(pose, m.params().l, sd, mo.thetad, mo.thetadd, sdd);
  const Energy<S> E = energy<S>(m, mo.pose.theta, mo.thetad);
  const Eigen::Matrix<S, 6, 6> L = locked_plate_jacobian(m, pose);
  if (!(L.norm() > S(0)) || !(constraint_measure(pose, m.params().l) > S(0))) return 4;
  const S tol = sizeof(S) == 4 ? S(1e-3) : S(1e-10);
  if ((a - b).norm() > tol * (S(1) + a.norm()) || !(E.kinetic >= S(0)) || !(singularity_measure(pose) > S(0))) return 3;
  return bad;
}

}  // namespace

int main() { return run<double>() + run<float>(); }
