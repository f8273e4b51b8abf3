#pragma once
// What every family's benchmark and callgrind programs share. A family's *_kernels.hpp
// provides a state ring `States<S>` (with kCount, a power of two) and a table
// `const Kernel<S>* kernels<S>(int& count)` of named callables `S run(const States<S>&, int k)`;
// this header turns the table into the callgrind runner that scripts/instructions.sh drives,
// benchmark_table.hpp into Google Benchmark registrations.
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace pardyn_bench {

template <class States, class K>
int run_kernel(const K* (*table)(int&), const char* name, long iterations) {
  const States states;
  int n = 0;
  const K* list = table(n);
  for (int i = 0; i < n; ++i) {
    if (std::strcmp(list[i].name, name) != 0) continue;
    volatile double sink = 0;
    for (long it = 0; it < iterations; ++it)
      sink = sink + static_cast<double>(list[i].run(states, static_cast<int>(it & (States::kCount - 1))));
    return 0;
  }
  std::fprintf(stderr, "unknown kernel %s\n", name);
  return 2;
}

// main() of a *_instructions program: `<prog> <kernel> <double|float> <iterations>`, or no
// arguments to list the kernels.
template <class StatesD, class StatesF, class KD, class KF>
int instructions_main(int argc, char** argv, const KD* (*table_d)(int&), const KF* (*table_f)(int&)) {
  if (argc < 4) {
    int n = 0;
    const KD* list = table_d(n);
    for (int i = 0; i < n; ++i) std::printf("%s\n", list[i].name);
    return 0;
  }
  const long iterations = std::atol(argv[3]);
  return std::strcmp(argv[2], "float") == 0 ? run_kernel<StatesF>(table_f, argv[1], iterations)
                                            : run_kernel<StatesD>(table_d, argv[1], iterations);
}

}  // namespace pardyn_bench
