#pragma once
// The two-variable LPs of TOPP-RA, solved exactly. Every constraint of one grid interval is a
// row alpha u + beta x <= gamma in u = sdd (constant over the interval) and x = sd^2 at the
// interval's start. Eliminating u, the rows with alpha != 0 bound u between
//   L(x) = max_{alpha<0} (gamma - beta x) / alpha   (convex, piecewise linear) and
//   U(x) = min_{alpha>0} (gamma - beta x) / alpha   (concave),
// the rows with alpha = 0 bound x directly, and x is feasible iff phi(x) = U(x) - L(x) >= 0,
// phi concave. The largest feasible x is the rightmost root of phi (or the x bound): Newton's
// method on a concave piecewise-linear function started to the right of the root steps
// monotonically onto it and stops after finitely many steps (each step changes the active pair
// of rows); its iterate is always >= the root, so an increasing phi there proves infeasibility.
// The smallest x likewise from the left. O(rows) per step, typically 1-3 steps (docs/timing.md).
#include <cmath>
#include <limits>

#include "pardyn/timing/status.hpp"

namespace pardyn {
namespace timing {
namespace detail {

template <class S>
struct Row {
  S alpha, beta, gamma;
  S g, k;   // alpha != 0: the bound on u is g - k x (gamma / alpha, beta / alpha: divided once)
  int tag;  // int(Limit) * 16 + actuator / coordinate
  S ascale;  // magnitude of the terms that formed alpha (see RowSet::add)
};

inline int make_tag(Limit l, int index) noexcept { return static_cast<int>(l) * 16 + index; }
inline Limit tag_limit(int tag) noexcept { return static_cast<Limit>(tag / 16); }
inline int tag_index(int tag) noexcept { return tag % 16; }

// Bounds = false (RawRows): the rows as kept, without their bounds g, k on u (no division): the
// points' rows that only enter build_rows's Bernstein combinations.
template <class S, int Max, bool Bounds = true>
struct RowSet {
  Row<S> r[Max];
  int n = 0;
  void clear() noexcept { n = 0; }
  // ascale: the magnitude of the terms whose sum is alpha (|A| + |d2 B| for a point's row, the
  // combination's for a Bernstein row; default |alpha|). An alpha within rounding of zero
  // relative to it is zero: kept, its row would bound u by g - k x with k = beta / alpha of
  // ~1e98, whose two terms cancel at the x it allows (timing_fuzz, session 5: a Bernstein row of
  // alpha 1.6e-14 from terms of 30 gave U(x) = -2 from 7e15 - 7e15, and the LP took an
  // infeasible x for feasible). With alpha = 0 it is the x bound beta x <= gamma it really is.
  void add(S alpha, S beta, S gamma, int tag, S ascale = S(-1)) noexcept {
    if (n >= Max) return;
    using std::abs;
    if (!(ascale >= S(0))) ascale = abs(alpha);
    if (abs(alpha) <= S(32) * std::numeric_limits<S>::epsilon() * ascale) alpha = S(0);
    const bool a0 = !Bounds || alpha == S(0);
    r[n++] = Row<S>{alpha, beta, gamma, a0 ? S(0) : gamma / alpha, a0 ? S(0) : beta / alpha, tag, ascale};
  }
};
template <class S, int Max>
using RawRows = RowSet<S, Max, false>;

// A row's bound u = g - k x (computed by the caller) whose rounding, tol (|g| + |k x|), is more
// than 2^-12 of it: its terms nearly cancel at x. The LP (extreme_x) takes x for feasible to the
// rounding of its two active rows, so such an upper bound may lie below the lower bound L(x) by
// a visible fraction of u; the forward pass then shares the gap (greedy_u in topp.hpp).
// timing_fuzz: session 11, seed 19 (a swamped voltage row, terms 3e-12, bound -2e-19); session
// 12, seed 22 (a float Carpal torque row with terms 6.6e4 and a bound of -36.66, 0.0024 below a
// well-conditioned torque row's L: the plan broke tau_hi by 2.3 %).
template <class S>
inline bool bound_is_ill_conditioned(S bound, S g, S kx, S tol) noexcept {
  using std::abs;
  return abs(bound) <= S(4096) * tol * (abs(g) + abs(kx));
}

template <class S>
struct URange {
  S lo, hi;
  int jlo = -1, jhi = -1;
};

// The u-interval [L(x), U(x)] of the rows with alpha != 0, with the active rows.
template <class S, int Max>
URange<S> u_range(const RowSet<S, Max>& rs, S x) noexcept {
  URange<S> out{-std::numeric_limits<S>::infinity(), std::numeric_limits<S>::infinity()};
  for (int j = 0; j < rs.n; ++j) {
    const Row<S>& r = rs.r[j];
    const S v = r.g - r.k * x;
    if (r.alpha > S(0)) {
      if (v < out.hi) { out.hi = v; out.jhi = j; }
    } else if (r.alpha < S(0)) {
      if (v > out.lo) { out.lo = v; out.jlo = j; }
    }
  }
  return out;
}

template <class S>
struct XBounds {
  S lo, hi;
  int tag = -1;  // the row that empties them
  bool feasible = true;
};

// The x-interval of the rows with alpha = 0 intersected with [lo, hi].
template <class S, int Max>
XBounds<S> x_bounds(const RowSet<S, Max>& rs, S lo, S hi, S tol) noexcept {
  XBounds<S> b{lo, hi};
  for (int j = 0; j < rs.n; ++j) {
    const Row<S>& r = rs.r[j];
    if (r.alpha != S(0)) continue;
    if (r.beta > S(0)) {
      const S v = r.gamma / r.beta;
      if (v < b.hi) { b.hi = v; if (b.hi < b.lo) b.tag = r.tag; }
    } else if (r.beta < S(0)) {
      const S v = r.gamma / r.beta;
      if (v > b.lo) { b.lo = v; if (b.hi < b.lo) b.tag = r.tag; }
    } else if (r.gamma < -tol) {
      b.feasible = false;
      b.tag = r.tag;
      return b;
    }
  }
  if (b.hi < b.lo) {
    if (b.hi >= b.lo - tol * (S(1) + b.lo)) b.hi = b.lo;  // rounding: a point interval
    else b.feasible = false;
  }
  return b;
}

template <class S>
struct LPResult {
  bool feasible = false;
  bool converged = true;
  S x = S(0);
  int tag = -1;  // a row that blocks, when infeasible
};

// The row to blame of a failing pair: a torque or voltage row first.
template <class S, int Max>
int blame(const RowSet<S, Max>& rs, int j, int k) noexcept {
  const int tj = j >= 0 ? rs.r[j].tag : -1, tk = k >= 0 ? rs.r[k].tag : -1;
  auto physical = [](int t) { return t >= 0 && (tag_limit(t) == Limit::Torque || tag_limit(t) == Limit::Voltage); };
  if (physical(tj)) return tj;
  if (physical(tk)) return tk;
  if (tj >= 0 && tag_limit(tj) != Limit::Reach) return tj;
  return tk >= 0 ? tk : tj;
}

// Largest (maximize = true) or smallest x in [b.lo, b.hi] with L(x) <= U(x). `guess` (maximize
// only; NaN: none), e.g. the neighbouring interval's answer, warm-starts Newton: the two rows
// active at the guess are supporting lines of the concave phi (each line of U's minimum lies
// above U, each of L's maximum below L), so where they decrease their root is >= the rightmost
// root of phi and Newton may start there, whether the guess was feasible or not.
template <class S, int Max>
LPResult<S> extreme_x(const RowSet<S, Max>& rs, const XBounds<S>& b, bool maximize, S tol,
                      S guess = std::numeric_limits<S>::quiet_NaN()) noexcept {
  using std::abs;
  LPResult<S> res;
  if (!b.feasible) { res.tag = b.tag; return res; }
  S x = maximize ? b.hi : b.lo;
  if (maximize && guess > b.lo && guess < b.hi) {
    const URange<S> ug = u_range(rs, guess);
    if (ug.jlo >= 0 && ug.jhi >= 0) {
      const Row<S>& rl = rs.r[ug.jlo];
      const Row<S>& rh = rs.r[ug.jhi];
      const S sigma = rl.k - rh.k;
      if (sigma < S(0)) {
        const S x1 = (rl.g - rh.g) / sigma;
        if (x1 > b.lo && x1 < x) x = x1;  // >= the rightmost root; else the cold start
      }
    }
  }
  const S edge = maximize ? b.lo : b.hi;
  for (int it = 0; it < 2 * rs.n + 8; ++it) {
    const URange<S> ur = u_range(rs, x);
    const S phi = ur.hi - ur.lo;
    // Feasible (also when a side is unbounded) up to the rounding of the two bounds, g - k x
    // each: relative to their terms, not to 1 + |u| (an absolute 64 eps of u accepted a float
    // plan whose u of 1e-7 broke a path-acceleration limit 6-fold; timing_fuzz, session 5). A
    // root that rounding hides from it ends in the no-progress test below.
    S scale = abs(ur.lo) + abs(ur.hi);
    if (ur.jlo >= 0 && ur.jhi >= 0) {
      const Row<S>& a = rs.r[ur.jlo];
      const Row<S>& c = rs.r[ur.jhi];
      scale = abs(a.g) + abs(a.k * x) + abs(c.g) + abs(c.k * x);
    }
    if (!(phi < -tol * scale)) {
      res.feasible = true;
      res.x = x;
      return res;
    }
    const Row<S>& rl = rs.r[ur.jlo];
    const Row<S>& rh = rs.r[ur.jhi];
    // phi near x: (gamma_h - beta_h x)/alpha_h - (gamma_l - beta_l x)/alpha_l, of slope sigma;
    // its root straight from the two lines (not x - phi / sigma: no cancellation from a far x).
    const S sigma = rl.k - rh.k;
    const bool wrong_way = maximize ? !(sigma < S(0)) : !(sigma > S(0));
    S xn = (rl.g - rh.g) / sigma;
    const bool past_edge = maximize ? xn < edge : xn > edge;
    if (wrong_way || (past_edge && x == edge)) { res.tag = blame(rs, ur.jlo, ur.jhi); return res; }
    if (past_edge) xn = edge;
    if (maximize ? !(xn < x) : !(xn > x)) {  // no progress: x is the root to rounding
      res.feasible = true;
      res.x = x;
      return res;
    }
    x = xn;
  }
  res.converged = false;
  return res;
}

}  // namespace detail
}  // namespace timing
}  // namespace pardyn
