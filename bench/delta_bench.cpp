// Google Benchmark of every Delta kernel in double and float (docs/performance.md).
#include <benchmark/benchmark.h>

#include "delta_kernels.hpp"

namespace {

template <class S>
void register_all(const char* scalar) {
  static const pardyn_bench::DeltaStates<S> states;
  int n = 0;
  const auto* list = pardyn_bench::kernels<S>(n);
  for (int i = 0; i < n; ++i) {
    const auto kernel = list[i];
    benchmark::RegisterBenchmark((std::string("delta/") + kernel.name + "/" + scalar).c_str(), [kernel](benchmark::State& st) {
      int k = 0;
      for (auto _ : st) {
        benchmark::DoNotOptimize(kernel.run(states, k));
        k = (k + 1) & (pardyn_bench::DeltaStates<S>::kCount - 1);
      }
    });
  }
}

}  // namespace

int main(int argc, char** argv) {
  register_all<double>("double");
  register_all<float>("float");
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
