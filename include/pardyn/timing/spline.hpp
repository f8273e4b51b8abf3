#pragma once
// A geometric path through samples: the natural C2 cubic spline (zero curvature at the ends)
// through the points, parameterized by arc length. The knots start at the cumulative chord
// lengths; each refinement replaces every knot spacing by the arc length of its segment
// (5-point Gauss-Legendre of |y'|) and refits, so that the parameter is arc length at the
// knots to within the quadrature (docs/timing.md, "Path"). Allocation-free: at most MaxSamples
// points of dimension Dim.
#include <Eigen/Core>
#include <cmath>

#include "pardyn/core/math.hpp"
#include "pardyn/timing/status.hpp"

namespace pardyn {
namespace timing {

template <class S, int Dim, int MaxSamples>
class CubicPath {
  static_assert(MaxSamples >= 2, "a path needs at least two samples");

 public:
  using Point = Eigen::Matrix<S, Dim, 1>;
  static constexpr int kDim = Dim;
  static constexpr int kMaxSamples = MaxSamples;

  // points: count samples, row-major (sample k at points[k * Dim + d]). arc_refinements: how many
  // times the knots are re-spaced by arc length (0: chord length).
  Status fit(const S* points, int count, int arc_refinements = 2) noexcept {
    n_ = 0;
    if (points == nullptr || count < 2) return Status::EmptyPath;
    if (count > MaxSamples) return Status::InvalidParameters;
    for (int k = 0; k < count; ++k)
      for (int d = 0; d < Dim; ++d) {
        y_(d, k) = points[k * Dim + d];
        if (!pardyn::detail::is_finite(y_(d, k))) return Status::NonFiniteInput;
      }
    t_[0] = S(0);
    bool any = false;
    for (int k = 1; k < count; ++k) {
      // stableNorm: the squares of a chord overflow float above ~1e19 m and underflow below
      // ~1e-19 m; a path is fitted at any size (chords of dy, O(1), need no care).
      const S h = (y_.col(k) - y_.col(k - 1)).stableNorm();
      if (!(h > S(0))) return Status::NonMonotonePath;  // a repeated sample: no direction there
      if (!pardyn::detail::is_finite(h)) return Status::NonFiniteInput;
      // A chord whose reciprocal overflows (subnormal: below ~1e-38 m in float) is a repeat at
      // the scalar's resolution: evaluate divides by it (timing_fuzz: a float path of 2.3e-41 m
      // gave NaN).
      if (!pardyn::detail::is_finite(S(1) / h)) return Status::NonMonotonePath;
      t_[k] = t_[k - 1] + h;
      any = true;
    }
    if (!any) return Status::EmptyPath;
    n_ = count;
    solve();
    for (int it = 0; it < arc_refinements; ++it) {
      S acc = S(0);
      S next[MaxSamples];
      next[0] = S(0);
      for (int k = 0; k + 1 < n_; ++k) {
        acc += segment_length(k);
        next[k + 1] = acc;
      }
      for (int k = 1; k < n_; ++k)
        if (!(next[k] > next[k - 1]) || !pardyn::detail::is_finite(S(1) / (next[k] - next[k - 1]))) {
          n_ = 0;
          return Status::NonMonotonePath;
        }
      for (int k = 0; k < n_; ++k) t_[k] = next[k];
      solve();
    }
    if (!pardyn::detail::is_finite(t_[n_ - 1]) || !pardyn::detail::all_finite(m_.leftCols(n_))) {
      n_ = 0;
      return Status::NonFiniteInput;
    }
    return Status::Ok;
  }

  int size() const noexcept { return n_; }
  S length() const noexcept { return n_ > 0 ? t_[n_ - 1] : S(0); }
  S knot(int k) const noexcept { return t_[k]; }
  Point sample(int k) const noexcept { return y_.col(k); }

  // y(s), y'(s), y''(s); s is clamped to [0, length()]; zero for a NaN s or an empty path.
  void evaluate(S s, Point& y, Point& dy, Point& ddy) const noexcept {
    int hint = -1;
    evaluate(s, y, dy, ddy, hint);
  }
  // The same, with a cursor for points evaluated in order (the planner's grid): `hint` is the
  // segment of the previous call (any value: none), updated. The segment is the binary
  // search's, found in O(1) when s is in the hint's segment or the next: the search's
  // unpredictable branches took 8 % of a Delta plan's time for 5 % of its instructions.
  void evaluate(S s, Point& y, Point& dy, Point& ddy, int& hint) const noexcept {
    if (n_ < 2 || !(s == s)) { y.setZero(); dy.setZero(); ddy.setZero(); return; }
    if (s < S(0)) s = S(0);
    if (s > t_[n_ - 1]) s = t_[n_ - 1];
    const int k = segment(s, hint);
    hint = k;
    const S h = t_[k + 1] - t_[k], ih = inv_h_[k];  // 1 / h, formed by fit (a division on the critical path)
    // In the segment's own coordinates a = (t_{k+1} - s) / h, b = (s - t_k) / h in [0, 1]:
    // the textbook form's A^3 / h (A = a h, a length cubed) overflowed float for a path longer
    // than ~1e13 (timing_fuzz), and M h is the size of a length.
    const S a = (t_[k + 1] - s) * ih, b = (s - t_[k]) * ih;
    const auto Mk = m_.col(k), Mk1 = m_.col(k + 1);
    const auto yk = y_.col(k), yk1 = y_.col(k + 1);
    const Point Mkh = Mk * h, Mk1h = Mk1 * h;
    y = yk * a + yk1 * b + (Mkh * (a * a * a - a) + Mk1h * (b * b * b - b)) * (h / S(6));
    dy = (yk1 - yk) * ih + (Mk1h * (S(3) * b * b - S(1)) - Mkh * (S(3) * a * a - S(1))) / S(6);
    ddy = Mk * a + Mk1 * b;
  }

 private:
  // Whether k is the segment of s: the largest k <= n - 2 with t_k <= s (the binary search's).
  bool is_segment(int k, S s) const noexcept {
    return k >= 0 && k + 1 < n_ && t_[k] <= s && (k + 2 == n_ || s < t_[k + 1]);
  }
  // Segment k with t_k <= s <= t_{k+1}: the hint or the one after it, else a binary search.
  int segment(S s, int hint) const noexcept {
    if (is_segment(hint, s)) return hint;
    if (is_segment(hint + 1, s)) return hint + 1;
    int lo = 0, hi = n_ - 1;
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      if (t_[mid] <= s) lo = mid; else hi = mid;
    }
    return lo;
  }

  // Natural spline second derivatives M: tridiagonal system (Thomas algorithm), M_0 = M_{n-1} = 0.
  void solve() noexcept {
    for (int k = 0; k + 1 < n_; ++k) inv_h_[k] = S(1) / (t_[k + 1] - t_[k]);
    m_.col(0).setZero();
    m_.col(n_ - 1).setZero();
    if (n_ == 2) return;
    S cp[MaxSamples];
    for (int k = 1; k + 1 < n_; ++k) {
      const S h0 = t_[k] - t_[k - 1], h1 = t_[k + 1] - t_[k];
      const Point r = ((y_.col(k + 1) - y_.col(k)) / h1 - (y_.col(k) - y_.col(k - 1)) / h0) * S(6);
      S diag = S(2) * (h0 + h1);
      Point rhs = r;
      if (k > 1) {
        diag -= h0 * cp[k - 1];
        rhs -= m_.col(k - 1) * h0;
      }
      cp[k] = h1 / diag;
      m_.col(k) = rhs / diag;  // forward sweep: m_ holds the modified right-hand side
    }
    for (int k = n_ - 3; k >= 1; --k) m_.col(k) -= m_.col(k + 1) * cp[k];
  }

  S segment_length(int k) const noexcept {
    using std::sqrt;
    // 5-point Gauss-Legendre on [t_k, t_{k+1}].
    const S x[5] = {S(0), S(-0.5384693101056831), S(0.5384693101056831), S(-0.9061798459386640), S(0.9061798459386640)};
    const S w[5] = {S(0.5688888888888889), S(0.4786286704993665), S(0.4786286704993665), S(0.2369268850561891),
                    S(0.2369268850561891)};
    const S a = t_[k], b = t_[k + 1], half = (b - a) / S(2), mid = (a + b) / S(2);
    S sum = S(0);
    Point y, dy, ddy;
    for (int j = 0; j < 5; ++j) {
      evaluate(mid + half * x[j], y, dy, ddy);
      sum += w[j] * dy.norm();
    }
    return sum * half;
  }

  Eigen::Matrix<S, Dim, MaxSamples> y_ = Eigen::Matrix<S, Dim, MaxSamples>::Zero();
  Eigen::Matrix<S, Dim, MaxSamples> m_ = Eigen::Matrix<S, Dim, MaxSamples>::Zero();
  S t_[MaxSamples] = {};
  S inv_h_[MaxSamples] = {};  // 1 / (t_{k+1} - t_k), formed by solve() for the current knots
  int n_ = 0;
};

}  // namespace timing
}  // namespace pardyn
