#pragma once
// Counts heap allocations made by the current thread while a guard is alive. Link
// tests/cpp/common/alloc_counter.cpp into the test program: it interposes malloc, calloc,
// realloc, aligned_alloc, posix_memalign and every operator new (Eigen allocates with
// std::malloc, so counting operator new alone would prove nothing).
#include <cstddef>

namespace pardyn_test {

// True when the interposition is live (not under AddressSanitizer, which owns malloc).
bool alloc_counting_available();

class AllocationCounter {
 public:
  AllocationCounter();
  ~AllocationCounter();
  std::size_t count() const;
  AllocationCounter(const AllocationCounter&) = delete;
  AllocationCounter& operator=(const AllocationCounter&) = delete;
};

}  // namespace pardyn_test
