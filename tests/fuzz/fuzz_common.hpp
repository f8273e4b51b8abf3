#pragma once
// Shared pieces of the libFuzzer harnesses (docs/robustness.md, "Fuzzing"): a reader that
// turns the fuzzer's bytes into scalars, either raw (any bit pattern: NaN, inf, denormals,
// huge values) or mapped into a physical range (to reach the Ok paths), and a CHECK that
// aborts, which libFuzzer reports as a crash with the input that caused it.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <Eigen/Core>

#define PARDYN_FUZZ_CHECK(cond, what)                                                          \
  do {                                                                                         \
    if (!(cond)) {                                                                             \
      std::fprintf(stderr, "pardyn fuzz check failed: %s (%s) at %s:%d\n", what, #cond,       \
                   __FILE__, __LINE__);                                                         \
      std::abort();                                                                            \
    }                                                                                          \
  } while (0)

namespace pardyn_fuzz {

class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  std::uint8_t byte() {
    if (pos_ >= size_) return 0;
    return data_[pos_++];
  }
  bool empty() const { return pos_ >= size_; }

  // Any bit pattern of the scalar (zero once the input is exhausted).
  template <class S>
  S raw() {
    S v = S(0);
    unsigned char buf[sizeof(S)] = {};
    for (std::size_t i = 0; i < sizeof(S); ++i) buf[i] = byte();
    std::memcpy(&v, buf, sizeof(S));
    return v;
  }

  // A value in [lo, hi] from 16 bits.
  template <class S>
  S mapped(double lo, double hi) {
    const unsigned v = unsigned(byte()) | (unsigned(byte()) << 8);
    return S(lo + (hi - lo) * double(v) / 65535.0);
  }

  // raw or mapped, as the harness's mode says.
  template <class S>
  S value(bool raw_mode, double lo, double hi) {
    return raw_mode ? raw<S>() : mapped<S>(lo, hi);
  }

  template <class S, int N>
  Eigen::Matrix<S, N, 1> vec(bool raw_mode, double lo, double hi) {
    Eigen::Matrix<S, N, 1> v;
    for (int i = 0; i < N; ++i) v(i) = value<S>(raw_mode, lo, hi);
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

template <class Derived>
bool finite(const Eigen::MatrixBase<Derived>& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!std::isfinite(static_cast<double>(v.derived().data()[i]))) return false;
  return true;
}

template <class Derived>
bool zero(const Eigen::MatrixBase<Derived>& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(v.derived().data()[i] == 0)) return false;
  return true;
}

// The contract of every kernel: Ok and finite, or a failure and zeroed.
template <class Derived>
void check_outputs(bool ok, const Eigen::MatrixBase<Derived>& v, const char* what) {
  if (ok) {
    PARDYN_FUZZ_CHECK(finite(v), what);
  } else {
    PARDYN_FUZZ_CHECK(zero(v), what);
  }
}

}  // namespace pardyn_fuzz
