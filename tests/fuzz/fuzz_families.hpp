#pragma once
// The three families for the harnesses that exercise generic kernels (identify_fuzz,
// derivatives_fuzz, timing_fuzz; docs/robustness.md, "Fuzzing"): a model with optionally
// fuzzed parameters (the ranges of delta_fuzz, rps3_fuzz and carpal_fuzz), fuzzed dynamics
// options (method, tolerances, negative ones included), and the joint range a mapped input
// draws from. Family index: 0 Delta, 1 3-RPS revolute, 2 3-RPS prismatic, 3 Carpal Wrist.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include "fuzz_common.hpp"  // tests/fuzz/ on the include path
#include "pardyn/carpal.hpp"
#include "pardyn/delta.hpp"
#include "pardyn/rps3.hpp"

namespace pardyn_fuzz {

template <class S, int F>
struct Family;

template <class S>
struct Family<S, 0> {
  using Traits = pardyn::delta::DeltaTraits<S>;
  using Model = pardyn::delta::DeltaModel<S>;
  using Options = pardyn::delta::DynamicsOptions<S>;
  static constexpr double q_lo = -1.0, q_hi = 1.2;  // upper-arm angles [rad] (0.3: mid-workspace)
  static constexpr double x_lo = -1.0, x_hi = 1.0;  // platform position [m]
  // The forward kinematics is closed-form: two kernel calls at one joint state see one pose.
  static double solve_tolerance(const Options&) { return 0; }
  static double q_scale(const Model&) { return 1.0; }  // angles [rad]
  // How much a formulation may lose beyond S's rounding at q (Family<S, 3>): nothing known here.
  static double route_amplification(const Model&, const pardyn::Vec3<S>&, const Options&) { return 1; }
  static bool read(Reader& in, bool raw, bool params, Model& m, Options& opt) {
    if (params) {
      pardyn::delta::DeltaParams<S> q;
      q.R = in.value<S>(raw, -0.1, 1.0);
      q.r = in.value<S>(raw, -0.1, 0.5);
      q.L = in.value<S>(raw, -0.1, 1.0);
      q.l = in.value<S>(raw, -0.1, 2.0);
      q.m1 = in.value<S>(raw, -0.1, 3);
      q.m2 = in.value<S>(raw, -0.1, 3);
      q.mP = in.value<S>(raw, -0.1, 10);
      q.c1 = in.value<S>(raw, -0.5, 0.5);
      q.Im = in.value<S>(raw, -0.01, 0.1);
      q.mE = in.value<S>(raw, -0.1, 1);
      if (!ok(Model::create(q, m))) return false;
    }
    const std::uint8_t kind = in.byte();
    opt.method = static_cast<pardyn::delta::Method>(kind % 3);
    if ((kind >> 2) & 1) opt.forearm = pardyn::delta::ForearmModel<S>::simplified(in.value<S>(raw, -0.2, 1.2));
    if ((kind >> 3) & 1) {
      opt.tol.min_serial = in.value<S>(raw, -1e-3, 1e-2);
      opt.tol.min_parallel = in.value<S>(raw, -1e-3, 1e-2);
    }
    return true;
  }
};

template <class S, pardyn::rps3::Actuation A>
struct RPS3Family {
  using Traits = pardyn::rps3::RPS3Traits<S, A>;
  using Model = pardyn::rps3::RPS3Model<S>;
  using Options = pardyn::rps3::DynamicsOptions<S>;
  static constexpr double q_lo = -0.3, q_hi = 0.3;  // joint offsets from the central pose
  static constexpr double x_lo = -0.5, x_hi = 2.5;  // (z, alpha1, alpha2)
  // The forward kinematics is Newton's, stopped at |q(x) - q| <= opt.fk.tolerance (fuzzed up to
  // 1e-4): two kernel calls at one joint state each solve it and see poses that far apart, so a
  // check that compares them allows that much more (relative) than the rounding of S.
  static double solve_tolerance(const Options& opt) { return std::max(0.0, double(opt.fk.tolerance)); }
  static double route_amplification(const Model&, const pardyn::Vec3<S>&, const Options&) { return 1; }
  // The joints' natural size: 1 rad for the revolute scheme, the robot's size for the prismatic.
  static double q_scale(const Model& m) {
    if (A == pardyn::rps3::Actuation::Revolute) return 1.0;
    const auto& p = m.params();
    return std::max({double(p.l0), double(p.r), double(p.h)});
  }
  static bool read(Reader& in, bool raw, bool params, Model& m, Options& opt) {
    if (params) {
      pardyn::rps3::RPS3Params<S> q = pardyn::rps3::staicu_example<S>();
      q.l0 = in.value<S>(raw, -0.1, 2.0);
      q.r = in.value<S>(raw, -0.1, 1.0);
      q.h = in.value<S>(raw, -0.1, 2.0);
      q.lambda0 = in.value<S>(raw, -0.1, 1.0);
      q.mp = in.value<S>(raw, -1, 10);
      if (!ok(Model::create(q, m))) return false;
    }
    const std::uint8_t kind = in.byte();
    opt.method = (kind & 1) ? pardyn::rps3::Method::Lagrange : pardyn::rps3::Method::VirtualWork;
    if (kind & 2) {
      opt.tol.min_actuation = in.value<S>(raw, -1e-3, 1e-2);
      opt.tol.min_constraint = in.value<S>(raw, -1e-3, 1e-2);
    }
    if (kind & 4) {  // bounded Newton caps, as rps3_fuzz
      const std::uint8_t caps = in.byte();
      opt.fk.max_iterations = int(caps & 31) - 4;
      opt.fk.max_halvings = int(caps >> 5) * 2 - 4;
      opt.fk.tolerance = in.value<S>(raw, -1e-12, 1e-4);
    }
    return true;
  }
};
template <class S>
struct Family<S, 1> : RPS3Family<S, pardyn::rps3::Actuation::Revolute> {};
template <class S>
struct Family<S, 2> : RPS3Family<S, pardyn::rps3::Actuation::Prismatic> {};

template <class S>
struct Family<S, 3> {
  using Traits = pardyn::carpal::CarpalTraits<S>;
  using Model = pardyn::carpal::CarpalModel<S>;
  using Options = pardyn::carpal::DynamicsOptions<S>;
  static constexpr double q_lo = 1.0, q_hi = 3.0;  // leg angles [rad] (2.0: the home pose)
  static constexpr double x_lo = -3.2, x_hi = 3.2;  // (alpha, beta, plunge)
  static double solve_tolerance(const Options&) { return 0; }  // closed-form forward kinematics
  static double q_scale(const Model&) { return 1.0; }  // angles [rad]
  // The virtual-work route solves with G_s twice (the rates, then the acceleration bias) and
  // keeps about 1e-3 eps / m^2 relative in h at a parallel measure m (docs/carpal.md,
  // "Singularities"): with the tolerances fuzzed below the default (sqrt(eps) in float), a pose
  // near the parallel singularity gives h and C that far from the Lagrangian's. Returns
  // max(1, eps / m^2) (capped at 1e30) for virtual work, 1 for the Lagrangian (accurate there).
  static double route_amplification(const Model& m, const pardyn::Vec3<S>& q, const Options& opt) {
    if (opt.method == pardyn::carpal::Method::Lagrange) return 1;
    pardyn::carpal::CarpalPose<S> pose;
    pardyn::carpal::Tolerances<S> none;
    none.min_serial = none.min_parallel = none.min_normal_z = none.min_constraint = S(0);
    if (!ok(pardyn::carpal::forward_kinematics(m, q, pose, none))) return 1;
    (void)pardyn::carpal::factorize(m, pose, none);
    const double measure = double(pose.parallel_measure);
    const double amp = double(std::numeric_limits<S>::epsilon()) / (measure * measure);
    return std::isfinite(amp) ? std::min(1e30, std::max(1.0, amp)) : 1e30;
  }
  static bool read(Reader& in, bool raw, bool params, Model& m, Options& opt) {
    if (params) {
      pardyn::carpal::CarpalParams<S> q = pardyn::carpal::canfield1997_prototype<S>();
      q.l = in.value<S>(raw, -0.01, 0.2);
      q.b = in.value<S>(raw, -0.01, 0.1);
      q.tool_mass = in.value<S>(raw, -0.1, 5);
      if (!ok(Model::create(q, m))) return false;
    }
    const std::uint8_t kind = in.byte();
    opt.method = (kind & 1) ? pardyn::carpal::Method::Lagrange : pardyn::carpal::Method::VirtualWork;
    if (kind & 2) {
      opt.tol.min_serial = in.value<S>(raw, -1e-3, 1e-2);
      opt.tol.min_parallel = in.value<S>(raw, -1e-3, 1e-2);
      opt.tol.min_normal_z = in.value<S>(raw, -1e-3, 1e-2);
    }
    return true;
  }
};

// Largest magnitude of a matrix or vector, in double.
template <class Derived>
double amax(const Eigen::MatrixBase<Derived>& v) {
  return v.size() ? v.template cast<double>().cwiseAbs().maxCoeff() : 0.0;
}

// Relative tolerance of a check that compares two formulations computed in S.
template <class S>
double tolerance() { return sizeof(S) == 4 ? 2e-3 : 1e-8; }

// The round-2 harnesses' dispatch on their flags byte: bit 0 the scalar (float, else double),
// bits 3-4 the family of Family<S, F> (0 Delta, 1 3-RPS revolute, 2 3-RPS prismatic, 3 Carpal).
// Calls run(S(), std::integral_constant<int, F>()).
template <class Run>
void dispatch(std::uint8_t flags, Run&& run) {
  auto family = [&](auto scalar) {
    switch ((flags >> 3) & 3) {
      case 0: run(scalar, std::integral_constant<int, 0>()); break;
      case 1: run(scalar, std::integral_constant<int, 1>()); break;
      case 2: run(scalar, std::integral_constant<int, 2>()); break;
      default: run(scalar, std::integral_constant<int, 3>()); break;
    }
  };
  if (flags & 1) family(float()); else family(double());
}

}  // namespace pardyn_fuzz
