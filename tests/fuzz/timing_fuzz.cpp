// libFuzzer harness for the TOPP-RA planner (include/pardyn/timing/; docs/robustness.md,
// "Fuzzing"; docs/timing.md): the cubic path spline (fit, evaluate) on fuzzed samples (repeated,
// reversing, degenerate, huge, non-finite), the coefficients of a joint-space path (Delta, 3-RPS,
// Carpal) and of a Delta task-space path, the plan with fuzzed limits (torque, joint and path
// velocity, path acceleration, armature, DC-motor voltage; negative, zero, inverted, NaN and
// infinite ones included), grid sizes (0 to above the compile-time maximum), subdivisions, start
// and end speeds and the speed cap, then the sampler. The planner's grid maximum is small
// (kMaxGrid = 16) so that one input costs little. Asserts: no crash or UB; a refused plan leaves
// nothing (grid 0, duration 0, sampler refusing with a zero sample); an Ok plan has a finite,
// non-decreasing time, 0 <= sd <= sd_max, the requested end speed, and every limit held at the
// grid points (the rows are imposed there exactly; relative to the magnitudes of the terms).
#include <algorithm>
#include <limits>

#include "fuzz_families.hpp"
#include "pardyn/timing.hpp"

namespace {

using namespace pardyn;
using pardyn_fuzz::check_outputs;
using pardyn_fuzz::finite;
using pardyn_fuzz::Reader;

constexpr int kMaxGrid = 16;
constexpr int kMaxSamples = 8;

template <class S>
double plan_tolerance() { return sizeof(S) == 4 ? 1e-3 : 1e-7; }

// expect_ok: a grid time of an Ok plan, whose point the planner evaluated: the sample is Ok.
// Otherwise (any time of an Ok plan) Ok or the refusal of the path's kinematics at a pose
// between grid points (TimeOptimal::sample's contract; campaign seed 7: a Delta joint path
// passing a pose below the fuzzed singularity tolerances between two grid points), or
// NonFiniteInput where the torque there overflows (session 9, campaign seed 13: a float 3-RPS
// joint path whose sample returned Ok with a non-finite tau; sample now ends in the finite test).
template <class Planner>
void check_sample(const Planner& p, typename Planner::S t, bool expect_ok, bool of_ok_plan = false) {
  typename Planner::Sample sm;
  const timing::Status st = p.sample(t, sm);
  if (expect_ok) PARDYN_FUZZ_CHECK(timing::ok(st) || !std::isfinite(double(t)), "sample of an Ok plan at a grid time");
  if (of_ok_plan && std::isfinite(double(t)))
    PARDYN_FUZZ_CHECK(timing::ok(st) || st == timing::Status::Singular || st == timing::Status::Unreachable ||
                          st == timing::Status::NotConverged || st == timing::Status::NonFiniteInput,
                      "sample of an Ok plan: Ok or a kinematic refusal between grid points");
  const bool good = timing::ok(st);
  check_outputs(good, sm.p, "sample p");
  check_outputs(good, sm.pd, "sample pd");
  check_outputs(good, sm.pdd, "sample pdd");
  check_outputs(good, sm.theta, "sample theta");
  check_outputs(good, sm.thetad, "sample thetad");
  check_outputs(good, sm.thetadd, "sample thetadd");
  check_outputs(good, sm.tau, "sample tau");
  check_outputs(good, sm.voltage, "sample voltage");
  const Eigen::Matrix<typename Planner::S, 4, 1> scalars(sm.t, sm.s, sm.sd, sm.sdd);
  check_outputs(good, scalars, "sample t, s, sd, sdd");
}

// Every limit at grid point i with the path acceleration u of an adjacent interval.
template <class Planner, class Lim>
void check_point(const Planner& p, const Lim& lim, const typename Planner::Point& pt, double x, double u, int sub_ok,
                 double tol) {
  constexpr int N = Planner::N;
  (void)sub_ok;
  // Plus a few subnormal spacings: limits and speeds among float's subnormals (a path
  // acceleration limit of 7e-45, 5 denorm_min) are met to that spacing, not to tol relative.
  const double dmin = 4 * double(std::numeric_limits<typename Planner::S>::denorm_min());
  for (int k = 0; k < N; ++k) {
    double arm = double(lim.armature(k));
    if (lim.use_motors) arm += double(lim.motor[k].gear) * double(lim.motor[k].gear) * double(lim.motor[k].J);
    const double A = double(pt.a(k)) + arm * double(pt.dq(k)), B = double(pt.b(k)) + arm * double(pt.ddq(k));
    const double C = double(pt.c(k));
    const double tau = A * u + B * x + C;
    const double size = std::abs(A * u) + std::abs(B * x) + std::abs(C);
    const double hi = double(lim.tau_hi(k)), lo = double(lim.tau_lo(k));
    if (std::isfinite(hi)) PARDYN_FUZZ_CHECK(tau - hi <= tol * (size + std::abs(hi)) + dmin, "torque <= tau_hi at a grid point");
    if (std::isfinite(lo)) PARDYN_FUZZ_CHECK(lo - tau <= tol * (size + std::abs(lo)) + dmin, "torque >= tau_lo at a grid point");
    const double vm = double(lim.thetad_max(k)), dq2x = double(pt.dq(k)) * double(pt.dq(k)) * x;
    if (std::isfinite(vm)) PARDYN_FUZZ_CHECK(dq2x <= vm * vm * (1 + tol), "joint speed at a grid point");
    if (lim.use_motors) {
      const auto& m = lim.motor[k];
      const double k1 = double(m.R) / (double(m.gear) * double(m.Kt));
      const double kd = k1 * double(m.b) * double(m.gear) * double(m.gear) + double(m.Kt) * double(m.gear);
      const double v = k1 * tau + kd * double(pt.dq(k)) * std::sqrt(x);
      const double vsize = std::abs(k1) * size + std::abs(kd * double(pt.dq(k)) * std::sqrt(x));
      PARDYN_FUZZ_CHECK(std::abs(v) - double(m.v_supply) <= tol * (vsize + double(m.v_supply)) + dmin,
                        "motor voltage at a grid point");
    }
  }
  for (int k = 0; k < Planner::Point::VecP::RowsAtCompileTime; ++k) {
    const double dp = double(pt.dp(k)), ddp = double(pt.ddp(k));
    const double pv = double(lim.pd_max(k)), pa = double(lim.pdd_max(k));
    if (std::isfinite(pv)) PARDYN_FUZZ_CHECK(dp * dp * x <= pv * pv * (1 + tol), "path speed at a grid point");
    if (std::isfinite(pa)) {
      const double acc = dp * u + ddp * x;
      PARDYN_FUZZ_CHECK(std::abs(acc) - pa <= tol * (std::abs(dp * u) + std::abs(ddp * x) + pa) + dmin,
                        "path acceleration at a grid point");
    }
  }
  (void)p;
}

template <class Planner, class Lim, class Opt>
void check_plan(const Planner& p, const timing::Report<typename Planner::S>& r, const Lim& lim, const Opt& opt,
                typename Planner::S t_probe) {
  using S = typename Planner::S;
  const double tol = plan_tolerance<S>();
  if (!timing::ok(r.status)) {
    PARDYN_FUZZ_CHECK(p.grid() == 0 && p.duration() == S(0), "a refused plan is empty");
    typename Planner::Sample sm;
    PARDYN_FUZZ_CHECK(!timing::ok(p.sample(S(0), sm)) && finite(sm.tau) && sm.tau.isZero(0), "refused plan: no sample");
    return;
  }
  const int ng = p.grid();
  PARDYN_FUZZ_CHECK(ng >= 1 && ng <= Planner::kMaxGrid, "grid within the maximum");
  PARDYN_FUZZ_CHECK(std::isfinite(double(p.duration())) && p.duration() > S(0), "duration finite, > 0");
  const double sdmax = double(opt.sd_max);
  for (int i = 0; i <= ng; ++i) {
    const double x = double(p.x(i));
    PARDYN_FUZZ_CHECK(std::isfinite(x) && x >= 0, "sd^2 finite, >= 0");
    PARDYN_FUZZ_CHECK(std::sqrt(x) <= sdmax * (1 + tol), "sd <= sd_max");
    PARDYN_FUZZ_CHECK(std::isfinite(double(p.time(i))), "time finite");
    if (i > 0) PARDYN_FUZZ_CHECK(p.time(i) >= p.time(i - 1) && p.s(i) >= p.s(i - 1), "time and s non-decreasing");
    if (i < ng) PARDYN_FUZZ_CHECK(std::isfinite(double(p.sdd(i))), "sdd finite");
  }
  const double xe = double(opt.end_speed) * double(opt.end_speed);
  PARDYN_FUZZ_CHECK(std::abs(double(p.x(ng)) - xe) <= tol * (xe + 1e-30), "the end speed as requested");
  const int sub = opt.subdivisions;
  for (int i = 0; i <= ng; ++i) {
    const auto& pt = p.point(i * sub);
    PARDYN_FUZZ_CHECK(pt.finite(), "path point finite");
    if (i < ng) check_point(p, lim, pt, double(p.x(i)), double(p.sdd(i)), sub, tol);
    if (i > 0) check_point(p, lim, pt, double(p.x(i)), double(p.sdd(i - 1)), sub, tol);
  }
  check_sample(p, p.time(ng / 2), true);
  check_sample(p, t_probe, false, true);
  check_sample(p, p.duration(), true);
  const S w = p.worst_violation(2);
  PARDYN_FUZZ_CHECK(!std::isnan(double(w)), "worst_violation not NaN");
  PARDYN_FUZZ_CHECK(p.sample_count(p.duration() / S(4)) >= 0, "sample_count");
}

template <class S, int N>
timing::Limits<S, N, 3> read_limits(Reader& in, bool raw, std::uint8_t sel) {
  timing::Limits<S, N, 3> lim;
  if (sel & 1) {
    lim.tau_hi = in.vec<S, N>(raw, -5, 60);
    lim.tau_lo = -in.vec<S, N>(raw, -5, 60);
  }
  if (sel & 2) lim.thetad_max = in.vec<S, N>(raw, -1, 20);
  if (sel & 4) lim.pd_max = in.vec<S, 3>(raw, -0.5, 5);
  if (sel & 8) lim.pdd_max = in.vec<S, 3>(raw, -1, 50);
  if (sel & 16) lim.armature = in.vec<S, N>(raw, -1e-3, 1e-2);
  if (sel & 32) {
    lim.use_motors = true;
    for (int k = 0; k < N; ++k) {
      sim::DCMotorParams<S>& m = lim.motor[k];
      m.R = in.value<S>(raw, -0.1, 5);
      m.Kt = in.value<S>(raw, -0.01, 0.5);
      m.J = in.value<S>(raw, -1e-5, 1e-3);
      m.b = in.value<S>(raw, -1e-4, 1e-2);
      m.gear = in.value<S>(raw, -1, 100);
      m.v_supply = in.value<S>(raw, -1, 60);
    }
  }
  return lim;
}

template <class S>
timing::Options<S> read_options(Reader& in, bool raw) {
  timing::Options<S> opt;
  const std::uint8_t a = in.byte(), b = in.byte();
  opt.grid = a % (kMaxGrid + 3);  // 0 ... kMaxGrid + 2: the refused sizes too
  opt.subdivisions = int(b & 7) - 1;       // -1 ... 6: below 1, odd ones and above 4 refused
  opt.voltage_passes = int((b >> 3) & 3);  // 0 (refused) ... 3
  if (b & 64) {
    opt.start_speed = in.value<S>(raw, -0.1, 1);
    opt.end_speed = in.value<S>(raw, -0.1, 1);
  }
  if (b & 128) opt.sd_max = in.value<S>(raw, -1, 100);
  return opt;
}

// A path of 0 ... kMaxSamples + 1 samples: a first one, then steps (mapped: small ones, so that
// the path stays near the workspace; raw: any bit pattern, repeats and reversals included).
template <class S>
int read_path(Reader& in, bool raw, double lo, double hi, double step, S (&pts)[3 * (kMaxSamples + 1)]) {
  const int count = in.byte() % (kMaxSamples + 2);
  for (int d = 0; d < 3; ++d) pts[d] = in.value<S>(raw, lo, hi);
  for (int k = 1; k < count; ++k)
    for (int d = 0; d < 3; ++d) pts[3 * k + d] = raw ? in.raw<S>() : S(pts[3 * (k - 1) + d] + in.mapped<S>(-step, step));
  return count;
}

template <class S, int F, bool Task>
void run(Reader& in, std::uint8_t flags) {
  using Fam = pardyn_fuzz::Family<S, F>;
  using Tr = typename Fam::Traits;
  using Planner = timing::TimeOptimal<Tr, kMaxGrid>;
  static Planner planner;  // ~20 kB: off the stack, reused (the planner resets every plan)
  const bool raw = flags & 2;
  typename Fam::Model m;
  typename Fam::Options dyn;
  if (!Fam::read(in, raw, flags & 4, m, dyn)) return;
  const auto opt = read_options<S>(in, raw);
  const std::uint8_t sel = in.byte();
  const auto lim = read_limits<S, 3>(in, raw, sel);
  S pts[3 * (kMaxSamples + 1)] = {};
  const int count = Task ? read_path<S>(in, raw, -0.3, 0.3, 0.1, pts) : read_path<S>(in, raw, Fam::q_lo, Fam::q_hi, 0.3, pts);
  if (Task && count > 0 && !raw)
    for (int k = 0; k < count; ++k) pts[3 * k + 2] += S(-0.8);  // below the Delta's base (mapped: z in -1.1 ... -0.5)
  const int refine = (sel >> 6) & 3;
  timing::CubicPath<S, 3, kMaxSamples> path;
  const timing::Status sp = path.fit(pts, count, refine);
  if (!timing::ok(sp)) {
    PARDYN_FUZZ_CHECK(path.size() == 0 && path.length() == S(0), "a refused path is empty");
    if (count <= kMaxSamples && count >= 2 && sp == timing::Status::InvalidParameters)
      PARDYN_FUZZ_CHECK(false, "InvalidParameters only above the sample maximum");
  } else {
    PARDYN_FUZZ_CHECK(std::isfinite(double(path.length())) && path.length() > S(0), "path length finite, > 0");
    Eigen::Matrix<S, 3, 1> y, dy, ddy;
    path.evaluate(in.value<S>(raw, -0.1, 1.1) * path.length(), y, dy, ddy);
    PARDYN_FUZZ_CHECK(finite(y) && finite(dy) && finite(ddy), "spline evaluation finite");
    for (int k = 1; k < path.size(); ++k) PARDYN_FUZZ_CHECK(path.knot(k) > path.knot(k - 1), "knots increasing");
  }
  const S t_probe = in.value<S>(raw, -0.5, 3);
  timing::Report<S> r;
  if constexpr (Task)
    r = planner.template plan_task<timing::DeltaTask<S>>(m, path, lim, opt, dyn);
  else
    r = planner.plan_joint(m, path, lim, opt, dyn);
  if (!timing::ok(sp)) PARDYN_FUZZ_CHECK(!timing::ok(r.status), "no plan on a refused path");
  check_plan(planner, r, lim, opt, t_probe);
}

template <class S>
void run_family(Reader& in, std::uint8_t flags) {
  switch ((flags >> 3) & 3) {
    case 0: run<S, 0, false>(in, flags); break;
    case 1: run<S, 0, true>(in, flags); break;
    case 2: run<S, 1, false>(in, flags); break;
    default: run<S, 3, false>(in, flags); break;
  }
}

}  // namespace

// flags: bit 0 float, bit 1 raw bit patterns, bit 2 fuzzed model parameters, bits 3-4: Delta
// joint path, Delta task path, 3-RPS (revolute) joint path, Carpal joint path.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Reader in(data, size);
  const std::uint8_t flags = in.byte();
  if (flags & 1) run_family<float>(in, flags); else run_family<double>(in, flags);
  return 0;
}
