#pragma once
// A forward-mode dual number x = v + d eps (eps^2 = 0), nestable: Dual<Dual<S>> carries two
// independent infinitesimals and their product, enough for the mixed second derivatives
// of Lagrange's equations (carpal/lagrange.hpp). Fixed size, no heap, noexcept.
// DualVec<T, N> below carries N infinitesimals at once (x = v + sum_k d_k eps_k, eps_j eps_k = 0):
// one pass through a kernel gives N directional derivatives with the value computed once, which is
// how core/derivatives.hpp differentiates the joint-space kernels (docs/derivatives.md).
#include <Eigen/Core>
#include <cmath>
#include <type_traits>

namespace pardyn {

template <class T>
struct Dual {
  T v = T(0);  // value
  T d = T(0);  // derivative along eps

  Dual() noexcept = default;
  Dual(const T& value) noexcept : v(value), d(T(0)) {}  // NOLINT: implicit lift of constants
  Dual(const T& value, const T& deriv) noexcept : v(value), d(deriv) {}
  template <class A, class = std::enable_if_t<std::is_arithmetic<A>::value && !std::is_same<A, T>::value>>
  explicit Dual(const A& a) noexcept : v(T(a)), d(T(0)) {}

  Dual& operator+=(const Dual& o) noexcept { v += o.v; d += o.d; return *this; }
  Dual& operator-=(const Dual& o) noexcept { v -= o.v; d -= o.d; return *this; }
  Dual& operator*=(const Dual& o) noexcept { d = d * o.v + v * o.d; v *= o.v; return *this; }
  Dual& operator/=(const Dual& o) noexcept { *this = *this / o; return *this; }
  friend Dual operator+(const Dual& a, const Dual& b) noexcept { return Dual(a.v + b.v, a.d + b.d); }
  friend Dual operator-(const Dual& a, const Dual& b) noexcept { return Dual(a.v - b.v, a.d - b.d); }
  friend Dual operator-(const Dual& a) noexcept { return Dual(-a.v, -a.d); }
  friend Dual operator+(const Dual& a) noexcept { return a; }
  friend Dual operator*(const Dual& a, const Dual& b) noexcept { return Dual(a.v * b.v, a.d * b.v + a.v * b.d); }
  friend Dual operator/(const Dual& a, const Dual& b) noexcept {
    const T inv = T(1) / b.v;
    return Dual(a.v * inv, (a.d - a.v * inv * b.d) * inv);
  }
  friend bool operator<(const Dual& a, const Dual& b) noexcept { return a.v < b.v; }
  friend bool operator>(const Dual& a, const Dual& b) noexcept { return a.v > b.v; }
  friend bool operator<=(const Dual& a, const Dual& b) noexcept { return a.v <= b.v; }
  friend bool operator>=(const Dual& a, const Dual& b) noexcept { return a.v >= b.v; }
  friend bool operator==(const Dual& a, const Dual& b) noexcept { return a.v == b.v && a.d == b.d; }
  friend bool operator!=(const Dual& a, const Dual& b) noexcept { return !(a == b); }

  friend Dual sqrt(const Dual& a) noexcept {
    using std::sqrt;
    const T r = sqrt(a.v);
    return Dual(r, a.d / (T(2) * r));
  }
  friend Dual sin(const Dual& a) noexcept {
    using std::cos;
    using std::sin;
    return Dual(sin(a.v), cos(a.v) * a.d);
  }
  friend Dual cos(const Dual& a) noexcept {
    using std::cos;
    using std::sin;
    return Dual(cos(a.v), -(sin(a.v) * a.d));
  }
  friend Dual abs(const Dual& a) noexcept { return a.v < T(0) ? -a : a; }
  friend Dual atan(const Dual& a) noexcept {
    using std::atan;
    return Dual(atan(a.v), a.d / (T(1) + a.v * a.v));
  }
  friend Dual atan2(const Dual& y, const Dual& x) noexcept {
    using std::atan2;
    const T r2 = x.v * x.v + y.v * y.v;
    return Dual(atan2(y.v, x.v), (x.v * y.d - y.v * x.d) / r2);
  }
};

// Value of any (possibly nested) dual number.
template <class T> inline const T& dual_value(const T& x) noexcept { return x; }
template <class T> inline auto dual_value(const Dual<T>& x) noexcept -> decltype(dual_value(x.v)) { return dual_value(x.v); }


// N first-order infinitesimals sharing one value. Comparisons (branches of a kernel) look at
// the value only, as for Dual.
template <class T, int N>
struct DualVec {
  T v = T(0);
  T d[N] = {};

  DualVec() noexcept = default;
  DualVec(const T& value) noexcept : v(value) {}  // NOLINT: implicit lift of constants
  template <class A, class = std::enable_if_t<std::is_arithmetic<A>::value && !std::is_same<A, T>::value>>
  explicit DualVec(const A& a) noexcept : v(T(a)) {}
  // value + 1 eps_k
  static DualVec variable(const T& value, int k) noexcept {
    DualVec x(value);
    x.d[k] = T(1);
    return x;
  }

  DualVec& operator+=(const DualVec& o) noexcept {
    v += o.v;
    for (int k = 0; k < N; ++k) d[k] += o.d[k];
    return *this;
  }
  DualVec& operator-=(const DualVec& o) noexcept {
    v -= o.v;
    for (int k = 0; k < N; ++k) d[k] -= o.d[k];
    return *this;
  }
  DualVec& operator*=(const DualVec& o) noexcept { *this = *this * o; return *this; }
  DualVec& operator/=(const DualVec& o) noexcept { *this = *this / o; return *this; }
  friend DualVec operator+(const DualVec& a, const DualVec& b) noexcept { DualVec r = a; r += b; return r; }
  friend DualVec operator-(const DualVec& a, const DualVec& b) noexcept { DualVec r = a; r -= b; return r; }
  friend DualVec operator-(const DualVec& a) noexcept {
    DualVec r;
    r.v = -a.v;
    for (int k = 0; k < N; ++k) r.d[k] = -a.d[k];
    return r;
  }
  friend DualVec operator+(const DualVec& a) noexcept { return a; }
  friend DualVec operator*(const DualVec& a, const DualVec& b) noexcept {
    DualVec r;
    r.v = a.v * b.v;
    for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
    return r;
  }
  friend DualVec operator/(const DualVec& a, const DualVec& b) noexcept {
    const T inv = T(1) / b.v;
    DualVec r;
    r.v = a.v * inv;
    for (int k = 0; k < N; ++k) r.d[k] = (a.d[k] - r.v * b.d[k]) * inv;
    return r;
  }
  friend bool operator<(const DualVec& a, const DualVec& b) noexcept { return a.v < b.v; }
  friend bool operator>(const DualVec& a, const DualVec& b) noexcept { return a.v > b.v; }
  friend bool operator<=(const DualVec& a, const DualVec& b) noexcept { return a.v <= b.v; }
  friend bool operator>=(const DualVec& a, const DualVec& b) noexcept { return a.v >= b.v; }
  friend bool operator==(const DualVec& a, const DualVec& b) noexcept {
    bool same = a.v == b.v;
    for (int k = 0; k < N; ++k) same = same && a.d[k] == b.d[k];
    return same;
  }
  friend bool operator!=(const DualVec& a, const DualVec& b) noexcept { return !(a == b); }

  // f(v) + f'(v) d
  friend DualVec chain(const T& f, const T& df, const DualVec& a) noexcept {
    DualVec r;
    r.v = f;
    for (int k = 0; k < N; ++k) r.d[k] = df * a.d[k];
    return r;
  }
  friend DualVec sqrt(const DualVec& a) noexcept {
    using std::sqrt;
    const T r = sqrt(a.v);
    return chain(r, T(1) / (T(2) * r), a);
  }
  friend DualVec sin(const DualVec& a) noexcept {
    using std::cos;
    using std::sin;
    return chain(sin(a.v), cos(a.v), a);
  }
  friend DualVec cos(const DualVec& a) noexcept {
    using std::cos;
    using std::sin;
    return chain(cos(a.v), -sin(a.v), a);
  }
  friend DualVec abs(const DualVec& a) noexcept { return a.v < T(0) ? -a : a; }
  friend DualVec atan(const DualVec& a) noexcept {
    using std::atan;
    return chain(atan(a.v), T(1) / (T(1) + a.v * a.v), a);
  }
  friend DualVec atan2(const DualVec& y, const DualVec& x) noexcept {
    using std::atan2;
    const T inv_r2 = T(1) / (x.v * x.v + y.v * y.v);
    DualVec r;
    r.v = atan2(y.v, x.v);
    for (int k = 0; k < N; ++k) r.d[k] = (x.v * y.d[k] - y.v * x.d[k]) * inv_r2;
    return r;
  }
};

template <class T, int N> inline auto dual_value(const DualVec<T, N>& x) noexcept -> decltype(dual_value(x.v)) { return dual_value(x.v); }
}  // namespace pardyn

namespace Eigen {
template <class T>
struct NumTraits<pardyn::Dual<T>> : GenericNumTraits<pardyn::Dual<T>> {
  using Real = pardyn::Dual<T>;
  using NonInteger = pardyn::Dual<T>;
  using Literal = pardyn::Dual<T>;
  using Nested = pardyn::Dual<T>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = 2 * NumTraits<T>::ReadCost,
    AddCost = 2 * NumTraits<T>::AddCost,
    MulCost = 3 * NumTraits<T>::MulCost + NumTraits<T>::AddCost,
  };
  static Real epsilon() noexcept { return Real(NumTraits<T>::epsilon()); }
  static Real dummy_precision() noexcept { return Real(NumTraits<T>::dummy_precision()); }
  static Real highest() noexcept { return Real(NumTraits<T>::highest()); }
  static Real lowest() noexcept { return Real(NumTraits<T>::lowest()); }
  static int digits10() noexcept { return NumTraits<T>::digits10(); }
};
template <class T, int N>
struct NumTraits<pardyn::DualVec<T, N>> : GenericNumTraits<pardyn::DualVec<T, N>> {
  using Real = pardyn::DualVec<T, N>;
  using NonInteger = pardyn::DualVec<T, N>;
  using Literal = pardyn::DualVec<T, N>;
  using Nested = pardyn::DualVec<T, N>;
  enum {
    IsComplex = 0,
    IsInteger = 0,
    IsSigned = 1,
    RequireInitialization = 1,
    ReadCost = (N + 1) * NumTraits<T>::ReadCost,
    AddCost = (N + 1) * NumTraits<T>::AddCost,
    MulCost = (2 * N + 1) * NumTraits<T>::MulCost + N * NumTraits<T>::AddCost,
  };
  static Real epsilon() noexcept { return Real(NumTraits<T>::epsilon()); }
  static Real dummy_precision() noexcept { return Real(NumTraits<T>::dummy_precision()); }
  static Real highest() noexcept { return Real(NumTraits<T>::highest()); }
  static Real lowest() noexcept { return Real(NumTraits<T>::lowest()); }
  static int digits10() noexcept { return NumTraits<T>::digits10(); }
};
}  // namespace Eigen
