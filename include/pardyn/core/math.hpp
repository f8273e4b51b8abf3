#pragma once
// Small fixed-size helpers shared by every robot family. Generic in the scalar: the
// functions below use unqualified calls after `using std::...` so that autodiff scalars
// are found by argument-dependent lookup.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <cmath>

// Small helpers on the hot path are forced inline: at -O2 GCC otherwise keeps some as calls.
#if defined(__GNUC__) || defined(__clang__)
#define PARDYN_INLINE inline __attribute__((always_inline))
#else
#define PARDYN_INLINE inline
#endif
// A rare recovery path kept out of line, so that the hot path it guards stays small. For
// function templates only (no `inline`: GCC refuses inline together with noinline).
#if defined(__GNUC__) || defined(__clang__)
#define PARDYN_COLD __attribute__((noinline, cold))
#else
#define PARDYN_COLD
#endif

namespace pardyn {

template <class S> using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S> using Mat3 = Eigen::Matrix<S, 3, 3>;

// Input vectors of a kernel are taken as In3<S> so that the scalar is deduced from the
// model alone and callers may pass Eigen expressions (Vec3d::Zero(), a + b, ...).
template <class T> struct NonDeduced { using type = T; };
template <class S> using In3 = typename NonDeduced<Vec3<S>>::type;

namespace detail {

// True when x is finite: x - x is 0 for every finite x and NaN for NaN and +-inf. Works
// for any Eigen scalar; meaningless under -ffast-math, which pardyn does not support.
template <class S> bool is_finite(const S& x) noexcept { return (x - x) == S(0); }

// True when every coefficient is finite. The differences x - x are summed and tested once
// (a sum of zeros is zero, one NaN makes it NaN): two instructions per coefficient instead
// of a compare and a branch-free select each, on the hot path of every kernel.
template <class Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& v) noexcept {
  using S = typename Derived::Scalar;
  S zeros = S(0);
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const S x = v.derived().coeff(i);
    zeros += x - x;
  }
  return zeros == S(0);
}

template <class S> S abs_value(const S& x) noexcept { using std::abs; return abs(x); }

template <class S> S square(const S& x) noexcept { return x * x; }

// A robot's length precision: 64 eps of its largest length. A kinematic length at or under it
// is below what the scalar resolves beside the others (every family's create refuses it:
// delta/params.hpp, rps3/params.hpp, carpal/params.hpp; docs/robustness.md).
template <class S> S length_precision_of(const S& largest) noexcept {
  return S(64) * S(Eigen::NumTraits<S>::epsilon()) * largest;
}

// Skew-symmetric cross-product matrix: skew(a) * b == a.cross(b).
template <class S> Mat3<S> skew(const Vec3<S>& a) noexcept {
  Mat3<S> m;
  m << S(0), -a.z(), a.y(), a.z(), S(0), -a.x(), -a.y(), a.x(), S(0);
  return m;
}

}  // namespace detail
}  // namespace pardyn
