#pragma once
// Pieces every family's dynamic regressor shares (docs/identification.md): the bit mask that
// names the parameters from_parameters() cannot map onto a model, the actuators' friction
// columns, the per-leg helpers of from_parameters() and the "unchanged" test that makes from_parameters(parameters(m), m) exact.
#include <cstdint>

#include "pardyn/core/math.hpp"
#include "pardyn/core/status.hpp"

namespace pardyn {

// Bit i set: standard parameter i does not map onto the model (every family has < 64).
using ParameterMask = std::uint64_t;

constexpr ParameterMask parameter_bit(int i) noexcept { return ParameterMask(1) << i; }

namespace detail {

// sign(x) with sign(0) = 0: the Coulomb column of a joint at rest is zero.
template <class S> PARDYN_INLINE S coulomb_sign(const S& x) noexcept {
  return x > S(0) ? S(1) : (x < S(0) ? S(-1) : S(0));
}

// Per actuator j: viscous (qd_j), Coulomb (sign qd_j) and offset (1) columns in row j, at
// columns begin + 3 j, +1, +2. Y must be zero there already.
template <class S, class Derived>
PARDYN_INLINE void friction_columns(const Vec3<S>& qd, int begin, Eigen::MatrixBase<Derived>& Y) noexcept {
  for (int j = 0; j < 3; ++j) {
    Y(j, begin + 3 * j) = qd(j);
    Y(j, begin + 3 * j + 1) = coulomb_sign(qd(j));
    Y(j, begin + 3 * j + 2) = S(1);
  }
}

// Friction entries map onto no model (the kernels carry none): mark the nonzero ones.
template <class S, class Derived>
ParameterMask nonzero_friction(const Eigen::MatrixBase<Derived>& pi, int begin) noexcept {
  ParameterMask bad = 0;
  for (int k = begin; k < begin + 9; ++k)
    if (!(pi(k) == S(0))) bad |= parameter_bit(k);
  return bad;
}

// Three per-leg values of one kind that the symmetric model stores once: their common value
// when they agree (exactly for rel_tol = 0, else within rel_tol of the largest, then their
// mean); false when they differ.
template <class S>
bool common_value(const S& a, const S& b, const S& c, const S& rel_tol, S& out) noexcept {
  if (a == b && b == c) { out = a; return is_finite(a); }
  const S scale = abs_value(a) > abs_value(b) ? (abs_value(a) > abs_value(c) ? abs_value(a) : abs_value(c))
                                              : (abs_value(b) > abs_value(c) ? abs_value(b) : abs_value(c));
  const S tol = rel_tol * scale;
  const bool close = abs_value(a - b) <= tol && abs_value(b - c) <= tol && abs_value(a - c) <= tol;
  out = (a + b + c) / S(3);
  return close && is_finite(out);
}

// Bits of per-leg parameter `kind` of all three legs, for the layout every family's
// standard vector uses: leg i's parameters at LegParams * i + kind.
template <int LegParams> constexpr ParameterMask leg_bits(int kind) noexcept {
  return parameter_bit(kind) | parameter_bit(LegParams + kind) | parameter_bit(2 * LegParams + kind);
}

// The first test of every from_parameters(): true for a finite vector; otherwise false with
// the bits of the non-finite entries in *unmapped. *unmapped is cleared either way.
template <class S, int P>
bool finite_parameters(const Eigen::Matrix<S, P, 1>& pi, ParameterMask* unmapped) noexcept {
  if (unmapped) *unmapped = 0;
  if (all_finite(pi)) return true;
  if (unmapped)
    for (int k = 0; k < P; ++k)
      if (!is_finite(pi(k))) *unmapped |= parameter_bit(k);
  return false;
}

// The end of every parameters(): a valid model's parameters are products of its values
// (m c, I + m c^2, ...), which can overflow where the values do not; such a vector is zeroed
// and NonFiniteInput.
template <class S, int P>
Status finite_parameters_or_zero(Eigen::Matrix<S, P, 1>& pi) noexcept {
  if (all_finite(pi)) return Status::Ok;
  pi.setZero();
  return Status::NonFiniteInput;
}

// The end of every from_parameters(): the model of the values q, where the family's create()
// accepts them and their standard parameters (the family's parameters(), found by argument-
// dependent lookup, into a ParameterVector) do not overflow (finite values can still make
// m c^2 overflow: a tiny m1 and a huge m1 c1; identify_fuzz); `out` is left unchanged otherwise.
template <class ParameterVector, class Model, class Params>
bool create_mapped(const Params& q, Model& out) noexcept {
  Model m;
  ParameterVector back;
  if (!ok(Model::create(q, m)) || !ok(parameters(m, back))) return false;
  out = m;
  return true;
}

// The symmetric model's value v[kind] of each per-leg parameter (common_value over the three
// legs); returns the bits of the kinds whose legs differ.
template <int LegParams, class S, int P>
ParameterMask common_leg_values(const Eigen::Matrix<S, P, 1>& pi, const S& rel_tol, S (&v)[LegParams]) noexcept {
  ParameterMask bad = 0;
  for (int k = 0; k < LegParams; ++k)
    if (!common_value(pi(k), pi(LegParams + k), pi(2 * LegParams + k), rel_tol, v[k])) bad |= leg_bits<LegParams>(k);
  return bad;
}

}  // namespace detail
}  // namespace pardyn
