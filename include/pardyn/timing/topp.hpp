#pragma once
// Time-optimal path parameterization by reachability analysis (TOPP-RA, Pham & Pham 2018,
// arXiv 1707.07239), allocation-free, generic in a family's traits (core/joint_space.hpp).
//
// Grid s_0 = 0 < ... < s_N = length: each spline segment (timing/spline.hpp) is cut into equal
// intervals, about opt.grid in all, so that no interval straddles a knot (where the torque has a
// kink). x = sd^2 at the grid points, u = sdd constant on each interval, so x is linear in s inside
// an interval (x(s) = x_i + 2 u (s - s_i)) and the sampled motion has a piecewise-constant path
// acceleration. Every limit, a row g(s) = alpha(s) u + beta(s) x_i - gamma(s) <= 0, is imposed
// over each interval through the quadratic through its values at the ends and the midpoint (per
// pair of subdivisions): the quadratic's Bernstein coefficients g_0, 2 g_m - (g_0 + g_1) / 2, g_1
// are linear in (u, x_i) and bound it from above (convex hull), so requiring them <= 0 keeps the
// quadratic under the limit on the WHOLE interval, not only at the points; what is left is the
// O(h^3) gap between g and its quadratic (docs/timing.md). Each interval is a 2-variable LP
// (timing/lp2.hpp): backward, the controllable sets K_i; forward, the greedy largest u that stays
// in K_{i+1}. The DC-motor voltage has a term in sd, not in (sdd, sd^2): it is bounded
// conservatively per point (tangent of sqrt above, chord below) so the result stays sound.
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <type_traits>

#include "pardyn/timing/coefficients.hpp"
#include "pardyn/timing/limits.hpp"
#include "pardyn/timing/lp2.hpp"
#include "pardyn/timing/spline.hpp"

namespace pardyn {
namespace timing {

template <class Traits, int MaxGrid, int P = Traits::kDof, int MaxSub = 4, int MaxKnots = MaxGrid + 1>
class TimeOptimal {
 public:
  using S = typename Traits::Scalar;
  static constexpr int N = Traits::kDof;
  static constexpr int kMaxGrid = MaxGrid;
  static constexpr int kMaxSub = MaxSub;
  static_assert(N <= 16 && P <= 16, "row tags hold 16 indices");
  using Model = typename Traits::Model;
  using DynOptions = typename Traits::Options;
  using VecN = Eigen::Matrix<S, N, 1>;
  using VecP = Eigen::Matrix<S, P, 1>;
  using Point = PathPoint<S, N, P>;
  using Lim = Limits<S, N, P>;

  // The motion at time t: path coordinates and joints with their rates, the actuator efforts
  // (mechanism + armature o thetadd) and, with motors, their voltages.
  struct Sample {
    S t = S(0), s = S(0), sd = S(0), sdd = S(0);
    VecP p = VecP::Zero(), pd = VecP::Zero(), pdd = VecP::Zero();
    VecN theta = VecN::Zero(), thetad = VecN::Zero(), thetadd = VecN::Zero(), tau = VecN::Zero();
    VecN voltage = VecN::Zero();
  };

  // A path in joint space (P == N): samples of the joints, splined.
  template <int MaxSamples>
  Report<S> plan_joint(const Model& model, const CubicPath<S, N, MaxSamples>& path, const Lim& lim,
                       const Options<S>& opt, const DynOptions& dyn = {}) noexcept {
    static_assert(P == N, "a joint-space path has the joints as path coordinates");
    model_ = &model;
    path_ = &path;
    dyn_ = dyn;
    eval_ = &eval_joint<MaxSamples>;
    if (!set_knots(path)) return fail(Status::InvalidParameters);
    return run(path.length(), lim, opt);
  }

  // A path in task coordinates through Task (timing/task.hpp: DeltaTask, RPS3Task, CarpalTask).
  template <class Task, int MaxSamples>
  Report<S> plan_task(const Model& model, const CubicPath<S, P, MaxSamples>& path, const Lim& lim,
                      const Options<S>& opt, const DynOptions& dyn = {}) noexcept {
    static_assert(std::is_same<typename Task::Traits, Traits>::value, "Task adapter of another family");
    model_ = &model;
    path_ = &path;
    dyn_ = dyn;
    eval_ = &eval_task<Task, MaxSamples>;
    if (!set_knots(path)) return fail(Status::InvalidParameters);
    return run(path.length(), lim, opt);
  }

  // Results of the last plan (all zero after a failure). The model and path given to plan_*
  // must outlive sample().
  int grid() const noexcept { return ng_; }
  S duration() const noexcept { return ng_ > 0 ? t_[ng_] : S(0); }
  S s(int i) const noexcept { return sg_[i]; }
  S sd(int i) const noexcept { using std::sqrt; return sqrt(x_[i]); }
  S x(int i) const noexcept { return x_[i]; }                  // sd^2
  S sdd(int i) const noexcept { return u_[i]; }                // on interval i
  S time(int i) const noexcept { return t_[i]; }               // at grid point i
  S controllable_min(int i) const noexcept { return xmin_[i]; }  // K_i = [min, max] (of sd^2)
  S controllable_max(int i) const noexcept { return xmax_[i]; }
  const Point& point(int g) const noexcept { return pts_[g]; }  // constraint point g = i * sub + j

  // Number of samples of period dt covering [0, duration()] (the last one at or after the end);
  // 0 for no plan, dt <= 0 or NaN, and a count beyond int (converting it would be UB).
  int sample_count(S dt) const noexcept {
    using std::ceil;
    if (ng_ == 0 || !(dt > S(0))) return 0;
    const S n = ceil(duration() / dt);
    if (!(n < S(1e9))) return 0;
    return static_cast<int>(n) + 1;
  }

  // The state at time t (clamped to [0, duration()]): s(t) within its grid interval, then the
  // path's kinematics and the torques there. At a grid time the sample is that grid point
  // (the end included: t = duration() gives s = length() exactly, not a rounding of the last
  // interval's parabola). Between grid points the path may pass a pose the planner never
  // evaluated, where the family's kinematics refuse it (Singular at the caller's tolerances,
  // Unreachable; NotConverged for the 3-RPS), or where its torques overflow (NonFiniteInput):
  // that status is returned, the sample zeroed (docs/timing.md, "Sampling").
  Status sample(S t, Sample& out) const noexcept {
    using std::sqrt;
    out = Sample();
    if (ng_ == 0) return Status::InvalidParameters;
    if (!pardyn::detail::is_finite(t)) return Status::NonFiniteInput;
    if (t < S(0)) t = S(0);
    if (t > t_[ng_]) t = t_[ng_];
    int lo = 0, hi = ng_;
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      if (t_[mid] <= t) lo = mid; else hi = mid;
    }
    const S tau = t - t_[lo], u = u_[lo], sd0 = sqrt(x_[lo]);
    S s = sg_[lo] + sd0 * tau + u * tau * tau / S(2);
    if (s > sg_[lo + 1]) s = sg_[lo + 1];
    if (s < sg_[lo]) s = sg_[lo];
    S sd = sd0 + u * tau;
    if (sd < S(0)) sd = S(0);
    if (t >= t_[ng_]) {  // the end: exactly the last grid point (timing_fuzz, a float path of 1e37)
      s = sg_[ng_];
      sd = sqrt(x_[ng_]);
    }
    Point pt;
    int hint = -1;
    const Status st = eval_(*this, s, pt, hint);
    if (!ok(st)) return st;
    out.t = t; out.s = s; out.sd = sd; out.sdd = u;
    const S x = sd * sd;
    out.p = pt.p;
    out.pd = pt.dp * sd;
    out.pdd = pt.dp * u + pt.ddp * x;
    out.theta = pt.q;
    out.thetad = pt.dq * sd;
    out.thetadd = pt.dq * u + pt.ddq * x;
    out.tau = pt.a * u + pt.b * x + pt.c + arm_.cwiseProduct(out.thetadd);
    if (lim_.use_motors)
      for (int k = 0; k < N; ++k) {
        const sim::DCMotorParams<S>& m = lim_.motor[k];
        const S k1 = m.R / (m.gear * m.Kt);
        out.voltage(k) = k1 * out.tau(k) + (k1 * m.b * m.gear * m.gear + m.Kt * m.gear) * out.thetad(k);
      }
    // Ok ends in the finite test: a point's coefficients are finite, but a u x or b x of a
    // float plan between grid points can still overflow (timing_fuzz, session 9, campaign seed
    // 13: a float 3-RPS joint path whose sample returned Ok with a non-finite tau).
    using pardyn::detail::all_finite;
    if (!(all_finite(out.p) && all_finite(out.pd) && all_finite(out.pdd) && all_finite(out.theta) &&
          all_finite(out.thetad) && all_finite(out.thetadd) && all_finite(out.tau) && all_finite(out.voltage) &&
          pardyn::detail::is_finite(out.sd + out.sdd))) {
      out = Sample();
      return Status::NonFiniteInput;
    }
    return Status::Ok;
  }

  // Largest relative excess of any limit over `per_interval` + 1 equally spaced times of every
  // grid interval (negative: every limit held with that margin). Torque excess is relative to
  // max(|tau_lo|, |tau_hi|). *where, if given, gets the time and the limit.
  S worst_violation(int per_interval, Report<S>* where = nullptr) const noexcept {
    using std::abs;
    using std::fmax;
    S worst = -std::numeric_limits<S>::infinity();
    Report<S> w;
    Sample sm;
    for (int i = 0; i < ng_; ++i)
      for (int j = 0; j <= per_interval; ++j) {
        const S t = t_[i] + (t_[i + 1] - t_[i]) * S(j) / S(per_interval);
        if (!ok(sample(t, sm))) continue;
        auto note = [&](S v, Limit l, int k) {
          if (v > worst) { worst = v; w.index = i; w.actuator = k; w.limit = l; w.s = sm.s; }
        };
        for (int k = 0; k < N; ++k) {
          const S scale = fmax(abs(lim_.tau_lo(k)), abs(lim_.tau_hi(k)));
          if (pardyn::detail::is_finite(lim_.tau_hi(k))) note((sm.tau(k) - lim_.tau_hi(k)) / scale, Limit::Torque, k);
          if (pardyn::detail::is_finite(lim_.tau_lo(k))) note((lim_.tau_lo(k) - sm.tau(k)) / scale, Limit::Torque, k);
          if (pardyn::detail::is_finite(lim_.thetad_max(k)))
            note(abs(sm.thetad(k)) / lim_.thetad_max(k) - S(1), Limit::JointVelocity, k);
          if (lim_.use_motors) note(abs(sm.voltage(k)) / lim_.motor[k].v_supply - S(1), Limit::Voltage, k);
        }
        for (int k = 0; k < P; ++k) {
          if (pardyn::detail::is_finite(lim_.pd_max(k))) note(abs(sm.pd(k)) / lim_.pd_max(k) - S(1), Limit::PathVelocity, k);
          if (pardyn::detail::is_finite(lim_.pdd_max(k)))
            note(abs(sm.pdd(k)) / lim_.pdd_max(k) - S(1), Limit::PathAcceleration, k);
        }
      }
    if (where) *where = w;
    return worst;
  }

 private:
  static constexpr int kRowsPerPoint = 4 * N + 3 * P + 1 + N;  // torque 2, velocity 1, voltage 2 (+1), path 3
  static constexpr int kMaxRows = (MaxSub + 1) * kRowsPerPoint + 2;
  static constexpr int kCacheRows = 4 * N + 4;  // upper rows of an interval kept for the forward pass
  using Rows = detail::RowSet<S, kMaxRows>;

  // hint: the path's segment cursor (CubicPath::evaluate), for points taken in order.
  template <int MaxSamples>
  static Status eval_joint(const TimeOptimal& self, S s, Point& pt, int& hint) noexcept {
    const auto& path = *static_cast<const CubicPath<S, N, MaxSamples>*>(self.path_);
    VecN q, dq, ddq;
    path.evaluate(s, q, dq, ddq, hint);
    return joint_path_point<Traits>(*self.model_, q, dq, ddq, self.dyn_, pt);
  }
  template <class Task, int MaxSamples>
  static Status eval_task(const TimeOptimal& self, S s, Point& pt, int& hint) noexcept {
    const auto& path = *static_cast<const CubicPath<S, P, MaxSamples>*>(self.path_);
    VecP x, dx, ddx;
    path.evaluate(s, x, dx, ddx, hint);
    return task_path_point<Task, P>(*self.model_, x, dx, ddx, self.dyn_, pt);
  }

  // The spline's knots: the grid is aligned with them (the torque has a kink there, where the
  // third derivative of the path jumps).
  template <class Path>
  bool set_knots(const Path& path) noexcept {
    nknots_ = 0;
    if (path.size() > MaxKnots) return false;
    for (int k = 0; k < path.size(); ++k) knot_s_[nknots_++] = path.knot(k);
    return true;
  }

  static S tolerance() noexcept { return S(64) * std::numeric_limits<S>::epsilon(); }

  Report<S> fail(Status st, int index = -1, int tag = -1, S s = S(0)) noexcept {
    ng_ = 0;
    for (int i = 0; i <= MaxGrid; ++i) { x_[i] = S(0); u_[i] = S(0); t_[i] = S(0); xmin_[i] = S(0); xmax_[i] = S(0); }
    Report<S> r;
    r.status = st;
    r.index = index;
    r.s = s;
    if (tag >= 0) { r.limit = detail::tag_limit(tag); r.actuator = detail::tag_index(tag); }
    return r;
  }

  // The rows of interval i (without the reach rows). voltage: with the linearized motor rows.
  // Per pair of subdivisions (points j, j + 1, j + 2): the rows at j and j + 2 and the Bernstein
  // middle row 2 g_{j+1} - (g_j + g_{j+2}) / 2 (see the top of this file); an odd last
  // subdivision is imposed at its points only.
  void build_rows(int i, bool voltage, Rows& rs) const noexcept {
    rs.clear();
    const S h = sg_[i + 1] - sg_[i];
    const S step = S(2) * h / S(sub_);  // 2 (s_j - s_i) = j * step
    // Raw rows of the points into rs directly; the middle point's rows are replaced in place by
    // the Bernstein combination once the end point's are known.
    detail::RawRows<S, kRowsPerPoint> mid;
    int start = rs.n;
    add_point(pts_[i * sub_], S(0), S(0), i, voltage, rs);
    const int per = rs.n - start;  // rows per point (the same at every point)
    int j = 0;
    for (; j + 2 <= sub_; j += 2) {
      mid.clear();
      add_point(pts_[i * sub_ + j + 1], S(j + 1) * step, S(j + 1) / S(sub_), i, voltage, mid);
      const int end = rs.n;
      add_point(pts_[i * sub_ + j + 2], S(j + 2) * step, S(j + 2) / S(sub_), i, voltage, rs);
      for (int k = 0; k < per; ++k) {
        const detail::Row<S>&a = rs.r[start + k], &m = mid.r[k], &b = rs.r[end + k];
        rs.add(S(2) * m.alpha - (a.alpha + b.alpha) / S(2), S(2) * m.beta - (a.beta + b.beta) / S(2),
               S(2) * m.gamma - (a.gamma + b.gamma) / S(2), m.tag, S(2) * m.ascale + (a.ascale + b.ascale) / S(2));
      }
      start = end;
    }
    if (j < sub_) {
      add_point(pts_[i * sub_ + sub_], S(sub_) * step, S(1), i, voltage, rs);
    }
  }

  // Whether every row of this point (at any d2 <= w) and the Bernstein combinations of
  // build_rows (up to three times a row's coefficients) stay in the scalar's range. Near its top
  // they overflowed and the row became another: a float rotor of 2e35 kg m^2 through a gear of
  // 30 (A, B ~ 1e38) made 2 m.alpha infinite, and a plan's torque went 20 % below its limit at
  // a grid point (timing_fuzz, session 10, campaign seed 15).
  bool rows_in_range(const Point& pt, S w) const noexcept {
    using std::abs;
    S sum = S(0);
    for (int k = 0; k < N; ++k) {
      const S A = pt.a(k) + arm_(k) * pt.dq(k), B = pt.b(k) + arm_(k) * pt.ddq(k);
      const S t = abs(A) + w * abs(B) + abs(pt.c(k));
      const S qv = pt.dq(k) * inv_vmax_(k);
      sum += t + (S(1) + w) * (pt.dq(k) * pt.dq(k) + qv * qv);
      if (lim_.use_motors) {
        const sim::DCMotorParams<S>& m = lim_.motor[k];
        sum += abs(m.R / (m.gear * m.Kt)) * t;
      }
    }
    for (int k = 0; k < P; ++k) {
      const S pv = pt.dp(k) * inv_pvmax_(k);
      sum += abs(pt.dp(k)) + w * abs(pt.ddp(k)) + (S(1) + w) * (pt.dp(k) * pt.dp(k) + pv * pv);
    }
    return pardyn::detail::is_finite(S(4) * sum);
  }

  // Rows of one constraint point at 2 (s - s_i) = d2, a fraction frac of interval i.
  template <class RS>
  void add_point(const Point& pt, S d2, S frac, int i, bool voltage, RS& rs) const noexcept {
    using std::sqrt;
    using std::fmax;
    for (int k = 0; k < N; ++k) {
      const S A = pt.a(k) + arm_(k) * pt.dq(k), B = pt.b(k) + arm_(k) * pt.ddq(k), C = pt.c(k);
      const int tt = detail::make_tag(Limit::Torque, k);
      using std::abs;
      const S as = abs(A) + abs(d2 * B);  // the terms of alpha (lp2.hpp, RowSet::add)
      if (hi_fin_[k]) rs.add(A + d2 * B, B, lim_.tau_hi(k) - C, tt, as);
      if (lo_fin_[k]) rs.add(-(A + d2 * B), -B, C - lim_.tau_lo(k), tt, as);
      if (v_fin_[k]) {  // (dq / thetad_max)^2 x <= 1: scale-free (dq^2 x <= thetad_max^2 underflowed in float)
        const S q = pt.dq(k) * inv_vmax_(k), B2 = q * q;
        rs.add(d2 * B2, B2, S(1), detail::make_tag(Limit::JointVelocity, k));
      }
      if (voltage) {
        const sim::DCMotorParams<S>& m = lim_.motor[k];
        const S k1 = m.R / (m.gear * m.Kt);
        const S D = (k1 * m.b * m.gear * m.gear + m.Kt * m.gear) * pt.dq(k);
        // x here on the previous pass's profile (the tangent point) and a bound on every x here.
        const S xbar = fmax(xbar_[i], xbar_[i + 1]);
        const S xprev = xtan_[i] + (xtan_[i + 1] - xtan_[i]) * frac;
        const S x0 = fmax(fmax(xprev, xbar * S(1e-6)), std::numeric_limits<S>::min() * S(1e6));
        const S r0 = sqrt(x0);
        const int tv = detail::make_tag(Limit::Voltage, k);
        // side: sign * (k1 (A u + B x + C) + D sd) <= Vs, x = x_i + d2 u here.
        for (int side = -1; side <= 1; side += 2) {
          const S sg = S(side), Ah = sg * k1 * A, Bh = sg * k1 * B, Ch = sg * k1 * C, Dh = sg * D;
          S bx = Bh, g = m.v_supply - Ch;
          if (Dh > S(0)) {  // sd <= (x + x0) / (2 sqrt x0): the tangent of sqrt at x0 lies above it
            bx += Dh / (S(2) * r0);
            g -= Dh * r0 / S(2);
          } else if (Dh < S(0) && xbar > S(0)) {  // sd >= x / sqrt(xbar) for 0 <= x <= xbar (chord)
            bx += Dh / sqrt(xbar);
          }
          rs.add(Ah + d2 * bx, bx, g, tv, abs(Ah) + abs(d2 * bx));
        }
        if (k == 0) rs.add(d2, S(1), xbar, tv);  // x <= xbar keeps the chord valid
      }
    }
    for (int k = 0; k < P; ++k) {
      if (pv_fin_[k]) {  // (dp / pd_max)^2 x <= 1 (timing_fuzz, session 10, seed 16: a float pd_max of
        // 2.1e-27 and dp of 1.5e-25, whose squares underflowed to 0: the row read 0 <= 0)
        const S q = pt.dp(k) * inv_pvmax_(k), B2 = q * q;
        rs.add(d2 * B2, B2, S(1), detail::make_tag(Limit::PathVelocity, k));
      }
      if (pa_fin_[k]) {
        const S A = pt.dp(k), B = pt.ddp(k);
        const int ta = detail::make_tag(Limit::PathAcceleration, k);
        using std::abs;
        const S as = abs(A) + abs(d2 * B);
        rs.add(A + d2 * B, B, lim_.pdd_max(k), ta, as);
        rs.add(-(A + d2 * B), -B, lim_.pdd_max(k), ta, as);
      }
    }
  }

  // The rows of interval i with alpha > 0 (its upper bounds on u, without the reach rows),
  // for the forward pass: it needs only U(x_i), and rebuilding the rows cost as much as the
  // backward pass's LPs. An interval with more than kCacheRows such rows is rebuilt instead.
  void cache_upper(int i, const Rows& rs) noexcept {
    int n = 0;
    for (int j = 0; j < rs.n; ++j) {
      const detail::Row<S>& r = rs.r[j];
      if (!(r.alpha > S(0)) || detail::tag_limit(r.tag) == Limit::Reach) continue;
      if (n == kCacheRows) { cn_[i] = -1; return; }
      cg_[i][n] = r.g;
      ck_[i][n] = r.k;
      ++n;
    }
    cn_[i] = n;
  }

  // The forward pass's u at x: U(x), unless U(x) < L(x). The LP took x for feasible to the
  // rounding of its two active rows, tol (|g| + |k x|) each (extreme_x), so such a gap is their
  // rounding: u shares it between them in proportion to it, and each row holds within its own
  // rounding (a well-conditioned row exactly, to its rounding). u = U(x) broke the other row by
  // the whole gap: timing_fuzz, session 11, seed 19 (a float Carpal plan's swamped voltage row,
  // terms 3e-12 and bound -2e-19, under a torque row's -7.5e-34: the plan stopped at mid-path and
  // broke tau_lo by 25 %); session 12, seed 22 (a float Carpal torque row of terms 6.6e4 and bound
  // -36.656, 0.0024 below a torque row of terms 37: tau_hi broken by 2.3 % at the next point).
  static S greedy_u(const Rows& rs, S x) noexcept {
    using std::abs;
    const detail::URange<S> ur = detail::u_range(rs, x);
    if (ur.hi < ur.lo && ur.jhi >= 0 && ur.jlo >= 0) {
      const detail::Row<S>& h = rs.r[ur.jhi];
      const detail::Row<S>& l = rs.r[ur.jlo];
      const S sh = abs(h.g) + abs(h.k * x), sl = abs(l.g) + abs(l.k * x);
      if (sh + sl > S(0)) return ur.hi + (ur.lo - ur.hi) * (sh / (sh + sl));
    }
    return ur.hi;
  }

  void add_reach(int i, Rows& rs) const noexcept {
    const int tr = detail::make_tag(Limit::Reach, 0);
    const S d2 = S(2) * (sg_[i + 1] - sg_[i]);
    rs.add(d2, S(1), xmax_[i + 1], tr);
    rs.add(-d2, -S(1), -xmin_[i + 1], tr);
  }

  // Backward pass (controllable sets) and forward pass (greedy). Returns a failing report or Ok.
  Report<S> passes(bool voltage, S x_start, S x_end) noexcept {
    const S tol = tolerance();
    Rows rs;
    xmin_[ng_] = x_end;
    xmax_[ng_] = x_end;
    for (int i = ng_ - 1; i >= 0; --i) {
      build_rows(i, voltage, rs);
      add_reach(i, rs);
      const detail::XBounds<S> b = detail::x_bounds(rs, S(0), xcap_, tol);
      const detail::LPResult<S> hi = detail::extreme_x(rs, b, true, tol, xmax_[i + 1]);
      if (!hi.converged) return fail(Status::NotConverged, i, -1, s(i));
      if (!hi.feasible) return fail(Status::Infeasible, i, hi.tag, s(i));
      const detail::LPResult<S> lo = detail::extreme_x(rs, b, false, tol);
      xmax_[i] = hi.x;
      xmin_[i] = lo.feasible ? (lo.x < hi.x ? lo.x : hi.x) : hi.x;
      cache_upper(i, rs);
    }
    if (x_start > xmax_[0] * (S(1) + tol) + tol || x_start < xmin_[0] * (S(1) - tol) - tol)
      return fail(Status::Infeasible, 0, detail::make_tag(Limit::Reach, 0), S(0));
    S x = x_start < xmax_[0] ? x_start : xmax_[0];
    if (x < xmin_[0]) x = xmin_[0];
    for (int i = 0; i < ng_; ++i) {
      x_[i] = x;
      const S d2 = S(2) * (sg_[i + 1] - sg_[i]);
      S uhi;
      bool all_rows = cn_[i] < 0;
      if (!all_rows) {  // the interval's upper bounds on u, kept from the backward pass
        uhi = xmax_[i + 1] / d2 - (S(1) / d2) * x;  // the reach row, as RowSet::add divides it
        int jmin = -1;
        for (int j = 0; j < cn_[i]; ++j) {
          const S v = cg_[i][j] - ck_[i][j] * x;
          if (v < uhi) { uhi = v; jmin = j; }
        }
        // A bound whose terms nearly cancel at x may lie below L(x) by a visible part of u: take
        // the interval's rows (greedy_u).
        if (jmin >= 0 && detail::bound_is_ill_conditioned(uhi, cg_[i][jmin], ck_[i][jmin] * x, tol)) all_rows = true;
      }
      if (all_rows) {
        build_rows(i, voltage, rs);
        add_reach(i, rs);
        uhi = greedy_u(rs, x);
      }
      S xn = x + d2 * uhi;
      if (xn > xmax_[i + 1]) xn = xmax_[i + 1];
      if (xn < xmin_[i + 1]) xn = xmin_[i + 1];
      if (xn < S(0)) xn = S(0);
      u_[i] = (xn - x) / d2;
      // A knot a few ulps from a grid point makes an interval of ~1e-35 (float), over which an
      // unbounded u (no row bounds it there) reaches the cap's x: u overflows (timing_fuzz).
      if (!pardyn::detail::is_finite(u_[i])) return fail(Status::NonFiniteInput, i, -1, s(i));
      x = xn;
    }
    x_[ng_] = x;
    Report<S> r;
    return r;
  }

  Report<S> run(S length, const Lim& lim, const Options<S>& opt) noexcept {
    using std::sqrt;
    if (opt.grid < 1 || opt.grid > MaxGrid || opt.subdivisions < 1 || opt.subdivisions > MaxSub || (opt.subdivisions > 1 && opt.subdivisions % 2 != 0) || !lim.valid() ||
        !(opt.sd_max > S(0)) || !(opt.start_speed >= S(0)) || !(opt.end_speed >= S(0)) ||
        !pardyn::detail::is_finite(opt.start_speed) || !pardyn::detail::is_finite(opt.end_speed) ||
        opt.start_speed > opt.sd_max || opt.end_speed > opt.sd_max || opt.voltage_passes < 1)
      // A start or end speed above the cap contradicts it: the backward pass fixes x at the end
      // to end_speed^2 and would return a plan above sd_max there (timing_fuzz, session 9,
      // campaign seed 14: a float plan capped at 1.1e-19 ending at 40).
      return fail(Status::InvalidParameters);
    if (!(length > S(0))) return fail(Status::EmptyPath);
    if (!pardyn::detail::is_finite(length)) return fail(Status::NonFiniteInput);
    lim_ = lim;
    sub_ = opt.subdivisions;
    // The grid: spline segment k gets round(grid t_{k+1} / L) - round(grid t_k / L) intervals, at least one.
    {
      using std::round;
      int g = 0;
      sg_[0] = S(0);
      for (int k = 0; k + 1 < nknots_; ++k) {
        const S t0 = knot_s_[k], t1 = k + 2 == nknots_ ? length : knot_s_[k + 1];
        // grid (t / L), the fraction first: grid t overflowed float for a path of ~1e37 m
        // (timing_fuzz, UBSan: inf converted to int).
        int n = static_cast<int>(round(S(opt.grid) * (t1 / length))) - static_cast<int>(round(S(opt.grid) * (t0 / length)));
        if (n < 1) n = 1;
        if (g + n > MaxGrid) return fail(Status::InvalidParameters);
        for (int j = 1; j <= n; ++j) sg_[g + j] = j == n ? t1 : t0 + (t1 - t0) * S(j) / S(n);
        g += n;
      }
      ng_ = g;
      // A grid step (of the subdivided grid) below min / eps: the LPs' x + 2 ds u fall among
      // the subnormals, where their rounding is no longer relative (timing_fuzz, campaign seed
      // 8: a double path of 2.2e-307 rad at 12 points, steps of 1.9e-308, planned a deceleration
      // of 8.5e19 against a torque limit allowing 23). No grid of the scalar resolves that path
      // (EmptyPath) or that segment (NonMonotonePath: samples that repeat at its resolution).
      // Nor an interval shorter than 1024 eps of the path's length: one ulp of x over its 2 h
      // moved the forward pass's u by more than the limits allow (timing_fuzz, session 11, seed
      // 20: a float interval three ulps of s long, u = 21.3 off by ~5, a torque 1.3 % beyond
      // tau_lo). Its samples repeat at the path's resolution (NonMonotonePath).
      const S tiny = smallest_resolvable<S>();
      const S shortest = S(1024) * std::numeric_limits<S>::epsilon() * length;
      for (int i = 0; i < ng_; ++i)
        if (!((sg_[i + 1] - sg_[i]) / S(sub_) >= tiny) || !(sg_[i + 1] - sg_[i] >= shortest))
          return fail(length / S(ng_ * sub_) >= tiny ? Status::NonMonotonePath : Status::EmptyPath);
    }
    xcap_ = opt.sd_max * opt.sd_max;
    arm_ = lim.armature;
    for (int k = 0; k < N; ++k) {
      if (lim.use_motors) {
        // Finite motor constants whose products overflow (n^2 J, the voltage's R / (n Kt) and
        // its back-EMF factor) leave no row to plan with: timing_fuzz, float, n^2 J = 1.5e52.
        const auto& mot = lim.motor[k];
        arm_(k) += mot.gear * mot.gear * mot.J;
        const S k1 = mot.R / (mot.gear * mot.Kt);
        if (!pardyn::detail::is_finite(arm_(k)) || !pardyn::detail::is_finite(k1) ||
            !pardyn::detail::is_finite(k1 * mot.b * mot.gear * mot.gear + mot.Kt * mot.gear))
          return fail(Status::NonFiniteInput);
      }
      hi_fin_[k] = pardyn::detail::is_finite(lim.tau_hi(k));
      lo_fin_[k] = pardyn::detail::is_finite(lim.tau_lo(k));
      v_fin_[k] = pardyn::detail::is_finite(lim.thetad_max(k));
      inv_vmax_(k) = v_fin_[k] ? S(1) / lim.thetad_max(k) : S(0);
    }
    for (int k = 0; k < P; ++k) {
      pv_fin_[k] = pardyn::detail::is_finite(lim.pd_max(k));
      pa_fin_[k] = pardyn::detail::is_finite(lim.pdd_max(k));
      inv_pvmax_(k) = pv_fin_[k] ? S(1) / lim.pd_max(k) : S(0);
    }
    // The path's coefficients at every constraint point; at rest (gravity alone) every limit must hold.
    const int npts = ng_ * sub_;
    // The largest 2 (s - s_i) of any row (build_rows), for the range test below.
    S w = S(0);
    for (int i = 0; i < ng_; ++i)
      if (S(2) * (sg_[i + 1] - sg_[i]) > w) w = S(2) * (sg_[i + 1] - sg_[i]);
    int hint = -1;
    const S inv_sub = S(1) / S(sub_);
    for (int g = 0; g <= npts; ++g) {
      const int gi = g / sub_ < ng_ ? g / sub_ : ng_ - 1;
      // * (1 / sub): exact, sub is 1 or even and at most MaxSub (a power of two for MaxSub <= 4).
      const S sg = g == npts ? length : sg_[gi] + (sg_[gi + 1] - sg_[gi]) * S(g - gi * sub_) * inv_sub;
      const Status st = eval_(*this, sg, pts_[g], hint);
      if (!ok(st)) return fail(st, g / sub_, -1, sg);
      if (!rows_in_range(pts_[g], w)) return fail(Status::NonFiniteInput, g / sub_, -1, sg);
      for (int k = 0; k < N; ++k) {
        const S c = pts_[g].c(k);
        if ((hi_fin_[k] && c > lim.tau_hi(k)) || (lo_fin_[k] && c < lim.tau_lo(k)))
          return fail(Status::Infeasible, g / sub_, detail::make_tag(Limit::Torque, k), sg);
        if (lim.use_motors) {
          const sim::DCMotorParams<S>& m = lim.motor[k];
          using std::abs;
          if (abs(m.R / (m.gear * m.Kt) * c) > m.v_supply)
            return fail(Status::Infeasible, g / sub_, detail::make_tag(Limit::Voltage, k), sg);
        }
      }
    }
    const S x_start = opt.start_speed * opt.start_speed, x_end = opt.end_speed * opt.end_speed;
    Report<S> r = passes(false, x_start, x_end);
    if (!ok(r.status)) return r;
    if (lim.use_motors) {
      for (int i = 0; i <= ng_; ++i) xbar_[i] = xmax_[i];  // the relaxation bounds every feasible x
      for (int p = 0; p < opt.voltage_passes; ++p) {
        for (int i = 0; i <= ng_; ++i) xtan_[i] = x_[i];  // tangent points: the previous profile
        r = passes(true, x_start, x_end);
        if (!ok(r.status)) return r;
      }
    }
    // Ok promises a finite motion at every grid point, where sample() returns the point itself:
    // every coefficient is finite, but a float plan that no torque limit bounds can reach u and
    // x whose a u + b x overflows (timing_fuzz, session 9, campaign seed 13: a float 3-RPS joint
    // path sampled at a grid time with a non-finite tau).
    for (int i = 0; i <= ng_; ++i) {
      const Point& pt = pts_[i * sub_];
      const S u = u_[i < ng_ ? i : ng_ - 1], x = x_[i], sd = sqrt(x);
      const VecN thetadd = pt.dq * u + pt.ddq * x;
      const VecN tau = pt.a * u + pt.b * x + pt.c + arm_.cwiseProduct(thetadd);
      bool finite = pardyn::detail::all_finite(thetadd) && pardyn::detail::all_finite(tau) &&
                    pardyn::detail::all_finite(VecN(pt.dq * sd)) && pardyn::detail::all_finite(VecP(pt.dp * sd)) &&
                    pardyn::detail::all_finite(VecP(pt.dp * u + pt.ddp * x));
      if (finite && lim.use_motors)
        for (int k = 0; k < N; ++k) {
          const sim::DCMotorParams<S>& m = lim.motor[k];
          const S k1 = m.R / (m.gear * m.Kt);
          finite = finite && pardyn::detail::is_finite(k1 * tau(k) + (k1 * m.b * m.gear * m.gear + m.Kt * m.gear) * pt.dq(k) * sd);
        }
      if (!finite) return fail(Status::NonFiniteInput, i < ng_ ? i : ng_ - 1, -1, sg_[i]);
    }
    t_[0] = S(0);
    for (int i = 0; i < ng_; ++i) {
      const S v = sqrt(x_[i]) + sqrt(x_[i + 1]);
      if (!(v > S(0))) return fail(Status::Infeasible, i, -1, s(i));  // stuck at rest
      t_[i + 1] = t_[i] + S(2) * (sg_[i + 1] - sg_[i]) / v;
    }
    if (!pardyn::detail::is_finite(t_[ng_])) return fail(Status::NonFiniteInput);
    return r;
  }

  Point pts_[MaxGrid * MaxSub + 1];
  S knot_s_[MaxKnots] = {};
  S sg_[MaxGrid + 1] = {};
  int nknots_ = 0;
  S x_[MaxGrid + 1] = {}, u_[MaxGrid + 1] = {}, t_[MaxGrid + 1] = {};
  S xmin_[MaxGrid + 1] = {}, xmax_[MaxGrid + 1] = {}, xbar_[MaxGrid + 1] = {}, xtan_[MaxGrid + 1] = {};
  // cache_upper's rows (written by the backward pass before the forward pass reads them).
  S cg_[MaxGrid][kCacheRows], ck_[MaxGrid][kCacheRows];
  int cn_[MaxGrid] = {};
  Lim lim_;
  VecN arm_ = VecN::Zero(), inv_vmax_ = VecN::Zero();  // 1 / the speed limits (0 where none)
  VecP inv_pvmax_ = VecP::Zero();
  bool hi_fin_[N] = {}, lo_fin_[N] = {}, v_fin_[N] = {}, pv_fin_[P] = {}, pa_fin_[P] = {};
  int ng_ = 0, sub_ = 2;
  S xcap_ = S(0);
  const Model* model_ = nullptr;
  const void* path_ = nullptr;
  DynOptions dyn_ = {};
  Status (*eval_)(const TimeOptimal&, S, Point&, int&) = nullptr;
};

}  // namespace timing
}  // namespace pardyn
