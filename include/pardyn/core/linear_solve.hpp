#pragma once
// Fixed-size linear solves with an explicit conditioning test, so that a kernel can
// report Status::Singular instead of dividing by a vanishing pivot.
#include <Eigen/Core>

#include "pardyn/core/math.hpp"
#include "pardyn/core/status.hpp"

namespace pardyn {
namespace detail {

// Inverse of a 3x3 matrix by cofactors. `scaled_det` is det(A) divided by the product of
// the column norms (|.| <= 1, Hadamard), the scale-free volume used as a singularity
// measure; the solve is refused below `min_scaled_det`.
// `norms` is the product of the column norms when the caller knows it (a closed chain's
// links have fixed lengths); otherwise they are computed.
// The determinant and the norms are cubes of the entries: they overflow (or underflow) long
// before the inverse does (a float matrix of entries 1e13 has det 1e39). Where that happens
// the inverse is formed again from U = A diag(1/m), each column divided by its largest entry
// m_j (the columns of one factor can carry different units: the Carpal's G_s has two columns
// of lengths and one of ones), and scaled back: A^-1 = diag(1/m) U^-1. The measure is
// unchanged by column scaling. The well-scaled case, the hot path, is untouched.
template <class S>
PARDYN_COLD Status inverse3_rescaled(const Mat3<S>& A, const S& min_scaled_det, Mat3<S>& inv, S& scaled_det) noexcept;

// The cofactor inverse; Rescale: on a refusal that the cubes' range explains, the retry below.
template <bool Rescale, class S>
PARDYN_INLINE Status inverse3_cofactors(const Mat3<S>& A, const S& min_scaled_det, Mat3<S>& inv, S& scaled_det,
                                        S norms) noexcept {
  // Rows of the inverse are the cross products of column pairs, divided by det(A).
  const S a0 = A(0, 0), a1 = A(1, 0), a2 = A(2, 0), b0 = A(0, 1), b1 = A(1, 1), b2 = A(2, 1), c0 = A(0, 2),
          c1 = A(1, 2), c2 = A(2, 2);
  Mat3<S> cof;
  cof << b1 * c2 - b2 * c1, c1 * a2 - c2 * a1, a1 * b2 - a2 * b1,  //
      b2 * c0 - b0 * c2, c2 * a0 - c0 * a2, a2 * b0 - a0 * b2,     //
      b0 * c1 - b1 * c0, c0 * a1 - c1 * a0, a0 * b1 - a1 * b0;
  const S det = a0 * cof(0, 0) + a1 * cof(1, 0) + a2 * cof(2, 0);
  if (!(norms >= S(0))) norms = A.col(0).norm() * A.col(1).norm() * A.col(2).norm();
  scaled_det = norms > S(0) ? det / norms : S(0);
  if (!(abs_value(scaled_det) >= min_scaled_det) || !(abs_value(det) > S(0))) {
    // Refused by the measure with every quantity in range: a (near-)singular matrix. Otherwise
    // det or the norms left the range (not finite, det flushed to zero): rescale.
    if constexpr (Rescale) {
      if (!(is_finite(det) && is_finite(norms) && norms > S(0) && abs_value(det) > S(0)))
        return inverse3_rescaled(A, min_scaled_det, inv, scaled_det);
    }
    inv.setZero();
    return Status::Singular;
  }
  inv = cof.transpose() * (S(1) / det);  // rows of the inverse are the cofactor columns / det
  // A tiny determinant of tiny columns passes the scale-free test but 1/det overflows.
  if (!all_finite(inv)) {
    if constexpr (Rescale) return inverse3_rescaled(A, min_scaled_det, inv, scaled_det);
    inv.setZero();
    return Status::Singular;
  }
  return Status::Ok;
}

// inverse3's retry on the columns scaled to a largest entry of 1.
template <class S>
PARDYN_COLD Status inverse3_rescaled(const Mat3<S>& A, const S& min_scaled_det, Mat3<S>& inv, S& scaled_det) noexcept {
  Mat3<S> unit;
  Vec3<S> m;
  for (int j = 0; j < 3; ++j) {
    m(j) = S(0);
    for (int i = 0; i < 3; ++i) {
      const S v = abs_value(A(i, j));
      if (v > m(j)) m(j) = v;
    }
    if (!(m(j) > S(0)) || !is_finite(m(j)) || !all_finite(A.col(j))) {
      inv.setZero();
      scaled_det = S(0);
      return Status::Singular;
    }
    unit.col(j) = A.col(j) / m(j);
  }
  const Status st = inverse3_cofactors<false>(unit, min_scaled_det, inv, scaled_det, S(-1));
  if (!ok(st)) return st;
  for (int j = 0; j < 3; ++j) inv.row(j) /= m(j);  // A = U diag(m): A^-1 = diag(1/m) U^-1
  if (!all_finite(inv)) {
    inv.setZero();
    return Status::Singular;
  }
  return Status::Ok;
}

template <class S>
PARDYN_INLINE Status inverse3(const Mat3<S>& A, const S& min_scaled_det, Mat3<S>& inv, S& scaled_det,
                              S norms = S(-1)) noexcept {
  return inverse3_cofactors<true>(A, min_scaled_det, inv, scaled_det, norms);
}

// General fixed-size solve A x = b by LU with partial pivoting, written out so that no
// Eigen blocked kernel (whose workspace code can reference the heap) is linked in. The
// reciprocal pivot ratio min|u_ii| / max|u_ii| is the conditioning test.
template <class S, int N, int M>
Status lu_solve(const Eigen::Matrix<S, N, N>& A, const Eigen::Matrix<S, N, M>& b, const S& min_pivot_ratio,
                Eigen::Matrix<S, N, M>& x) noexcept {
  Eigen::Matrix<S, N, N> LU = A;
  x = b;
  S lo = S(0), hi = S(0);
  for (int k = 0; k < N; ++k) {
    int piv = k;
    S best = abs_value(LU(k, k));
    for (int i = k + 1; i < N; ++i) {
      const S v = abs_value(LU(i, k));
      if (v > best) { best = v; piv = i; }
    }
    if (piv != k) {
      LU.row(k).swap(LU.row(piv));
      x.row(k).swap(x.row(piv));
    }
    if (k == 0 || best < lo) lo = best;
    if (k == 0 || best > hi) hi = best;
    if (!(best > S(0))) break;
    const S inv = S(1) / LU(k, k);
    for (int i = k + 1; i < N; ++i) {
      const S f = LU(i, k) * inv;
      for (int j = k + 1; j < N; ++j) LU(i, j) -= f * LU(k, j);
      for (int c = 0; c < M; ++c) x(i, c) -= f * x(k, c);
    }
  }
  if (!(hi > S(0)) || !(lo >= min_pivot_ratio * hi)) {
    x.setZero();
    return Status::Singular;
  }
  for (int k = N - 1; k >= 0; --k) {
    for (int c = 0; c < M; ++c) {
      S v = x(k, c);
      for (int j = k + 1; j < N; ++j) v -= LU(k, j) * x(j, c);
      x(k, c) = v / LU(k, k);
    }
  }
  // A NaN pivot escapes the min/max test above, and a NaN or huge right-hand side (or a
  // tiny matrix) gives a non-finite x: never return that as Ok.
  if (!all_finite(x)) {
    x.setZero();
    return Status::NonFiniteInput;
  }
  return Status::Ok;
}

// Cholesky factor M = L L^T of a small fixed-size symmetric matrix (the joint space of a
// family, N = kDof), for forward dynamics and its derivatives. The same algorithm as Eigen's LLT
// (column by column, the lower triangle read), written for a compile-time N: at N = 3 Eigen's
// general code cost 206 instructions per factor and solve in the Delta's forward dynamics, these
// loops about 60 (callgrind, docs/performance.md). positive_definite() is false, and the factor
// zero, when a pivot is <= 0 or NaN (Eigen's LLT lets a NaN pivot through to the solve).
template <class S, int N>
class SmallCholesky {
 public:
  SmallCholesky() noexcept = default;
  explicit SmallCholesky(const Eigen::Matrix<S, N, N>& A) noexcept { compute(A); }

  bool compute(const Eigen::Matrix<S, N, N>& A) noexcept {
    using std::sqrt;
    pd_ = false;
    for (int k = 0; k < N; ++k) {
      S d = A(k, k);
      for (int j = 0; j < k; ++j) d -= L_(k, j) * L_(k, j);
      if (!(d > S(0))) {
        L_.setZero();
        inv_diag_.setZero();
        return false;
      }
      L_(k, k) = sqrt(d);
      inv_diag_(k) = S(1) / L_(k, k);
      for (int i = k + 1; i < N; ++i) {
        S v = A(i, k);
        for (int j = 0; j < k; ++j) v -= L_(i, j) * L_(k, j);
        L_(i, k) = v * inv_diag_(k);
      }
    }
    pd_ = true;
    return true;
  }
  bool positive_definite() const noexcept { return pd_; }

  // x = M^-1 b by the two triangular solves, column by column.
  template <int C>
  Eigen::Matrix<S, N, C> solve(const Eigen::Matrix<S, N, C>& b) const noexcept {
    Eigen::Matrix<S, N, C> x;
    for (int c = 0; c < C; ++c) {
      for (int i = 0; i < N; ++i) {  // L y = b
        S v = b(i, c);
        for (int j = 0; j < i; ++j) v -= L_(i, j) * x(j, c);
        x(i, c) = v * inv_diag_(i);
      }
      for (int i = N - 1; i >= 0; --i) {  // L^T x = y
        S v = x(i, c);
        for (int j = i + 1; j < N; ++j) v -= L_(j, i) * x(j, c);
        x(i, c) = v * inv_diag_(i);
      }
    }
    return x;
  }

 private:
  Eigen::Matrix<S, N, N> L_ = Eigen::Matrix<S, N, N>::Zero();
  Eigen::Matrix<S, N, 1> inv_diag_ = Eigen::Matrix<S, N, 1>::Zero();
  bool pd_ = false;
};

}  // namespace detail
}  // namespace pardyn
