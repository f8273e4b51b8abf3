#pragma once
// Google Benchmark registrations for a family's kernel table (see kernel_table.hpp).
#include <benchmark/benchmark.h>

#include <string>

namespace pardyn_bench {

// Registers "<family>/<kernel>/<scalar>" for every kernel of the table.
template <class States, class K>
void register_table(const char* family, const char* scalar, const K* (*table)(int&)) {
  static const States states;
  int n = 0;
  const K* list = table(n);
  for (int i = 0; i < n; ++i) {
    const K kernel = list[i];
    benchmark::RegisterBenchmark((std::string(family) + "/" + kernel.name + "/" + scalar).c_str(),
                                 [kernel](benchmark::State& st) {
                                   int k = 0;
                                   for (auto _ : st) {
                                     benchmark::DoNotOptimize(kernel.run(states, k));
                                     k = (k + 1) & (States::kCount - 1);
                                   }
                                 });
  }
}

inline int run_benchmarks(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace pardyn_bench
