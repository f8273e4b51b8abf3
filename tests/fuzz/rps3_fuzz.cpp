// libFuzzer harness for the 3-RPS (docs/robustness.md, "Fuzzing"): inverse kinematics,
// factorization, Newton forward kinematics, motions, both actuation schemes, both
// dynamics methods and the joint-space kernels. Asserts the contract (finite when Ok,
// zero otherwise), the leg-plane closure u_i . A3_i = 0 when IK is Ok and q(FK(q)) = q
// when FK is Ok.
#include <algorithm>
#include <limits>

#include "fuzz_common.hpp"
#include "pardyn/rps3.hpp"

namespace {

using namespace pardyn;
using namespace pardyn::rps3;
using pardyn_fuzz::check_outputs;
using pardyn_fuzz::Reader;

template <class S>
double tolerance() { return sizeof(S) == 4 ? 2e-3 : 1e-8; }

template <class S>
void run(Reader& in, std::uint8_t flags) {
  const bool raw = flags & 2;
  RPS3Model<S> m;
  if (flags & 4) {
    RPS3Params<S> q = staicu_example<S>();
    q.l0 = in.value<S>(raw, -0.1, 2.0);
    q.r = in.value<S>(raw, -0.1, 1.0);
    q.h = in.value<S>(raw, -0.1, 2.0);
    q.lambda0 = in.value<S>(raw, -0.1, 1.0);
    q.mp = in.value<S>(raw, -1, 10);
    if (!ok(RPS3Model<S>::create(q, m))) return;
  }
  const std::uint8_t kind = in.byte();
  const Actuation a = (kind & 1) ? Actuation::Prismatic : Actuation::Revolute;
  DynamicsOptions<S> opt;
  opt.method = (kind & 2) ? Method::Lagrange : Method::VirtualWork;
  if (kind & 4) {
    opt.tol.min_actuation = in.value<S>(raw, -1e-3, 1e-2);
    opt.tol.min_constraint = in.value<S>(raw, -1e-3, 1e-2);
  }
  if (kind & 16) {
    // The FK caps are the caller's: any value, negative ones included, but bounded here
    // (-4 ... 27 steps, -4 ... 11 halvings) so that one input costs at most a few Newton runs.
    const std::uint8_t caps = in.byte();
    opt.fk.max_iterations = int(caps & 31) - 4;
    opt.fk.max_halvings = int(caps >> 5) * 2 - 4;
    opt.fk.tolerance = in.value<S>(raw, -1e-12, 1e-4);
  }
  // Any bit pattern reaches every input (no cap: 1e300, inf, NaN and denormals included).
  const Vec3<S> x = in.vec<S, 3>(raw, -0.5, 2.5);
  const Vec3<S> xd = in.vec<S, 3>(raw, -5, 5), xdd = in.vec<S, 3>(raw, -50, 50);
  const Vec3<S> q = in.vec<S, 3>(raw, -1.0, 1.0);
  const Vec3<S> qd = in.vec<S, 3>(raw, -5, 5), qdd = in.vec<S, 3>(raw, -50, 50);
  const Vec3<S> seed = (kind & 8) ? in.vec<S, 3>(raw, -0.5, 2.5) : Vec3<S>(m.params().h, S(0), S(0));

  RPS3Pose<S> pose;
  Status st = inverse_kinematics(m, x, pose, opt.tol);
  check_outputs(ok(st), pose.p, "ik p");
  check_outputs(ok(st), pose.lambda, "ik lambda");
  check_outputs(ok(st), pose.phi, "ik phi");
  if (ok(st)) {
    // In units of the robot's size (scale-free: |p| in metres overflows above ~1e154 m).
    const double size = std::max({double(m.params().l0), double(m.params().r),
                                  pose.p.template cast<double>().template lpNorm<Eigen::Infinity>()});
    for (int i = 0; i < 3; ++i) {
      const double res = std::abs(m.u(i).template cast<double>().dot(pose.legs[i].joint.template cast<double>() / size));
      // A robot whose size is subnormal in S has joint positions spaced denorm_min apart: that
      // spacing relative to its size is the best any kernel can return (campaign of
      // 2026-12-17, float l0 = 1.4e-44 m, r = 1.4e-45 m: 0.037 of the size).
      const double representable = 4 * double(std::numeric_limits<S>::denorm_min()) / size;
      PARDYN_FUZZ_CHECK(res <= 4 * tolerance<S>() + representable, "leg-plane closure");
    }
  }
  RPS3Motion<S> mo;
  st = motion_from_platform(m, x, xd, xdd, mo, opt.tol);
  check_outputs(ok(st), mo.pdd, "motion_from_platform pdd");
  check_outputs(ok(st), mo.lambdadd, "motion_from_platform lambdadd");
  check_outputs(ok(st), mo.phidd, "motion_from_platform phidd");
  Vec3<S> tau, power;
  st = inverse_dynamics(m, a, x, xd, xdd, tau, opt, &power);
  check_outputs(ok(st), tau, "inverse_dynamics");
  check_outputs(ok(st), power, "inverse_dynamics power");

  const Status fk = forward_kinematics(m, a, q, seed, pose, opt.fk, opt.tol);
  check_outputs(ok(fk), pose.x, "forward_kinematics");
  if (ok(fk)) {
    const Vec3<S>& qq = joints(pose, a);
    // In the joints' units (rad; l0 for the prismatic scheme), as the Newton stop is.
    const double unit = a == Actuation::Prismatic ? double(m.params().l0) : 1.0;
    const double err = (qq.template cast<double>() - q.template cast<double>()).cwiseAbs().maxCoeff() / unit;
    PARDYN_FUZZ_CHECK(err <= 10 * double(opt.fk.tolerance) + tolerance<S>() * 1e-2, "q(FK(q)) = q");
  }
  st = motion_from_joints(m, a, q, qd, qdd, seed, mo, opt.fk, opt.tol);
  check_outputs(ok(st), mo.xdd, "motion_from_joints");

  // The joint-space kernels below each configure by the same Newton FK. Seeded from the pose
  // just found, as a controller seeds from the previous cycle, they converge in a step or
  // two: repeating the whole run from the central pose in each of the six calls took most of
  // the harness's time (rps3_fuzz ran 7x slower than delta_fuzz). When FK failed, they
  // start from the harness's seed and fail the same way, within the caps.
  opt.use_seed = true;
  opt.seed = ok(fk) ? Vec3<S>(pose.x) : seed;

  st = inverse_dynamics_joint(m, a, q, qd, qdd, tau, opt);
  check_outputs(ok(st), tau, "inverse_dynamics_joint");
  Mat3<S> M;
  st = mass_matrix(m, a, q, M, opt);
  check_outputs(ok(st), M, "mass_matrix");
  st = bias(m, a, q, qd, tau, opt);
  check_outputs(ok(st), tau, "bias");
  st = gravity_efforts(m, a, q, tau, opt);
  check_outputs(ok(st), tau, "gravity_efforts");
  st = forward_dynamics(m, a, q, qd, qdd, tau, opt);
  check_outputs(ok(st), tau, "forward_dynamics");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  const std::uint8_t flags = in.byte();
  if (flags & 1) run<float>(in, flags); else run<double>(in, flags);
  return 0;
}
