// libFuzzer harness for the exact derivatives (docs/robustness.md, "Fuzzing"; docs/derivatives.md):
// core/derivatives.hpp through each family's traits (Delta, 3-RPS both schemes, Carpal Wrist;
// float and double): d tau / d(q, qd, qdd), d qdd / d(q, qd, tau), dM/dq, the Coriolis matrix,
// the kinetic energy, the family's task-space d tau / d(x, xd, xdd), and sim/transition.hpp's
// A, B of one semi-implicit Euler and one RK4 step. Asserts: no crash or UB, outputs finite when
// Ok and zeroed otherwise, and, scale-free (relative to the magnitudes of the terms),
// dtau/dqdd = M, M dqdd/dtau = I, C qd = h - g, dM/dq_k symmetric, T >= 0, and the Euler step's
// B = dt [dt f_u; f_u] with its next state equal to the step.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fuzz_families.hpp"
#include "pardyn/carpal/derivatives.hpp"
#include "pardyn/delta/derivatives.hpp"
#include "pardyn/rps3/derivatives.hpp"
#include "pardyn/sim/transition.hpp"

namespace {

using namespace pardyn;
using pardyn_fuzz::amax;
using pardyn_fuzz::check_outputs;
using pardyn_fuzz::Reader;
using pardyn_fuzz::tolerance;

template <class S>
using V3 = Vec3<S>;

// The family's task-space d tau / d(x, xd, xdd).
template <class S>
Status task_derivatives(const delta::DeltaModel<S>& m, const V3<S>& x, const V3<S>& xd, const V3<S>& xdd, Mat3<S>& a,
                        Mat3<S>& b, Mat3<S>& c, const delta::DynamicsOptions<S>& opt, int) {
  return delta::inverse_dynamics_derivatives(m, x, xd, xdd, a, b, c, opt);
}
template <class S>
Status task_derivatives(const rps3::RPS3Model<S>& m, const V3<S>& x, const V3<S>& xd, const V3<S>& xdd, Mat3<S>& a,
                        Mat3<S>& b, Mat3<S>& c, const rps3::DynamicsOptions<S>& opt, int family) {
  return rps3::inverse_dynamics_derivatives(m, family == 2 ? rps3::Actuation::Prismatic : rps3::Actuation::Revolute, x,
                                            xd, xdd, a, b, c, opt);
}
template <class S>
Status task_derivatives(const carpal::CarpalModel<S>& m, const V3<S>& x, const V3<S>& xd, const V3<S>& xdd, Mat3<S>& a,
                        Mat3<S>& b, Mat3<S>& c, const carpal::DynamicsOptions<S>& opt, int) {
  return carpal::inverse_dynamics_derivatives(m, x, xd, xdd, a, b, c, opt);
}

template <class S, int F>
void run(Reader& in, std::uint8_t flags) {
  using Fam = pardyn_fuzz::Family<S, F>;
  using Tr = typename Fam::Traits;
  using M3 = Mat3<S>;
  const bool raw = flags & 2;
  typename Fam::Model m;
  typename Fam::Options opt;
  if (!Fam::read(in, raw, flags & 4, m, opt)) return;
  const std::uint8_t what = in.byte();
  const V3<S> q = in.vec<S, 3>(raw, Fam::q_lo, Fam::q_hi), qd = in.vec<S, 3>(raw, -3, 3),
              qdd = in.vec<S, 3>(raw, -30, 30), tau = in.vec<S, 3>(raw, -20, 20);
  const S dt = in.value<S>(raw, -1e-3, 1e-2);
  const double tol = tolerance<S>();

  // d tau / d(q, qd, qdd); the last is M.
  M3 dq, dqd, dqdd;
  Status st = inverse_dynamics_joint_derivatives<Tr>(m, q, qd, qdd, dq, dqd, dqdd, opt);
  check_outputs(ok(st), dq, "dtau/dq");
  check_outputs(ok(st), dqd, "dtau/dqd");
  check_outputs(ok(st), dqdd, "dtau/dqdd");
  M3 M;
  const Status sm = mass_matrix<Tr>(m, q, M, opt);
  check_outputs(ok(sm), M, "mass_matrix");
  // Checks between kernel calls that each solve the forward kinematics (fuzz_families.hpp) to a
  // joint-space tolerance: their poses differ by up to that tolerance through J^-1, amplified
  // near a singularity, where M's conditioning grows with J's (campaign seed 9, session 7: a
  // fuzzed 3-RPS at a fuzzed Newton tolerance of 4.7e-5, |M| |M^-1| ~ 1e3, C qd and h - g 1.7 %
  // apart). The Delta and the Carpal Wrist (closed-form kinematics) add nothing.
  double amplification = 1;
  if (Fam::solve_tolerance(opt) > 0 && ok(sm)) {
    const Eigen::Matrix3d Md = M.template cast<double>();
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(Md);
    amplification = lu.isInvertible() ? std::max(1.0, amax(Md) * amax(Eigen::Matrix3d(lu.inverse()))) : 1e30;
    if (!(amplification < 1e30)) amplification = 1e30;  // finite: a zero scale times it stays 0
  }
  // And what the formulation itself may lose near a singularity the fuzzed tolerances let
  // through (the Carpal Wrist's virtual work near its parallel singularity: session 10, seed 16).
  const double cross = (tol + Fam::solve_tolerance(opt) * amplification) * Fam::route_amplification(m, q, opt);
  if (ok(st) && ok(sm)) {
    const double scale = std::max(amax(M), amax(dqdd));
    PARDYN_FUZZ_CHECK(amax(dqdd - M) <= 10 * cross * scale, "dtau/dqdd = M");
  }

  // d qdd / d(q, qd, tau); M dqdd/dtau = I (relative to |M| |M^-1|: the conditioning).
  M3 fq, fqd, fu;
  V3<S> qdd_f;
  st = forward_dynamics_derivatives<Tr>(m, q, qd, tau, fq, fqd, fu, opt, &qdd_f);
  check_outputs(ok(st), fq, "dqdd/dq");
  check_outputs(ok(st), fqd, "dqdd/dqd");
  check_outputs(ok(st), fu, "dqdd/dtau");
  check_outputs(ok(st), qdd_f, "forward dynamics qdd");
  if (ok(st) && ok(sm)) {
    const Eigen::Matrix3d Md = M.template cast<double>(), X = fu.template cast<double>();
    const double res = (Md * X - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    PARDYN_FUZZ_CHECK(res <= 30 * cross * amax(Md) * amax(X), "M dqdd/dtau = I");
  }

  // C qd = h - g, relative to the terms' magnitudes. C's rounding is that of dM/dq, eps |M| /
  // max(|q|, the joints' natural size) (a float 3-RPS with its legs at 6.5e19 m computes dM/dq to
  // 6e-27 kg/m, where the true value is far smaller): C qd is exact to eps |M| |qd|^2 over that
  // size, whatever |C| came out.
  M3 C;
  st = coriolis_matrix<Tr>(m, q, qd, C, opt);
  check_outputs(ok(st), C, "coriolis_matrix");
  V3<S> h, g;
  const Status sh = bias<Tr>(m, q, qd, h, opt), sg = gravity_torques<Tr>(m, q, g, opt);
  check_outputs(ok(sh), h, "bias");
  check_outputs(ok(sg), g, "gravity_torques");
  if (ok(st) && ok(sh) && ok(sg)) {
    const Eigen::Vector3d Cqd = C.template cast<double>() * qd.template cast<double>();
    const Eigen::Vector3d hg = h.template cast<double>() - g.template cast<double>();
    const double qd_max = amax(qd);
    const double rounding = amax(M) * qd_max * (qd_max / std::max(amax(q), Fam::q_scale(m)));
    const double scale = 3 * amax(C) * qd_max + amax(h) + amax(g) + (std::isnan(rounding) ? 0.0 : rounding);
    // Plus a few subnormal spacings: h - g is formed in S, where velocity terms below them
    // underflow to 0 (campaign session 12, seed 18: a float Carpal Wrist at qd = 1.3e-38 rad/s,
    // C qd = 1.2e-78 in double against h - g = 0).
    const double dmin = 4 * double(std::numeric_limits<S>::denorm_min());
    PARDYN_FUZZ_CHECK((Cqd - hg).cwiseAbs().maxCoeff() <= 100 * cross * scale + dmin, "C qd = h - g");
  }

  if (what & 1) {  // dM/dq_k and the kinetic energy
    M3 dM[3], M2;
    st = mass_matrix_derivatives<Tr>(m, q, dM, opt, &M2);
    for (const M3& d : dM) check_outputs(ok(st), d, "dM/dq");
    check_outputs(ok(st), M2, "mass_matrix_derivatives M");
    if (ok(st))
      for (const M3& d : dM) PARDYN_FUZZ_CHECK(amax(d - d.transpose()) <= 10 * tol * amax(d), "dM/dq symmetric");
    S T;
    st = kinetic_energy<Tr>(m, q, qd, T, opt);
    PARDYN_FUZZ_CHECK(ok(st) ? std::isfinite(double(T)) : T == S(0), "kinetic_energy");
    if (ok(st) && ok(sm)) {
      const double qmax = amax(qd);
      PARDYN_FUZZ_CHECK(double(T) >= -10 * cross * amax(M) * qmax * qmax * 9, "kinetic energy >= 0");
    }
  }

  if (what & 2) {  // task space: the joint state's numbers as (x, xd, xdd)
    M3 a, b, c;
    st = task_derivatives(m, q, qd, qdd, a, b, c, opt, F);
    check_outputs(ok(st), a, "task dtau/dx");
    check_outputs(ok(st), b, "task dtau/dxd");
    check_outputs(ok(st), c, "task dtau/dxdd");
  }

  // Transition Jacobians: an out-of-range integrator value must be refused, not read.
  const int integ = (what >> 2) & 3;
  sim::StateMatrix<Tr> A;
  sim::InputMatrix<Tr> B;
  V3<S> qn, qdn;
  st = sim::transition_jacobians<Tr>(m, q, qd, tau, dt, static_cast<sim::Integrator>(integ), A, B, opt, &qn, &qdn);
  check_outputs(ok(st), A, "transition A");
  check_outputs(ok(st), B, "transition B");
  check_outputs(ok(st), qn, "transition q_next");
  check_outputs(ok(st), qdn, "transition qd_next");
  if (integ > 1) PARDYN_FUZZ_CHECK(!ok(st), "an unknown integrator is refused");
  if (ok(st) && integ == 0) {
    // Semi-implicit Euler: B = [dt^2 f_u; dt f_u], qd' = qd + dt f, q' = q + dt qd', f and f_u
    // those of forward_dynamics_derivatives at the same state (the same computation).
    const Status sf = forward_dynamics_derivatives<Tr>(m, q, qd, tau, fq, fqd, fu, opt, &qdd_f);
    PARDYN_FUZZ_CHECK(ok(sf), "Euler step Ok, its forward dynamics Ok");
    const double d = double(dt);
    const Eigen::Matrix3d Bd = fu.template cast<double>() * d;
    // Plus a few subnormal spacings: a fuzzed dt of 8e-44 s puts B among float's subnormals,
    // spaced 1.4e-45 apart, where no computation keeps 10 tol of relative accuracy.
    const double subnormal = 4 * double(std::numeric_limits<S>::denorm_min());
    PARDYN_FUZZ_CHECK(amax(B.template bottomRows<3>().template cast<double>() - Bd) <= 10 * tol * amax(Bd) + subnormal,
                      "Euler B = dt f_u");
    const Eigen::Vector3d qdn_ref = qd.template cast<double>() + d * qdd_f.template cast<double>();
    PARDYN_FUZZ_CHECK(amax(qdn.template cast<double>() - qdn_ref) <=
                          10 * tol * (amax(qd) + d * amax(qdd_f)) + subnormal,
                      "Euler qd_next");
  }
}

}  // namespace

// flags: bit 0 float, bit 1 raw bit patterns, bit 2 fuzzed model parameters, bits 3-4 family.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  const std::uint8_t flags = in.byte();
  pardyn_fuzz::dispatch(flags, [&](auto s, auto f) { run<decltype(s), decltype(f)::value>(in, flags); });
  return 0;
}
